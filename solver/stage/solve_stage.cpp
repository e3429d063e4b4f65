#include "solver/stage/solve_stage.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "solver/stage/auto_method.h"
#include "solver/stage/earlier_solution.h"
#include "solver/stage/frame_problem.h"
#include "solver/stage/solve_key.h"
#if VST_HAVE_ZONE
#include "solver/zone/zone_solver.h"
#endif
#if VST_HAVE_DOM
#include "solver/dom/dom_solver.h"
#endif

namespace vst::solver {

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

transport::TransportResult solve_collided(const Case& c, const transport::TransportProblem& p, ProgressSink* progress) {
#if VST_HAVE_ZONE
  if (c.solver.method == SolverMethod::Zone) return zone::solve_zone(p, zone::zone_settings(c.solver), progress);
#endif
#if VST_HAVE_DOM
  if (c.solver.method == SolverMethod::Dom) return dom::solve_dom(p, dom::dom_settings(c.solver), progress);
#endif
  (void)p;
  (void)progress;
  throw Error(ErrorCategory::NotImplemented,
              std::string("solver method '") + to_string(c.solver.method) + "' is not available in this VST build",
              c.solver.where);
}

// NaN, Inf or negative values where they first appear (DESIGN: never propagate into images).
void check_frame(const FrameSolution& f, int bands, int sh_k, double time) {
  auto fail = [&](const std::string& what, std::size_t i) {
    throw Error(ErrorCategory::Numerical,
                what + " " + std::to_string(i) + " of frame t = " + std::to_string(time) +
                    " s is negative or not finite: the solver broke down");
  };
  const std::size_t nb = std::size_t(bands);
  for (std::size_t i = 0; i < f.patch_radiance.size(); ++i)
    if (!(f.patch_radiance[i] >= 0) || !std::isfinite(f.patch_radiance[i])) fail("indirect radiance of patch", i / nb);
  for (std::size_t i = 0; i < f.patch_irradiance.size(); ++i)
    if (!(f.patch_irradiance[i] >= 0) || !std::isfinite(f.patch_irradiance[i])) fail("irradiance of patch", i / nb);
  for (std::size_t i = 0; i < f.tet_fluence.size(); ++i)
    if (!(f.tet_fluence[i] >= 0) || !std::isfinite(f.tet_fluence[i])) fail("fluence G of tet", i / nb);
  for (std::size_t i = 0; i < f.tet_source.size(); ++i) {
    const bool mean = i % std::size_t(sh_k) == 0;  // the direction mean c_0 must be >= 0
    if (!std::isfinite(f.tet_source[i]) || (mean && f.tet_source[i] < 0)) fail("source of tet", i / std::size_t(sh_k) / nb);
  }
  for (std::size_t i = 0; i < f.tet_flux.size(); ++i)
    if (!std::isfinite(f.tet_flux[i])) fail("flux of tet", i / 3 / nb);
}

// Round-off of sums over millions of terms: a balance error below this is never a shortfall,
// whatever the tolerance (the zone method's balance closes at ~1e-14).
constexpr double kBalanceRoundOff = 1e-12;

}  // namespace

// A band short of its residual is short of its balance too: said once, as the residual.
std::vector<std::string> convergence_shortfalls(const transport::TransportResult& r, const optics::BandSet& bands) {
  std::vector<std::string> out;
  char buf[200];
  auto band_name = [&](std::size_t b) { return b < std::size_t(bands.size()) ? bands[int(b)].name : std::to_string(b); };
  for (std::size_t b = 0; b < r.bands.size(); ++b)
    if (!r.bands[b].converged) {
      std::snprintf(buf, sizeof buf, "band %s: residual %.2e after %d iterations, tolerance %.1e", band_name(b).c_str(),
                    r.bands[b].residual, r.bands[b].iterations, r.tolerance);
      out.push_back(buf);
    }
  if (r.bands.empty() && !r.converged) {
    std::snprintf(buf, sizeof buf, "residual %.2e after %d iterations, tolerance %.1e", r.residual, r.iterations,
                  r.tolerance);
    out.push_back(buf);
  }
  const double limit = std::max(r.balance_limit, kBalanceRoundOff);
  for (std::size_t b = 0; b < r.balance.rel_errors.size() && r.balance_limit > 0; ++b)
    if (!(r.balance.rel_errors[b] <= limit) && (b >= r.bands.size() || r.bands[b].converged)) {
      std::snprintf(buf, sizeof buf, "band %s: collided energy balance off by %.2e, limit %.1e", band_name(b).c_str(),
                    r.balance.rel_errors[b], r.balance_limit);
      out.push_back(buf);
    }
  return out;
}

