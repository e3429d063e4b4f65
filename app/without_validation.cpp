// A vst built without the validation library (VST_VALIDATION=OFF, README command 1 builds only
// what `vst run` needs): its front ends say what is missing and how to build it.
#include "app/commands.h"
#include "core/error.h"

namespace vst::app {

namespace {
[[noreturn]] void not_built(const char* command) {
  throw Error(ErrorCategory::NotImplemented,
              std::string("'vst ") + command +
                  "' is not in this build: configure with -DVST_VALIDATION=ON (or -DVST_TESTS=ON) and rebuild");
}
}  // namespace

int cmd_validate(const Options&) { not_built("validate"); }
int cmd_compare(const Options&) { not_built("compare"); }
int cmd_openfoam_export(const Options&, const OpenFoamOptions&) { not_built("openfoam export"); }
int cmd_openfoam_compare(const Options&, const OpenFoamOptions&) { not_built("openfoam compare"); }

}  // namespace vst::app
