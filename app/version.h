#pragma once
// The version and source commit of this build (written at build time by cmake/write_version.cmake).
namespace vst::app {
const char* version();  // the project version, e.g. "0.1.0"
const char* commit();   // the git commit the binary was built from ("+changes": with uncommitted edits), or "unknown"
}  // namespace vst::app
