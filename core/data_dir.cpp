#include "core/data_dir.h"

#include <cstdlib>
#include <system_error>

#include "core/error.h"
#include "core/file_exists.h"

namespace vst {

std::filesystem::path executable_path() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : p;
}

std::filesystem::path find_data_file(const std::string& name, const std::filesystem::path& build_tree_dir) {
  std::string looked;
  auto holds = [&](const std::filesystem::path& dir) {
    looked += "\n  " + (dir / name).string();
    return file_exists(dir / name, {(dir / name).string()}, ErrorCategory::InputFile);
  };
  if (const char* env = std::getenv("VST_DATA_DIR"); env && *env) {
    if (holds(env)) return std::filesystem::path(env) / name;
    throw Error(ErrorCategory::InputFile, "VST_DATA_DIR is set but holds no '" + name + "'; looked in:" + looked,
                SourceLocation{(std::filesystem::path(env) / name).string()});
  }
  if (const auto exe = executable_path(); !exe.empty()) {
    const auto installed = exe.parent_path().parent_path() / "share" / "vst";
    if (holds(installed)) return installed / name;
  }
  if (holds(build_tree_dir)) return build_tree_dir / name;
  throw Error(ErrorCategory::InputFile,
              "shipped data file '" + name + "' not found (set VST_DATA_DIR to the folder holding it); looked in:" + looked,
              SourceLocation{name});
}

}  // namespace vst
