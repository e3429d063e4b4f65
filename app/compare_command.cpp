// `vst compare CASE [-o DIR] [--methods zone,dom,dom_fds] [--frame T]`: VST solves the grey
// radiation problem of an FDS run ([fds] file) and compares G and the incident wall flux with
// FDS's own answer (validation/fds_compare.h, docs/fds-compare.md).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <sstream>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/stage/mesh_stage.h"
#include "validation/fds_compare.h"

namespace vst::app {

int cmd_compare(const Options& o) {
  namespace fs = std::filesystem;
  const Case c = mesh::load_stage_case(o.case_file, o.overrides);
  const fs::path out = output_dir(o, c);
  const fs::path report = out / "compare.md";
  check_overwrite(o, c, report);
  refuse_overwrite_of_inputs(report, c.input_files());
  validation::fds_compare::CompareOptions opt;
  opt.methods.clear();
  std::stringstream ss(o.methods);
  std::string m;
  while (std::getline(ss, m, ','))
    if (!m.empty()) opt.methods.push_back(m);
  opt.frame = o.frame;
  const auto r = validation::fds_compare::run_compare(c, opt);
  validation::fds_compare::write_compare_outputs(r, c, out);
  if (!o.quiet) {
    for (const auto& fr : r.frames)
      for (const auto& s : fr.gas)
        if (s.region == "all gas")
          std::printf("t = %6.2f s  %-8s  G FDS %.3f kW/m2  VST %.3f kW/m2  mean rel %+.2f %%  rms %.2f %%\n", fr.time,
                      s.method.c_str(), s.mean_fds / 1e3, s.mean_vst / 1e3, 100 * s.mean_rel, 100 * s.rms_rel);
    std::printf("wrote %s (%.1f s)\n", report.string().c_str(), r.seconds_total);
  }
  return 0;
}

}  // namespace vst::app
