#include "core/file_exists.h"

#include <system_error>

namespace vst {

bool file_exists(const std::filesystem::path& file, const SourceLocation& where, ErrorCategory category) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  // libstdc++ maps ENOENT and ENOTDIR to file_type::not_found and clears nothing else:
  // any other error means the name could not be looked up at all.
  if (status.type() == std::filesystem::file_type::not_found) return false;
  if (ec) throw Error(category, "cannot look up '" + file.string() + "': " + ec.message(), where);
  return true;
}

}  // namespace vst