namespace {

// Adds the direct parts to the collided ones; returns the direct balance error.
double add_direct(const FrameProblem& fp, FrameSolution& f) {
  const transport::TransportProblem& p = fp.problem;
  const std::size_t nb = std::size_t(p.num_bands);
  double received = 0;  // band-summed lm (W): the check is per total, lights have one spectrum
  if (p.has_patch_direct())
    for (std::size_t i = 0; i < p.num_patches(); ++i)
      for (std::size_t b = 0; b < nb; ++b) {
        const double E = p.patch_direct.irradiance(i, int(b));
        f.patch_irradiance[i * nb + b] += E;
        received += fp.bands[int(b)].luminance_weight * E * p.mesh->patches[i].area;
      }
  if (p.has_tet_direct())
    for (std::size_t t = 0; t < p.num_tets(); ++t)
      for (std::size_t b = 0; b < nb; ++b) {
        f.tet_fluence[t * nb + b] += p.tet_direct.fluence(t, int(b));
        for (std::size_t k = 0; k < 3; ++k) f.tet_flux[(t * nb + b) * 3 + k] += p.tet_direct.flux[(t * nb + b) * 3 + k];
        received += fp.bands[int(b)].luminance_weight * p.tet_direct.absorbed(t, int(b));
      }
  const double emitted = fp.lights.empty() ? 0.0 : fp.lights.luminous_flux();
  return emitted > 0 ? std::abs(emitted - received) / emitted : 0.0;
}

}  // namespace

bool method_available(SolverMethod method) {
#if VST_HAVE_ZONE
  if (method == SolverMethod::Zone) return true;
#endif
#if VST_HAVE_DOM
  if (method == SolverMethod::Dom) return true;
#endif
  return method == SolverMethod::None;
}

namespace {

void check_method(const Case& c) {
  if (c.solver.method != SolverMethod::MonteCarlo && !method_available(c.solver.method))
    throw Error(ErrorCategory::NotImplemented,
                std::string("solver method '") + to_string(c.solver.method) + "' is not available in this VST build",
                c.solver.where);
  if (c.solver.method == SolverMethod::None)
    throw Error(ErrorCategory::Usage,
                "[solver] method = \"none\": there is nothing to solve (`vst project` draws "
                "direct light only)",
                c.solver.where);
  if (c.solver.method == SolverMethod::MonteCarlo)
    throw Error(ErrorCategory::Usage,
                "[solver] method = \"montecarlo\" stores no solution: `vst project` renders the "
                "path-traced reference images",
                c.solver.where);
}

struct SolvedFrame {
  FrameSolution frame;
  FrameReport report;
  Solution shape;  // bands, sizes, SH order and method, without frames
  std::vector<std::string> band_names;
};

// One medium frame, start to finish: direct light, collided field, direct parts added, checked.
// Depends on nothing but the case, the mesh and this frame's medium (what solve_key.h keys).
SolvedFrame solve_frame(const Case& c, const mesh::MeshFile& file, std::size_t f, ProgressSink* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const FrameProblem fp(c, file, f);
  const auto t1 = std::chrono::steady_clock::now();
  transport::TransportResult r = solve_collided(c, fp.problem, progress);
  FrameReport rep;
  rep.seconds_solve = seconds_since(t1);
  rep.seconds_direct = std::chrono::duration<double>(t1 - t0).count();
  rep.iterations = r.iterations;
  rep.residual = r.residual;
  rep.unconverged = convergence_shortfalls(r, fp.bands);
  rep.converged = rep.unconverged.empty();
  rep.energy_rel_error = r.balance.rel_error;
  rep.balance_limit = r.balance_limit;
  rep.source = r.balance.source;
  rep.absorbed_walls = r.balance.absorbed_walls;
  rep.absorbed_gas = r.balance.absorbed_gas;
  rep.escaped = r.balance.escaped;
  rep.left_out = r.left_out;
  rep.metrics = r.metrics;
  rep.medium_hash = medium_hash(file, f);
  r.frame.time = fp.problem.time;
  rep.direct_rel_error = add_direct(fp, r.frame);
  check_frame(r.frame, fp.problem.num_bands, (r.sh_order + 1) * (r.sh_order + 1), fp.problem.time);
  spdlog::info(
      "solve {} frame t = {:g} s: {} iterations, residual {:.2e}{}, energy balance {:.2e} (collided), "
      "{:.2e} (direct); direct {:.2f} s, solve {:.2f} s",
      to_string(c.solver.method), fp.problem.time, r.iterations, r.residual, rep.converged ? "" : " NOT CONVERGED",
      rep.energy_rel_error, rep.direct_rel_error, rep.seconds_direct, rep.seconds_solve);
  for (const std::string& u : rep.unconverged)
    spdlog::warn("solve {} frame {} (t = {:g} s) did not converge: {}", to_string(c.solver.method), f, fp.problem.time, u);
  SolvedFrame out;
  for (int b = 0; b < fp.bands.size(); ++b) out.band_names.push_back(fp.bands[b].name);
  out.shape = Solution(int(out.band_names.size()), file.mesh.patches.size(), file.mesh.num_tets(), r.sh_order, {},
                       to_string(c.solver.method));
  out.frame = std::move(r.frame);
  out.report = std::move(rep);
  return out;
}

double frame_time(const mesh::MeshFile& file, std::size_t f) {
  return f < file.medium_times.size() ? file.medium_times[f] : 0.0;
}

void set_provenance(const Case& c, const mesh::MeshFile& file, SolutionFile& out) {
  out.mesh_fingerprint = mesh_fingerprint(file.mesh);
  out.provenance["case"] = c.file.string();
  out.provenance["method"] = to_string(c.solver.method);
  out.provenance["tolerance"] = std::to_string(c.solver.tolerance);
  out.provenance["max_iterations"] = std::to_string(c.solver.max_iterations);
  out.provenance["seed"] = std::to_string(c.solver.seed);
  out.provenance["stage_key"] = to_text(solve_key(c, file));
}

}  // namespace

