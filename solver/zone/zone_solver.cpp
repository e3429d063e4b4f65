#include "solver/zone/zone_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/error.h"
#include "solver/zone/exchange.h"
#include "solver/zone/radiosity.h"
#include "solver/zone/smoothing.h"
#include "solver/zone/zones.h"

namespace vst::zone {

ZoneSettings zone_settings(const vst::SolverSettings& s) {
  ZoneSettings z;
  z.zone_size = s.zone_size;
  z.rays_per_zone = s.rays_per_zone;
  z.tolerance = s.tolerance;
  z.max_iterations = s.max_iterations;
  z.seed = s.seed;
  return z;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Finite and non-negative, or vst::Error(Numerical) naming the item.
void check_value(double v, const char* what, const char* item, std::size_t index, int band) {
  if (std::isfinite(v) && v >= 0) return;
  throw Error(ErrorCategory::Numerical, std::string("zone method: ") + what + " of " + item + " " +
                                            std::to_string(index) + " (band " + std::to_string(band) + ") is " +
                                            std::to_string(v));
}

}  // namespace

transport::TransportResult solve_zone(const transport::TransportProblem& p, const ZoneSettings& st,
                                      ProgressSink* progress) {
  const auto t_start = Clock::now();
  p.validate();
  require(st.zone_size > 0 && st.rays_per_zone > 0 && st.tolerance > 0 && st.max_iterations > 0,
          "solve_zone: zone_size, rays_per_zone, tolerance and max_iterations must be > 0");
  const int nb = p.num_bands;
  const std::size_t np = p.num_patches(), nt = p.num_tets(), NB = std::size_t(nb);
  transport::TransportResult res;
  res.sh_order = 0;
  res.frame.time = p.time;
  res.frame.patch_radiance.assign(np * NB, 0.0);
  res.frame.patch_irradiance.assign(np * NB, 0.0);
  res.frame.tet_source.assign(nt * NB, 0.0);
  res.frame.tet_fluence.assign(nt * NB, 0.0);
  res.frame.tet_flux.assign(nt * NB * 3, 0.0);
  res.converged = true;

  // Zones and what the scene needs.
  auto t0 = Clock::now();
  const GasZones zones = make_gas_zones(p, st.zone_size);
  const PatchFaces faces = patch_faces(*p.mesh);
  const std::size_t ng = zones.size(), N = np + ng;
  const ExtinctionClasses classes = extinction_classes(p);
  const double seconds_zones = seconds_since(t0);
  bool any_reflect = false, any_scatter = false;
  for (double r : p.reflectance) any_reflect = any_reflect || r > 0;
  for (std::size_t g = 0; g < ng; ++g)
    for (int b = 0; b < nb; ++b) any_scatter = any_scatter || zones.omega(g, b) > 0;
  double total_source = 0;
  for (std::size_t i = 0; i < np; ++i)
    for (int b = 0; b < nb; ++b) {
      const std::size_t k = i * NB + std::size_t(b);
      total_source += p.exitance[k] + (p.has_patch_direct() ? p.reflectance[k] * p.patch_direct.irradiance(i, b) : 0.0);
    }
  for (double s : zones.source) total_source += s;
  if (p.medium->is_vacuum()) res.left_out.push_back("no medium: surface zones only (no gas zones)");
  else if (ng == 0) res.left_out.push_back("medium with zero extinction everywhere: no gas zones");
  // The radiosity system scatters isotropically (Hottel & Sarofim's gas radiosity); a
  // forward-peaked phase function is not represented and the user must be told so.
  if (any_scatter)
    for (int b = 0; b < nb; ++b)
      if (std::abs(p.medium->phase(b).mean_cosine()) > 1e-12) {
        char msg[200];
        std::snprintf(msg, sizeof msg,
                      "scattering anisotropy (g = %.3g) left out: the zone method scatters isotropically after the "
                      "first collision; [solver] method = \"dom\" resolves it",
                      p.medium->phase(b).mean_cosine());
        res.left_out.push_back(msg);
        break;
      }
  if (st.skip_unneeded) {
    if (ng > 0 && !any_scatter)
      res.left_out.push_back("albedo 0: no gas radiosity unknowns (the gas only absorbs" +
                             std::string(p.medium->emits() ? " and emits, a known source" : "") +
                             "; its exchange areas still attenuate and absorb)");
    if (!any_reflect) res.left_out.push_back("black walls (rho = 0 everywhere): no interreflection unknowns");
  }
  res.metrics = {{"surface_zones", double(np)}, {"gas_zones", double(ng)}, {"extinction_classes", double(classes.size())}};
  if (total_source <= 0) {
    res.left_out.push_back("no collided-light source (no exitance, no reflected direct light, no first-collision "
                           "source, no emission): the collided field is zero");
    res.iterations = 0;
    res.residual = 0;
    transport::compute_energy_balance(p, res);
    res.metrics.push_back({"seconds_total", seconds_since(t_start)});
    return res;
  }
  // Per class S; during smoothing S0, H, W and the normal matrix; then the solve's A.
  const double bytes = 8.0 * double(N) * double(N) * (double(classes.size()) + 4.0);
  if (bytes > st.max_memory)
    throw Error(ErrorCategory::CaseFile,
                "zone method: " + std::to_string(np) + " patches and " + std::to_string(ng) +
                    " gas zones need about " + std::to_string(bytes / 1e9) +
                    " GB of dense exchange areas; raise solver.zone_size or mesh.patch_size",
                SourceLocation({}, 0, 0, "solver.zone_size"));

  // Direct exchange areas and their smoothing.
  t0 = Clock::now();
  const RaySettings rs{st.rays_per_zone, st.seed};
  ExchangeAreas ex = direct_exchange_areas(p, zones, faces, classes, rs, progress);
  const double seconds_exchange = seconds_since(t0);
  t0 = Clock::now();
  SmoothingReport sm;
  if (st.smoothing) {
    ProgressStep step(progress, "zone: smoothing exchange areas", std::size_t(classes.size()));
    for (int c = 0; c < classes.size(); ++c) {
      const SmoothingReport r = smooth_exchange_areas(ex.S[std::size_t(c)], ex.target[std::size_t(c)], st.dense_threshold);
      sm.max_rel_correction = std::max(sm.max_rel_correction, r.max_rel_correction);
      sm.rms_rel_correction = std::max(sm.rms_rel_correction, r.rms_rel_correction);
      sm.raw_conservation = std::max(sm.raw_conservation, r.raw_conservation);
      sm.raw_reciprocity = std::max(sm.raw_reciprocity, r.raw_reciprocity);
      sm.clamped += r.clamped;
      step.advance(std::size_t(c) + 1);
    }
  } else {
    res.left_out.push_back("smoothing off: raw exchange areas (no exact reciprocity or conservation)");
  }
  const double seconds_smoothing = seconds_since(t0);

  // One linear system per band.
  t0 = Clock::now();
  std::vector<double> x_all(N * NB, 0.0);
  std::vector<double> arrive(N * NB, 0.0);
  LinearSolveSettings ls{st.tolerance, st.max_iterations, st.dense_threshold, st.skip_unneeded, np};
  int unknowns = 0;
  {
    ProgressStep step(progress, "zone: radiosity solve", NB);
    for (int b = 0; b < nb; ++b) {
      const int c = classes.class_of_band[std::size_t(b)];
      const Eigen::MatrixXd& S = ex.S[std::size_t(c)];
      const Eigen::VectorXd& D = ex.target[std::size_t(c)];
      Eigen::VectorXd r(static_cast<Eigen::Index>(N)), s(static_cast<Eigen::Index>(N));
      for (std::size_t i = 0; i < np; ++i) {
        const std::size_t k = i * NB + std::size_t(b);
        r(Eigen::Index(i)) = p.open[i] ? 0.0 : p.reflectance[k];
        const double Ed = p.has_patch_direct() ? p.patch_direct.irradiance(i, b) : 0.0;
        s(Eigen::Index(i)) = p.mesh->patches[i].area * (p.reflectance[k] * Ed + p.exitance[k]);
      }
      for (std::size_t g = 0; g < ng; ++g) {
        r(Eigen::Index(np + g)) = zones.omega(g, b);
        s(Eigen::Index(np + g)) = zones.source[g * NB + std::size_t(b)];
      }
      LinearSolveReport rep;
      Eigen::VectorXd x = solve_radiosity(S, D, r, s, ls, rep);
      // Round-off may leave tiny negatives where a radiosity is ~0; anything larger is a failure.
      const double scale = std::max(x.cwiseAbs().maxCoeff(), 1e-300);
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        if (x(i) < 0 && x(i) > -1e-9 * scale) x(i) = 0;
        const bool is_patch = std::size_t(i) < np;
        check_value(x(i), is_patch ? "radiosity J" : "gas radiosity J_g", is_patch ? "patch" : "gas zone",
                    is_patch ? std::size_t(i) : std::size_t(i) - np, b);
      }
      const Eigen::VectorXd y = S * x;
      for (std::size_t i = 0; i < N; ++i) {
        x_all[i * NB + std::size_t(b)] = x(Eigen::Index(i));
        arrive[i * NB + std::size_t(b)] = std::max(0.0, y(Eigen::Index(i)));
      }
      unknowns = std::max(unknowns, rep.unknowns);
      res.iterations = std::max(res.iterations, rep.iterations);
      res.residual = std::max(res.residual, rep.residual);
      res.converged = res.converged && rep.converged;
      step.advance(std::size_t(b) + 1);
    }
  }
  const double seconds_solve = seconds_since(t0);

