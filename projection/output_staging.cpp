#include "projection/output_staging.h"

#include <string>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace vst::projection {
namespace fs = std::filesystem;

Staging::Staging(fs::path out) : out_(std::move(out)), dir_(out_ / (".vst-projection." + std::to_string(::getpid()))) {
  remove_stale_temporaries(out_, ".vst-projection.");
}

Staging::~Staging() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

fs::path Staging::path(const fs::path& rel) {
  rel_.push_back(rel);
  return dir_ / rel;
}

std::vector<fs::path> Staging::commit() {
  std::vector<fs::path> done;
  for (const fs::path& rel : rel_) {
    std::error_code ec;
    fs::create_directories((out_ / rel).parent_path(), ec);
    fs::rename(dir_ / rel, out_ / rel, ec);
    if (ec)
      throw Error(ErrorCategory::Io, "cannot move the finished output into place: " + ec.message(), {(out_ / rel).string()});
    done.push_back(out_ / rel);
  }
  return done;
}

}  // namespace vst::projection
