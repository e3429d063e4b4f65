#include "solver/stage/solve_stage.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "core/error.h"
#include "solver/stage/frame_problem.h"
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

SolutionFile solve_frames(const Case& c, const mesh::MeshFile& file, ProgressSink* progress, double frame_time) {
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
  std::vector<std::size_t> frames;
  const std::size_t nf = std::max<std::size_t>(1, file.medium_times.size());
  for (std::size_t f = 0; f < nf; ++f) frames.push_back(f);
  if (frame_time >= 0 && !file.medium_times.empty()) {
    std::size_t best = 0;
    for (std::size_t f = 1; f < file.medium_times.size(); ++f)
      if (std::abs(file.medium_times[f] - frame_time) < std::abs(file.medium_times[best] - frame_time)) best = f;
    frames = {best};
  }

  SolutionFile out;
  std::vector<double> times;
  std::vector<FrameSolution> solved;
  int sh_order = 0;
  for (std::size_t f : frames) {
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
    r.frame.time = fp.problem.time;
    rep.direct_rel_error = add_direct(fp, r.frame);
    check_frame(r.frame, fp.problem.num_bands, (r.sh_order + 1) * (r.sh_order + 1), fp.problem.time);
    spdlog::info(
        "solve {} frame t = {:g} s: {} iterations, residual {:.2e}{}, energy balance {:.2e} (collided), "
        "{:.2e} (direct); direct {:.2f} s, solve {:.2f} s",
        to_string(c.solver.method), fp.problem.time, r.iterations, r.residual, rep.converged ? "" : " NOT CONVERGED",
        rep.energy_rel_error, rep.direct_rel_error, rep.seconds_direct, rep.seconds_solve);
    for (const std::string& s : rep.unconverged)
      spdlog::warn("solve {} frame {} (t = {:g} s) did not converge: {}", to_string(c.solver.method), f, fp.problem.time, s);
    if (out.band_names.empty())
      for (int b = 0; b < fp.bands.size(); ++b) out.band_names.push_back(fp.bands[b].name);
    sh_order = r.sh_order;
    times.push_back(r.frame.time);
    solved.push_back(std::move(r.frame));
    out.reports.push_back(std::move(rep));
  }
  out.solution = Solution(int(out.band_names.size()), file.mesh.patches.size(), file.mesh.num_tets(), sh_order, times,
                          to_string(c.solver.method));
  for (std::size_t i = 0; i < solved.size(); ++i) out.solution.frames[i] = std::move(solved[i]);
  out.solution.validate();
  out.mesh_fingerprint = mesh_fingerprint(file.mesh);
  out.provenance["case"] = c.file.string();
  out.provenance["method"] = to_string(c.solver.method);
  out.provenance["tolerance"] = std::to_string(c.solver.tolerance);
  out.provenance["max_iterations"] = std::to_string(c.solver.max_iterations);
  out.provenance["seed"] = std::to_string(c.solver.seed);
  return out;
}

SolveReport run_solver_stage(const Case& c, const mesh::MeshFile& file, const fs::path& out_dir, ProgressSink* progress,
                             SolutionFile* result) {
  const auto t0 = std::chrono::steady_clock::now();
  SolutionFile s = solve_frames(c, file, progress);
  SolveReport report;
  for (std::size_t i = 0; i < s.reports.size(); ++i) {
    const FrameReport& r = s.reports[i];
    for (const std::string& n : r.left_out)
      if (std::find(report.notes.begin(), report.notes.end(), n) == report.notes.end()) report.notes.push_back(n);
    for (const std::string& u : r.unconverged)
      report.unconverged.push_back(fmt::format("frame {} (t = {:g} s), {}", i, s.solution.frames[i].time, u));
  }
  // What `vst project` will read back, for `vst run` to project too (solution_file.h).
  round_to_stored_precision(s.solution);
  // Written either way, marked unconverged, so the user can inspect what stopped short.
  {
    ProgressStep step(progress, "writing " + (out_dir / "solution.h5").string());
    write_solution_file(out_dir, s, file, c.output.compression);
  }
  report.files = {out_dir / "solution.h5", out_dir / "solution.xdmf"};
  report.seconds = seconds_since(t0);
  if (result) *result = std::move(s);
  return report;
}

}  // namespace vst::solver
