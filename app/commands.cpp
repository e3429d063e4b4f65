#include "app/commands.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <set>

#include "app/progress_bar.h"
#include "app/resource_check.h"
#include "core/file_exists.h"
#include "core/case.h"
#include "core/stage_key.h"
#include "core/error.h"
#include "mesh/fds/fds_case.h"
#include "mesh/geometry/boundary.h"
#include "mesh/io/grid_file.h"
#include "mesh/stage/mesh_stage.h"
#include "solver/direct/grading_lights.h"
#include "projection/projection_metrics.h"
#include "projection/projection_stage.h"
#include "solver/stage/auto_method.h"
#include "solver/stage/solve_stage.h"
#include "solver/optics/report.h"

namespace vst::app {
namespace fs = std::filesystem;

// -o DIR (relative to the current folder) or the case's [output] dir (relative to the case's).
// "-o=DIR" would be the folder "=DIR" (a short option takes the next word or the rest of its
// own): refused, since no one means that.
fs::path output_dir(const Options& o, const Case& c) {
  if (o.output_dir.string().starts_with("="))
    throw Error(ErrorCategory::Usage,
                "the output folder '" + o.output_dir.string() + "' starts with '=': write -o DIR or --output-dir=DIR",
                {"command line", 0, 0, "-o"});
  return o.output_dir.empty() ? c.output.dir : o.output_dir;
}

// Rerunning into a folder that already holds a stage's result is explicit (--overwrite or
// [output] overwrite = true), so nobody loses a finished result by repeating a command.
void check_overwrite(const Options& o, const Case& c, const fs::path& file) {
  if (file_exists(file, {file.string()}, ErrorCategory::Io) && !o.overwrite && !c.output.overwrite)
    throw Error(ErrorCategory::Io, "the output folder already holds this result; pass --overwrite to replace it",
                {file.string()});
}

namespace {

// A solve that stopped short of its tolerance or energy balance fails the command (exit 4)
// unless the user accepts it; solution.h5 is written and marked unconverged either way, so it
// can be inspected. The solver stage has already warned per frame and band.
void check_converged(const Options& o, const solver::SolveReport& r, const fs::path& out) {
  if (r.unconverged.empty()) return;
  if (o.allow_unconverged) {
    spdlog::warn("accepting an unconverged solution (--allow-unconverged): {} shortfall(s), first: {}", r.unconverged.size(),
                 r.unconverged.front());
    return;
  }
  throw Error(ErrorCategory::Unconverged,
              "the solve stopped short of [solver] tolerance or energy balance in " + std::to_string(r.unconverged.size()) +
                  " band(s) (" + r.unconverged.front() + (r.unconverged.size() > 1 ? ", ..." : "") +
                  "); the solution is written and marked unconverged: raise solver.max_iterations, or pass "
                  "--allow-unconverged to accept it",
              {(out / "solution.h5").string()});
}

// The case as every stage sees it ([fds] expanded), refused up front if it cannot fit in memory.
Case load_checked_case(const Options& o) {
  Case c = mesh::load_stage_case(o.case_file, o.overrides);
  check_resources(c);
  return c;
}

}  // namespace

int cmd_check(const Options& o) {
  std::vector<std::string> notes;
  const Case c = mesh::load_stage_case(o.case_file, o.overrides, &notes);
  for (const auto& n : notes) std::printf("fds geometry: %s\n", n.c_str());
  check_resources(c);
  // Every file the case names is opened and checked, so a run never fails hours in.
  for (const auto& g : c.geometry) {
    std::vector<glm::dvec3> p;
    std::vector<std::array<std::int32_t, 3>> t;
    mesh::read_triangle_mesh(g, p, t);
    std::printf("geometry %-20s %zu triangles, closed (%s)\n", g.name.c_str(), t.size(), g.file.string().c_str());
  }
  if (c.medium.type == MediumSettings::Type::Grid) {
    const auto f = mesh::read_grid_file(c.medium.file);
    std::printf("medium grid %d x %d x %d cells, %zu frames, t = %g .. %g s\n", f.nx(), f.ny(), f.nz(), f.times.size(),
                f.times.front(), f.times.back());
  }
  if (c.medium.type == MediumSettings::Type::Fds) {
    std::vector<std::string> medium_notes;
    const auto fields = mesh::fds::fds_medium_fields(c, &medium_notes);
    for (const auto& n : medium_notes) std::printf("medium from %s\n", n.c_str());
    for (const auto& f : fields)
      std::printf("medium FDS mesh grid %d x %d x %d cells, %zu frames, t = %g .. %g s\n", f.nx(), f.ny(), f.nz(),
                  f.times.size(), f.times.front(), f.times.back());
  }
  std::printf("case %s: %zu enclosure box(es), %zu obstruction(s), %zu geometry file(s), %zu surface region(s)\n",
              c.file.string().c_str(), c.enclosures.size(), c.obstructions.size(), c.geometry.size(), c.surfaces.size());
  const auto path_views = std::count_if(c.cameras.begin(), c.cameras.end(), [](const Camera& k) { return !k.path.empty(); });
  std::printf(
      "  %zu material(s), %zu light(s), %zu camera(s) (%td [[camera_path]] view(s)), %zu sensor(s); medium: %s; "
      "solver: %s, bands %s\n",
      c.materials.size(), c.lights.size(), c.cameras.size(), std::ptrdiff_t(path_views), c.sensors.size(),
      c.medium.type == MediumSettings::Type::None              ? "none"
          : c.medium.type == MediumSettings::Type::Homogeneous ? "homogeneous"
          : c.medium.type == MediumSettings::Type::Grid        ? "grid"
                                                               : "fds",
      to_string(c.solver.method), to_string(c.solver.bands));
  if (!c.routes.empty() || !c.areas.empty()) {
    std::string sets = c.rules.en1838 ? "EN1838" : "";
    if (c.rules.nfpa101) sets += sets.empty() ? "NFPA101" : ", NFPA101";
    std::size_t emergency = 0;
    for (const Light& l : c.lights) emergency += l.emergency;
    std::printf("  %zu route(s), %zu area(s); rules %s, lights %s (%zu emergency luminaire(s))\n", c.routes.size(),
                c.areas.size(), sets.c_str(), c.rules.mode == RuleSettings::Mode::All ? "all on" : "emergency only",
                emergency);
  }
  std::printf("  output folder: %s\n", output_dir(o, c).string().c_str());
  std::printf("case OK\n");
  return 0;
}

int cmd_mesh(const Options& o) {
  const Case c = load_checked_case(o);
  const fs::path out = output_dir(o, c);
  check_overwrite(o, c, out / "mesh.h5");
  ConsoleProgress progress(o.quiet);
  mesh::run_mesh_stage(c, out, &progress, direct::grading_lights(c));
  return 0;
}

namespace {

// What differs between the settings mesh.h5 was made from and the case's (mesh_key), "" if
// nothing; a file of an earlier VST without a key is compared by the case file's bytes.
std::string mesh_differences(const mesh::MeshFile& m, const Case& c) {
  const auto key = m.provenance.find("stage_key");
  if (key != m.provenance.end()) return describe_differences(parse_stage_key(key->second), mesh::mesh_key(c));
  const auto it = m.provenance.find("hash:" + c.file.filename().string());
  return it != m.provenance.end() && it->second != mesh::file_hash(c.file) ? "the case file changed" : "";
}

}  // namespace

// A folder given with -o is relative to the current folder, the case's [output] dir to the
// case's: when they differ, the message says which was looked in and where a mesh.h5 is.
mesh::MeshFile read_stage_mesh(const Options& o, const Case& c, const fs::path& out) {
  const fs::path mesh_path = out / "mesh.h5";
  if (!file_exists(mesh_path, {mesh_path.string()}, ErrorCategory::Io)) {
    std::string message = "no mesh.h5 in the output folder";
    if (!o.output_dir.empty()) {
      std::error_code ec;
      message += " given by -o (" + fs::absolute(out, ec).lexically_normal().string() + ")";
      const fs::path own = c.output.dir / "mesh.h5";
      if (fs::absolute(own, ec).lexically_normal() != fs::absolute(mesh_path, ec).lexically_normal() &&
          file_exists(own, {own.string()}, ErrorCategory::Io))
        message += "; the case's own output folder " + fs::absolute(c.output.dir, ec).lexically_normal().string() +
            " holds one (leave -o out to use it)";
    }
    throw Error(ErrorCategory::InputFile, message + ": run 'vst mesh' first", {mesh_path.string()});
  }
  mesh::MeshFile m = mesh::read_mesh_file(mesh_path);
  // A mesh made from other settings would silently render the wrong scene.
  const std::string differs = mesh_differences(m, c);
  if (!differs.empty()) spdlog::warn("mesh.h5 was made from other settings ({}): re-run 'vst mesh'", differs);
  return m;
}

namespace {

// The --frame / --resume request of `vst solve` and `vst run` (solver/stage/solve_stage.h).
solver::SolveRequest solve_request(const Options& o, const Case& c) {
  solver::SolveRequest r;
  if (o.frame >= 0) r.frame = o.frame;
  r.resume = o.resume;
  r.overwrite = o.overwrite || c.output.overwrite;
  return r;
}

void log_solve(const solver::SolveReport& report) {
  for (const auto& n : report.notes) spdlog::info("left out: {}", n);
  spdlog::info("solver stage: {:.2f} s ({} frame(s) solved, {} reused; writing solution.h5 {:.2f} s)", report.seconds,
               report.solved.size(), report.reused.size(), report.seconds_writing);
}

}  // namespace

int cmd_solve(const Options& o) {
  const Case c = load_checked_case(o);
  const fs::path out = output_dir(o, c);
  const mesh::MeshFile m = read_stage_mesh(o, c, out);
  const solver::SolveRequest request = solve_request(o, c);
  // --frame and --resume add to a file of the same settings (the stage refuses another one).
  if (!request.frame && !request.resume) check_overwrite(o, c, out / "solution.h5");
  ConsoleProgress progress(o.quiet);
  const auto report = solver::run_solver_stage(c, m, out, &progress, request);
  log_solve(report);
  check_converged(o, report, out);
  return 0;
}

namespace {

// The stored solution for the projection, checked against the mesh and the case; nullopt
// when the case solves nothing.
std::optional<solver::SolutionFile> load_solution(const Case& c, const mesh::MeshFile& m, const fs::path& out) {
  const fs::path path = out / "solution.h5";
  if (c.solver.method == SolverMethod::None || c.solver.method == SolverMethod::MonteCarlo) {
    if (file_exists(path, {path.string()}, ErrorCategory::Io))
      spdlog::info("[solver] method = none: {} is not used", path.string());
    return std::nullopt;
  }
  if (!file_exists(path, {path.string()}, ErrorCategory::Io)) {
    spdlog::warn(
        "left out: multiply scattered and interreflected light — no solution.h5 (run 'vst solve'), so the "
        "images hold direct light only (emission, single scattering, one diffuse reflection)");
    return std::nullopt;
  }
  solver::SolutionFile s = solver::read_solution_file(path);
  for (std::size_t i = 0; i < s.reports.size(); ++i)
    for (const std::string& u : s.reports[i].unconverged)
      spdlog::warn(
          "solution.h5 frame {} is marked unconverged ({}): its images show a field short of [solver] "
          "tolerance",
          i, u);
  if (s.mesh_fingerprint != solver::mesh_fingerprint(m.mesh))
    throw Error(ErrorCategory::InputFile, "solution.h5 was solved on another mesh than mesh.h5: re-run 'vst solve'",
                {path.string()});
  // "auto" asks for what the solve stage chose for this mesh and medium (auto_method.h).
  const SolverMethod asked = solver::choose_method(c, m).method;
  if (s.solution.method() != to_string(asked))
    throw Error(ErrorCategory::InputFile,
                "solution.h5 was made with method '" + s.solution.method() + "' but the case asks for '" +
                    to_string(asked) + (c.solver.method == SolverMethod::Auto ? "' (method auto)" : "'") +
                    ": re-run 'vst solve'",
                {path.string()});
  return s;
}

// cameras: only these (empty: all); merge: into the folder's metrics.json and signs.csv.
int project(const Options& o, const Case& c, const mesh::MeshFile& m, const solver::Solution* solution,
            const std::vector<std::string>& cameras, bool merge) {
  const fs::path out = output_dir(o, c);
  ConsoleProgress progress(o.quiet);
  std::optional<double> frame;
  if (o.frame >= 0) frame = o.frame;
  projection::ProjectionOptions options;
  options.merge = merge;
  const auto report = projection::run_projection_stage(c, m, solution, out, &progress, cameras, frame, options);
  // The stage's notes say themselves what was left out and why (and what each frame's
  // view-independent direct light cost), so they are logged as they are.
  for (const auto& n : report.notes) spdlog::info("projection: {}", n);
  for (const auto& r : report.lighting) spdlog::info("rules: {}", r);
  spdlog::info("projection: {} images, {} sensors, {} signs; {} rays, {} tet steps in {:.2f} s ({:.3g} rays/s)",
               report.images, report.sensors, report.signs, report.rays, report.tet_steps, report.render_seconds,
               report.render_seconds > 0 ? double(report.rays) / report.render_seconds : 0.0);
  for (const auto& f : report.files) spdlog::info("wrote {}", f.string());
  return 0;
}

// The cameras the command line adds (--view), logged with the names they got.
std::vector<std::string> add_views(const Options& o, Case& c, const std::set<std::string>& taken) {
  const std::vector<std::string> names = add_command_line_views(c, o.view, taken);
  for (std::size_t i = 0; i < names.size(); ++i)
    spdlog::info("--view {} ({}) is camera '{}'", i + 1, o.view.views[i], names[i]);
  return names;
}

}  // namespace

// With --camera or --view only those cameras are rendered, and their records are merged into
// the folder's metrics.json and signs.csv (projection_stage.h); re-projecting every camera
// replaces them and needs --overwrite.
int cmd_project(const Options& o) {
  Case c = load_checked_case(o);
  const fs::path out = output_dir(o, c);
  std::set<std::string> taken;  // a default --view name adds a camera, never replaces a recorded one
  if (!o.view.views.empty())
    for (const std::string& n : projection::recorded_cameras(out / "metrics.json")) taken.insert(n);
  std::vector<std::string> cameras = add_views(o, c, taken);
  if (!o.camera.empty()) cameras.insert(cameras.begin(), o.camera);
  const mesh::MeshFile m = read_stage_mesh(o, c, out);
  const bool partial = !o.camera.empty() || !o.view.views.empty();
  if (!partial) check_overwrite(o, c, out / "metrics.json");
  const auto s = load_solution(c, m, out);
  return project(o, c, m, s ? &s->solution : nullptr, cameras, partial);
}

namespace {

// vst run --resume: the folder's mesh.h5 when it was made from the case's mesh settings
// (mesh_key); nullopt when there is none, or (with --overwrite) when it must be made again.
// One of other settings is refused without --overwrite: its frames would not be reused.
std::optional<mesh::MeshFile> resumable_mesh(const Options& o, const Case& c, const fs::path& out) {
  const fs::path path = out / "mesh.h5";
  if (!file_exists(path, {path.string()}, ErrorCategory::Io)) return std::nullopt;
  std::string differs;
  std::optional<mesh::MeshFile> m;
  try {
    m = mesh::read_mesh_file(path);
    differs = m->provenance.contains("stage_key") ? mesh_differences(*m, c)
                                                  : "it records no mesh settings (it was written by an earlier VST)";
  } catch (const Error& e) { differs = "it cannot be read (" + e.message() + ")"; }
  if (differs.empty()) {
    spdlog::info("resume: {} was made from the case's mesh settings: reused", path.string());
    return m;
  }
  if (!o.overwrite && !c.output.overwrite)
    throw Error(ErrorCategory::Io,
                "mesh.h5 was made from other settings (" + differs +
                    "): nothing of this folder is reused; pass --overwrite to mesh again (frames of solution.h5 "
                    "are then reused only if the new mesh is the same)",
                {path.string()});
  spdlog::warn("resume: {} was made from other settings ({}): meshing again (--overwrite)", path.string(), differs);
  return std::nullopt;
}

}  // namespace

// --resume: mesh.h5 and the frames of solution.h5 are reused where they match the case, the
// missing frames solved, and the projection made again from the complete solution (it replaces
// the earlier run's images and metrics.json: they are derived, and may be half-done).
int cmd_run(const Options& o) {
  Case c = load_checked_case(o);
  add_views(o, c, {});  // rendered beside the case's cameras
  const fs::path out = output_dir(o, c);
  // The Monte Carlo reference has no object-space stage: `vst project` renders it.
  const bool solve =
      c.solver.method != SolverMethod::None && c.solver.method != SolverMethod::MonteCarlo && o.until != "mesh";
  // Refuse up front, before any stage runs, if a result would be replaced without --overwrite.
  if (!o.resume) {
    check_overwrite(o, c, out / "mesh.h5");
    if (solve) check_overwrite(o, c, out / "solution.h5");
    if (o.until != "mesh" && o.until != "solve") check_overwrite(o, c, out / "metrics.json");
  }
  ConsoleProgress progress(o.quiet);
  std::optional<mesh::MeshFile> reused = o.resume ? resumable_mesh(o, c, out) : std::nullopt;
  if (!reused) mesh::run_mesh_stage(c, out, &progress, direct::grading_lights(c));
  if (o.until == "mesh") {
    spdlog::info("stopped after the mesh stage (--until mesh)");
    return 0;
  }
  const mesh::MeshFile m = reused ? std::move(*reused) : mesh::read_mesh_file(out / "mesh.h5");
  solver::SolutionFile s;
  if (solve) {
    const auto report = solver::run_solver_stage(c, m, out, &progress, solve_request(o, c), &s);
    log_solve(report);
    check_converged(o, report, out);  // before projection: no images of an unconverged field unless asked
  }
  if (o.until == "solve") {
    spdlog::info("stopped after the solver stage (--until solve)");
    return 0;
  }
  return project(o, c, m, solve ? &s.solution : nullptr, {}, false);
}

int cmd_optics(const Options& o) {
  const Case c = mesh::load_stage_case(o.case_file, o.overrides);
  std::fputs(optics::optics_report(c.medium, c.solver).c_str(), stdout);
  return 0;
}

}  // namespace vst::app
