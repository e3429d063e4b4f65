// vst: the thin command-line front end. Subcommands map onto the stages (DESIGN.md):
//   vst check CASE | mesh CASE | solve CASE | project CASE | run CASE | validate
// No physics here: parse options, call a stage, report errors as "vst: error: ..." and exit
// with the error's class (core/error.h exit_code(): 1 input, 2 internal, 3 numerical,
// 4 unconverged, 5 output, 6 not implemented).
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <omp.h>

#include "app/commands.h"
#include "app/version.h"
#include "core/error.h"

int main(int argc, char** argv) {
  using namespace vst;
  CLI::App cli{
      "VST — Visibility Simulation Tool: light, luminance and visibility in smoke-filled buildings.\n"
      "Stages: mesh (case -> out/mesh.h5), solve (-> out/solution.h5), project (-> images, sensors)."};
  cli.set_version_flag("--version", std::string("vst ") + app::version() + " (commit " + app::commit() + ")");
  cli.require_subcommand(1);
  cli.footer(exit_codes_help());
  app::Options opt;
  cli.add_option("-o,--output-dir", opt.output_dir, "Output folder (default: [output] dir of the case, i.e. CASE_DIR/out)");
  cli.add_option("--threads", opt.threads, "Worker threads (default: all cores)")->check(CLI::PositiveNumber);
  cli.add_option("--log-level", opt.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  cli.add_option("-D,--define", opt.overrides, "Override a case key: -D mesh.patch_size=0.25 (repeatable)")
      ->allow_extra_args(false);  // each -D takes exactly one key=value, never the case path
  cli.add_flag("--overwrite", opt.overwrite, "Allow writing into an output folder that already holds results");
  cli.add_flag("-q,--quiet", opt.quiet, "No progress display");

  auto add_case = [&](CLI::App* sub) {
    sub->add_option("case", opt.case_file, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  };
  auto* check = cli.add_subcommand("check", "Parse and validate a case and every file it names; print a summary");
  add_case(check);
  auto* mesh = cli.add_subcommand("mesh", "Mesh stage: exact domain, patches, tetrahedra, medium -> out/mesh.h5");
  add_case(mesh);
  auto* solve = cli.add_subcommand("solve", "Solver stage: object-space light transport per frame -> out/solution.h5");
  add_case(solve);
  solve->add_flag("--allow-unconverged", opt.allow_unconverged,
                  "Exit 0 although a frame stopped short of [solver] tolerance or energy balance");
  solve->add_option("--frame", opt.frame,
                    "Solve only the medium frame nearest this time (s) and add it to out/solution.h5 (which must "
                    "hold frames of the same settings, or pass --overwrite)")
      ->check(CLI::NonNegativeNumber);
  auto* project = cli.add_subcommand("project", "Projection stage: images, illuminance grids, sign verdicts");
  add_case(project);
  project->add_option("--camera", opt.camera,
                      "Only this camera; merged into the folder's metrics.json and signs.csv (no --overwrite needed)");
  project->add_option("--frame", opt.frame, "Only the medium frame nearest this time (s)");
  auto* run = cli.add_subcommand("run", "All stages in order: mesh, solve, project");
  add_case(run);
  // --view: project renders only the views (and --camera), merged into the folder's results;
  // run renders them beside the case's cameras.
  for (auto* sub : {project, run}) {
    sub->add_option("--view", opt.view.views,
                    "Add a camera \"x,y,z:x,y,z\" (eye : look-at target, m), repeatable; project renders only "
                    "these (and --camera) and merges them into the folder's metrics.json")
        ->allow_extra_args(false);
    sub->add_option("--view-name", opt.view.names,
                    "Name of the i-th --view (default: view1, view2, ..., the first numbers no camera of the case "
                    "or of metrics.json has)")
        ->allow_extra_args(false);
    sub->add_option("--fov", opt.view.fov,
                    "Vertical field of view of the --view cameras (deg; default: the case's "
                    "first camera's, else 60)");
    sub->add_option("--resolution", opt.view.resolution,
                    "WxH of the --view cameras (default: the case's first camera's, else 1280x720)");
  }
  run->add_option("--until", opt.until, "Stop after this stage")->check(CLI::IsMember({"mesh", "solve", "project"}));
  run->add_flag("--allow-unconverged", opt.allow_unconverged,
                "Project (and exit 0) although a frame stopped short of [solver] tolerance or energy balance");
  for (auto* sub : {solve, run})
    sub->add_flag("--resume", opt.resume,
                  "Continue a killed run: reuse mesh.h5 (run) and every frame of solution.h5 made with the same "
                  "settings, solve only the missing frames");
  auto* validate = cli.add_subcommand("validate", "Run the validation manifest: error against run time per comparison");
  validate->add_option("names", opt.names, "Only these comparisons (default: all)");
  validate->add_option("--manifest", opt.manifest, "Manifest file (default: the source tree's validation/manifest.toml)");
  validate->add_flag("--report", opt.report,
                     "Also write report.md and report/*.png (error against time) beside the manifest");
  validate->add_flag("--slow", opt.slow, "Include the comparisons marked slow = true");
  validate->add_flag("--stiff", opt.stiff,
                     "Run the stiff and extreme matrix instead (names: its cases); writes validation/stiff.md");
  auto* optics = cli.add_subcommand("optics", "Print the soot optics per band for the case's medium and band set");
  add_case(optics);
  auto* compare =
      cli.add_subcommand("compare", "Solve an FDS run's grey radiation problem with VST; compare G and wall fluxes");
  add_case(compare);
  compare->add_option("--methods", opt.methods,
                      "Comma-separated: zone, dom, dom_fds (DOM with FDS's angles and scheme); suffix _fc: with FDS's "
                      "flame-zone emission correction");
  compare->add_option("--frame", opt.frame, "Only the FDS slice frame at this time (s)");
  app::OpenFoamOptions foam;
  auto* openfoam = cli.add_subcommand("openfoam", "OpenFOAM v1912 round trip of a grey case (docs/openfoam.md)");
  openfoam->require_subcommand(1);
  auto* foam_export = openfoam->add_subcommand("export", "Write CASE as an OpenFOAM case in DIR (polyMesh, fields, fvDOM)");
  auto* foam_compare =
      openfoam->add_subcommand("compare", "Read DIR's OpenFOAM result, solve CASE with VST, print the table");
  for (auto* sub : {foam_export, foam_compare}) {
    add_case(sub);
    sub->add_option("dir", foam.dir, "OpenFOAM case folder")->required();
    sub->fallthrough();
  }
  foam_export->add_option("--model", foam.model, "fvDOM or P1")->check(CLI::IsMember({"fvDOM", "P1"}));
  foam_export->add_option("--nphi", foam.n_phi, "fvDOM azimuthal angles per quadrant")->check(CLI::PositiveNumber);
  foam_export->add_option("--ntheta", foam.n_theta, "fvDOM polar angles over 0..pi")->check(CLI::PositiveNumber);
  foam_compare->add_option("--region", foam.region, "[[surface]] region to sample (default: the first)");
  foam_compare->add_option("--exact", foam.exact, "Exact E / sigma T_gas^4 of the region");
  foam_compare->add_flag("--no-zone", foam.no_zone, "Leave the zone method out");
  foam_compare->add_option("--table", foam.table, "Also write the markdown table to this file");
  openfoam->fallthrough();
  for (auto* sub : {check, mesh, solve, project, run, validate, optics, compare, openfoam}) sub->fallthrough();

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a command-line mistake is an input error like a case-file one.
    return cli.exit(e) == 0 ? kExitOk : kExitInput;
  }

  try {
    spdlog::set_default_logger(spdlog::stderr_color_mt("vst"));
    spdlog::set_pattern("%^[%l]%$ %v");
    spdlog::set_level(spdlog::level::from_str(opt.log_level));
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    if (*check) return app::cmd_check(opt);
    if (*mesh) return app::cmd_mesh(opt);
    if (*solve) return app::cmd_solve(opt);
    if (*project) return app::cmd_project(opt);
    if (*run) return app::cmd_run(opt);
    if (*validate) return app::cmd_validate(opt);
    if (*optics) return app::cmd_optics(opt);
    if (*compare) return app::cmd_compare(opt);
    if (*foam_export) return app::cmd_openfoam_export(opt, foam);
    if (*foam_compare) return app::cmd_openfoam_compare(opt, foam);
  } catch (const Error& e) {
    std::fprintf(stderr, "vst: error: %s\n", e.what());
    return exit_code(e.category());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vst: error: internal: %s\n", e.what());
    return kExitInternal;
  }
  return kExitOk;
}
