#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "app/views.h"

namespace vst {
struct Case;
}

namespace vst::app {

struct Options {
  std::filesystem::path case_file, output_dir;
  int threads = 0;
  std::string log_level = "info";
  std::vector<std::string> overrides;
  bool overwrite = false, quiet = false;
  bool allow_unconverged = false;  // solve, run: accept (exit 0, go on to projection) an unconverged solve
  bool resume = false;             // solve, run: reuse what an earlier (killed) run finished (solve_stage.h)
  std::string camera, until;
  double frame = -1;  // project, solve: --frame T (< 0: every frame)
  ViewOptions view;                                  // project, run: --view, --view-name, --fov, --resolution (app/views.h)
  std::vector<std::string> names;                    // validate: comparisons to run
  bool report = false, slow = false, stiff = false;  // validate: --report, --slow, --stiff
  std::filesystem::path manifest;
  std::string methods = "zone,dom,dom_fds,dom_fc";  // compare: comma-separated methods
};

// The folder a command reads and writes: -o DIR (relative to the current folder) or the
// case's [output] dir (relative to the case's). vst::Error(Usage) for "-o=DIR".
std::filesystem::path output_dir(const Options& o, const Case& c);
// vst::Error(Io) when `file` exists and neither --overwrite nor [output] overwrite allows replacing it.
void check_overwrite(const Options& o, const Case& c, const std::filesystem::path& file);

int cmd_check(const Options& o);
int cmd_mesh(const Options& o);
int cmd_solve(const Options& o);
int cmd_run(const Options& o);
int cmd_project(const Options& o);
int cmd_validate(const Options& o);
int cmd_optics(const Options& o);
// app/openfoam_command.cpp: `vst openfoam export|compare CASE DIR` (docs/openfoam.md).
struct OpenFoamOptions {
  std::filesystem::path dir;
  std::string model = "fvDOM", region;
  int n_phi = 2, n_theta = 4;
  double exact = -1;  // exact E / sigma T_gas^4 of the region (< 0: none)
  bool no_zone = false;
  std::filesystem::path table;  // compare: also write the table here
};
int cmd_openfoam_export(const Options& o, const OpenFoamOptions& f);
int cmd_openfoam_compare(const Options& o, const OpenFoamOptions& f);
int cmd_compare(const Options& o);  // app/compare_command.cpp: VST vs an FDS run's radiation
// A subcommand whose stage does not exist yet: says so, exits non-zero.

}  // namespace vst::app