  // Walls: E_c = arrivals / A.
  for (std::size_t i = 0; i < np; ++i)
    for (int b = 0; b < nb; ++b) {
      const std::size_t k = i * NB + std::size_t(b);
      const double E = arrive[i * NB + std::size_t(b)] / p.mesh->patches[i].area;
      check_value(E, "collided irradiance E_c", "patch", i, b);
      res.frame.patch_irradiance[k] = E;
      res.frame.patch_radiance[k] = (p.open[i] ? 0.0 : p.reflectance[k]) * E / std::numbers::pi;
    }

  // Tets: zone G from the extinguished power, refined by the gather.
  t0 = Clock::now();
  std::vector<double>& G = res.frame.tet_fluence;
  std::vector<double>& q = res.frame.tet_flux;
  if (st.tet_gather) {
    const TetGather tg = gather_tets(p, zones, faces, classes, rs, x_all, progress);
    for (std::size_t t = 0; t < nt; ++t) {
      const double V = p.mesh->tet_volume(t);
      for (std::size_t k = t * NB; k < (t + 1) * NB; ++k) {
        G[k] = tg.GV[k] / V;
        for (int a = 0; a < 3; ++a) q[k * 3 + std::size_t(a)] = tg.qV[k * 3 + std::size_t(a)] / V;
      }
    }
    for (std::size_t g = 0; g < ng; ++g)
      for (int b = 0; b < nb; ++b) {
        double ext = 0;  // sum_t beta_t G_t V_t of the gather
        for (std::int32_t t : zones.tets[g]) ext += p.medium->extinction(t, b) * tg.GV[std::size_t(t) * NB + std::size_t(b)];
        const double X = arrive[(np + g) * NB + std::size_t(b)];
        const double bv = zones.beta_V[g * NB + std::size_t(b)];
        for (std::int32_t t : zones.tets[g]) {
          const std::size_t k = std::size_t(t) * NB + std::size_t(b);
          if (ext > 0) {
            const double f = X / ext;
            G[k] *= f;
            for (int a = 0; a < 3; ++a) q[k * 3 + std::size_t(a)] *= f;
          } else {
            G[k] = bv > 0 ? X / bv : 0.0;
            for (int a = 0; a < 3; ++a) q[k * 3 + std::size_t(a)] = 0;
          }
        }
      }
  } else {
    res.left_out.push_back("per-tet gather off: each tet carries its gas zone's G, no flux q_c");
    for (std::size_t g = 0; g < ng; ++g)
      for (int b = 0; b < nb; ++b) {
        const double bv = zones.beta_V[g * NB + std::size_t(b)];
        const double Gz = bv > 0 ? arrive[(np + g) * NB + std::size_t(b)] / bv : 0.0;
        for (std::int32_t t : zones.tets[g]) G[std::size_t(t) * NB + std::size_t(b)] = Gz;
      }
  }
  const double seconds_gather = seconds_since(t0);
  const double sqrt4pi = std::sqrt(4.0 * std::numbers::pi);
  for (std::size_t t = 0; t < nt; ++t)
    for (int b = 0; b < nb; ++b) {
      const std::size_t k = t * NB + std::size_t(b);
      check_value(G[k], "collided fluence G_c", "tet", t, b);
      const std::int32_t ti = std::int32_t(t);
      res.frame.tet_source[k] = sqrt4pi * (p.medium->sigma_s(ti, b) * G[k] / (4.0 * std::numbers::pi) + p.medium->emission(ti, b));
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(q[k * 3 + std::size_t(a)]))
          throw Error(ErrorCategory::Numerical, "zone method: non-finite collided flux of tet " + std::to_string(t));
    }

  transport::compute_energy_balance(p, res);
  res.metrics.insert(res.metrics.end(),
                     {{"unknowns", double(unknowns)},
                      {"rays", double(ex.rays)},
                      {"rays_lost", double(ex.lost)},
                      {"smoothing_max_rel_correction", sm.max_rel_correction},
                      {"smoothing_rms_rel_correction", sm.rms_rel_correction},
                      {"raw_conservation_error", sm.raw_conservation},
                      {"raw_reciprocity_error", sm.raw_reciprocity},
                      {"smoothing_clamped", double(sm.clamped)},
                      {"energy_balance_rel_error", res.balance.rel_error},
                      {"seconds_zones", seconds_zones},
                      {"seconds_exchange", seconds_exchange},
                      {"seconds_smoothing", seconds_smoothing},
                      {"seconds_solve", seconds_solve},
                      {"seconds_gather", seconds_gather},
                      {"seconds_total", seconds_since(t_start)}});
  return res;
}

}  // namespace vst::zone
