#include "core/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

#include "core/error.h"

namespace vst {
namespace fs = std::filesystem;

// A run killed mid-write (SIGKILL, power loss of the process) leaves its temporary behind; the
// next write of the same output removes those of processes that no longer exist, so killed
// runs do not pile up hidden files. A live process's temporary is never touched.
void remove_stale_temporaries(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // "PID" or "PID.N"
    char* end_ptr = nullptr;
    const long pid = std::strtol(rest.c_str(), &end_ptr, 10);
    if (end_ptr == rest.c_str() || (*end_ptr != '\0' && *end_ptr != '.') || pid <= 0) continue;
    if (::kill(pid_t(pid), 0) == -1 && errno == ESRCH) {
      std::error_code rm;
      fs::remove_all(it->path(), rm);
    }
  }
}

void create_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(ErrorCategory::Io, "cannot create folder '" + dir.string() + "': " + ec.message(), {dir.string()});
}

void write_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  static std::atomic<unsigned> counter{0};
  fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  create_folder(dir);
  std::error_code ec;
  // The temporary lives beside the target so that the rename stays on one file system.
  // (Built with += : GCC 12 gives a false -Wrestrict on a chain of operator+ here.)
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp.";
  remove_stale_temporaries(dir, name);
  name += std::to_string(::getpid());
  name += '.';
  name += std::to_string(counter++);
  const fs::path tmp = dir / name;
  try {
    write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(ErrorCategory::Io, "cannot move the finished output into place: " + ec.message(), {path.string()});
  }
}

void write_text_atomically(const fs::path& path, const std::string& text) {
  write_atomically(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw Error(ErrorCategory::Io, "cannot write", {tmp.string()});
  });
}

void refuse_overwrite_of_inputs(const fs::path& output, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  for (const auto& in : inputs) {
    if (!fs::exists(in, ec) || !fs::exists(output, ec)) continue;
    if (fs::equivalent(in, output, ec))
      throw Error(ErrorCategory::Io, "refusing to write over the input file '" + in.string() + "'", {output.string()});
  }
}

}  // namespace vst
