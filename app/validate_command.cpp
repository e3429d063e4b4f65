// vst validate: the validation manifest's comparisons, error against run time (validation/).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/error.h"
#include "validation/report.h"
#include "validation/stiff.h"
#include "validation/validate.h"

namespace vst::app {

namespace fs = std::filesystem;

int cmd_validate(const Options& o) {
  const fs::path manifest = o.manifest.empty() ? fs::path(VST_VALIDATION_DIR) / "manifest.toml" : o.manifest;
  if (o.stiff) {  // the stiff matrix's cases live beside the manifest (validation/cases/stiff_*)
    if (o.report || o.slow) throw Error(ErrorCategory::Usage, "--stiff runs its own matrix: no --report or --slow with it");
    return validation::stiff::run_matrix(manifest.parent_path(), o.names, stdout) == 0 ? 0 : 1;
  }
  std::vector<std::string> skipped;
  const auto rows = o.report ? validation::run_report(manifest, o.names, o.slow)
                             : validation::run_manifest(manifest, o.names, o.slow, &skipped);
  std::size_t failed = 0;
  for (const auto& r : rows) failed += !r.pass;
  std::printf("%zu passed, %zu failed\n", rows.size() - failed, failed);
  if (!skipped.empty()) std::printf("skipped %zu slow comparison(s) or setting(s) (run them with --slow)\n", skipped.size());
  return failed == 0 ? 0 : 1;
}

}  // namespace vst::app
