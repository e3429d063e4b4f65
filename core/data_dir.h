#pragma once
// Where VST finds the data files it ships (e.g. the CIE 1931 observer table), for a binary run
// from its build tree, an installed one (`cmake --install`, the .deb) or a relocated one.
#include <filesystem>
#include <string>

namespace vst {

// The folder holding shipped data file `name`, searched in this order:
//   1. $VST_DATA_DIR, when set (a relocated or hand-placed data folder): used alone, so that a
//      wrong setting is an error rather than a silent fall-back;
//   2. <folder of the running executable>/../share/vst (the installed layout: bin/vst and
//      share/vst/ under one prefix);
//   3. `build_tree_dir`, the source tree's data folder the binary was built from.
// Returns the full path of the first that holds the file; throws vst::Error(InputFile) naming
// every place looked in when none does.
std::filesystem::path find_data_file(const std::string& name, const std::filesystem::path& build_tree_dir);

// The running executable's path (/proc/self/exe); empty when the system cannot say.
std::filesystem::path executable_path();

}  // namespace vst