SolutionFile solve_frames(const Case& case_in, const mesh::MeshFile& file, ProgressSink* progress, double frame_time) {
  const MethodChoice choice = choose_method(case_in, file);
  const Case c = with_method(case_in, choice);
  check_method(c);
  if (!choice.reason.empty()) spdlog::info("{}", choice.reason);
  std::vector<std::size_t> frames;
  const std::size_t nf = std::max<std::size_t>(1, file.medium_times.size());
  for (std::size_t f = 0; f < nf; ++f) frames.push_back(f);
  if (frame_time >= 0) frames = {mesh::medium_frame_at(file, frame_time)};
  SolutionFile out;
  for (std::size_t f : frames) {
    SolvedFrame s = solve_frame(c, file, f, progress);
    if (!choice.reason.empty()) s.report.left_out.insert(s.report.left_out.begin(), choice.reason);
    put_frame(out, std::move(s.frame), std::move(s.report), s.shape, s.band_names);
  }
  out.solution.validate();
  set_provenance(c, file, out);
  if (!choice.reason.empty()) out.provenance["method_choice"] = choice.reason;
  return out;
}

namespace {

// The earlier solution.h5 this request may extend (table of solve_stage.h); empty if none.
EarlierSolution earlier_frames(const Case& c, const mesh::MeshFile& file, const fs::path& h5,
                               const SolveRequest& request) {
  if (!request.frame && !request.resume) return {};
  EarlierSolution e = read_earlier_solution(h5, solve_key(c, file), file);
  if (!e.exists) return {};
  if (!e.mismatch.empty()) {
    if (!request.overwrite)
      throw Error(ErrorCategory::Io,
                  h5.string() + " " + e.mismatch +
                      ": its frames are not mixed with this case's; pass --overwrite to replace it (the file is "
                      "left as it is)",
                  {h5.string()});
    spdlog::warn("{} {}: its frames are not reused; starting a new file (--overwrite)", h5.string(), e.mismatch);
    return {};
  }
  if (!e.unknown.empty())
    spdlog::info("{} also holds t = {} s, which mesh.h5's medium lacks: kept as they are", h5.string(),
                 times_text(e.unknown));
  return e;
}

std::vector<double> times_of(const SolutionFile& s) {
  std::vector<double> t;
  for (const FrameSolution& f : s.solution.frames) t.push_back(f.time);
  return t;
}

bool holds(const SolutionFile& s, double t) {
  return std::any_of(s.solution.frames.begin(), s.solution.frames.end(), [&](const FrameSolution& f) { return f.time == t; });
}

}  // namespace

