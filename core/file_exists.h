#pragma once
// Whether a file the user named exists, without std::filesystem::exists's throwing overload:
// a name the system cannot look up (a component longer than NAME_MAX, a directory without
// search permission, a loop of links) is vst::Error(category) at `where`, naming the file and
// the system's reason, never a std::filesystem_error that escapes as an internal error.
// A name that simply is not there (ENOENT, or a file used as a directory: ENOTDIR) is false.
#include <filesystem>

#include "core/error.h"

namespace vst {

bool file_exists(const std::filesystem::path& file, const SourceLocation& where,
                 ErrorCategory category = ErrorCategory::InputFile);

}  // namespace vst