SolveReport run_solver_stage(const Case& case_in, const mesh::MeshFile& file, const fs::path& out_dir,
                             ProgressSink* progress, const SolveRequest& request, SolutionFile* result) {
  const auto t0 = std::chrono::steady_clock::now();
  const MethodChoice choice = choose_method(case_in, file);
  const Case c = with_method(case_in, choice);
  check_method(c);
  if (!choice.reason.empty()) spdlog::info("{}", choice.reason);
  const fs::path h5 = out_dir / "solution.h5";
  std::vector<std::size_t> wanted;
  if (request.frame) {
    wanted = {mesh::medium_frame_at(file, *request.frame)};
  } else {
    for (std::size_t f = 0; f < std::max<std::size_t>(1, file.medium_times.size()); ++f) wanted.push_back(f);
  }
  EarlierSolution earlier = earlier_frames(c, file, h5, request);
  SolutionFile s = std::move(earlier.file);
  // Where each frame of `s` lies in the file at h5: rewritten, those are copied, not encoded.
  StoredFrames stored{h5, std::move(earlier.index)};
  const std::size_t held = s.solution.frames.size();
  SolveReport report;
  std::vector<std::size_t> todo;
  for (std::size_t f : wanted) {
    if (request.resume && holds(s, frame_time(file, f)))
      report.reused.push_back(frame_time(file, f));
    else
      todo.push_back(f);
  }
  if (request.resume && held == 0)
    spdlog::info("resume: {} holds no frame of these settings; solving {} frame(s)", h5.string(), todo.size());
  else if (request.resume)
    spdlog::info("resume: {} of {} frame(s) already solved (t = {} s), solving {}", report.reused.size(), wanted.size(),
                 times_text(report.reused), todo.size());
  else if (request.frame && held > 0)
    spdlog::info("{} holds {} frame(s) of these settings (t = {} s); {} t = {:g} s", h5.string(), held,
                 times_text(times_of(s)), holds(s, frame_time(file, wanted[0])) ? "solving again" : "adding",
                 frame_time(file, wanted[0]));
  set_provenance(c, file, s);
  if (!choice.reason.empty()) s.provenance["method_choice"] = choice.reason;
  for (std::size_t f : todo) {
    SolvedFrame solved = solve_frame(c, file, f, progress);
    if (!choice.reason.empty()) solved.report.left_out.insert(solved.report.left_out.begin(), choice.reason);
    // What `vst project` will read back, for `vst run` to project too (solution_file.h).
    round_to_stored_precision(solved.frame);
    report.solved.push_back(solved.frame.time);
    put_frame(s, std::move(solved.frame), std::move(solved.report), solved.shape, solved.band_names, &stored.index);
    // Written after every frame, marked unconverged where it is, so that a kill loses only the
    // frame in progress and the user can inspect what stopped short.
    const auto tw = std::chrono::steady_clock::now();
    {
      ProgressStep step(progress, "writing " + h5.string());
      write_solution_file(out_dir, s, file, c.output.compression, &stored);
    }
    for (std::size_t i = 0; i < stored.index.size(); ++i) stored.index[i] = std::ptrdiff_t(i);
    const double sw = seconds_since(tw);
    report.seconds_writing += sw;
    spdlog::info("wrote {} ({} frame(s)) in {:.2f} s", h5.string(), s.solution.frames.size(), sw);
  }
  for (std::size_t f : wanted)
    for (std::size_t i = 0; i < s.solution.frames.size(); ++i) {
      if (s.solution.frames[i].time != frame_time(file, f)) continue;
      const FrameReport& r = s.reports[i];
      for (const std::string& n : r.left_out)
        if (std::find(report.notes.begin(), report.notes.end(), n) == report.notes.end()) report.notes.push_back(n);
      for (const std::string& u : r.unconverged)
        report.unconverged.push_back(fmt::format("frame {} (t = {:g} s), {}", f, frame_time(file, f), u));
    }
  report.files = {h5, out_dir / "solution.xdmf"};
  report.seconds = seconds_since(t0);
  if (result) *result = std::move(s);
  return report;
}

}  // namespace vst::solver
