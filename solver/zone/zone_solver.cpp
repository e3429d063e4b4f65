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
  throw Error(ErrorCategory::Numerical,
              std::string("zone method: ") + what + " of " + item + " " + std::to_string(index) + " (band " +
                  std::to_string(band) + ") is " + std::to_string(v));
}

// ---- the driver's phases, in the order solve_zone runs them --------------------------------

// Zeroed collided fields of the frame: every later phase adds to or overwrites these, and an
// early return (no source) hands back a valid, all-zero field.
transport::TransportResult empty_result(const transport::TransportProblem& p) {
  const std::size_t np = p.num_patches(), nt = p.num_tets(), NB = std::size_t(p.num_bands);
  transport::TransportResult res;
  res.sh_order = 0;
  res.frame.time = p.time;
  res.frame.patch_radiance.assign(np * NB, 0.0);
  res.frame.patch_irradiance.assign(np * NB, 0.0);
  res.frame.tet_source.assign(nt * NB, 0.0);
  res.frame.tet_fluence.assign(nt * NB, 0.0);
  res.frame.tet_flux.assign(nt * NB * 3, 0.0);
  res.converged = true;
  return res;
}

// The zones of the frame and what the scene needs of them.
struct Zones {
  GasZones gas;
  PatchFaces faces;
  ExtinctionClasses classes;          // bands with equal extinction share one set of exchange areas
  std::size_t np = 0, ng = 0, N = 0;  // patches, gas zones, all zones
  bool any_reflect = false, any_scatter = false;
  double total_source = 0;  // band-summed collided-light source; 0: the field is zero
};

// Phase 1, build zones: surface zones are the patches, gas zones clusters of tets; then which
// unknowns the scene needs (reflecting walls, scattering gas) and whether any light enters
// the collided field at all, so the later phases can skip what is not there.
Zones build_zones(const transport::TransportProblem& p, const ZoneSettings& st) {
  Zones z{make_gas_zones(p, st.zone_size), patch_faces(*p.mesh), {}};
  z.np = p.num_patches();
  z.ng = z.gas.size();
  z.N = z.np + z.ng;
  z.classes = extinction_classes(p);
  const int nb = p.num_bands;
  const std::size_t NB = std::size_t(nb);
  for (double r : p.reflectance) z.any_reflect = z.any_reflect || r > 0;
  for (std::size_t g = 0; g < z.ng; ++g)
    for (int b = 0; b < nb; ++b) z.any_scatter = z.any_scatter || z.gas.omega(g, b) > 0;
  for (std::size_t i = 0; i < z.np; ++i)
    for (int b = 0; b < nb; ++b) {
      const std::size_t k = i * NB + std::size_t(b);
      z.total_source += p.exitance[k] + (p.has_patch_direct() ? p.reflectance[k] * p.patch_direct.irradiance(i, b) : 0.0);
    }
  for (double s : z.gas.source) z.total_source += s;
  return z;
}

// The user is told what the zone model of this scene leaves out and why (DESIGN: "Leave out
// what a scene does not need" is reported, never silent).
void note_left_out(const transport::TransportProblem& p, const ZoneSettings& st, const Zones& z,
                   transport::TransportResult& res) {
  const int nb = p.num_bands;
  if (p.medium->is_vacuum()) res.left_out.push_back("no medium: surface zones only (no gas zones)");
  else if (z.ng == 0) res.left_out.push_back("medium with zero extinction everywhere: no gas zones");
  // The radiosity system scatters isotropically (Hottel & Sarofim's gas radiosity); a
  // forward-peaked phase function is not represented and the user must be told so.
  if (z.any_scatter)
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
    if (z.ng > 0 && !z.any_scatter)
      res.left_out.push_back("albedo 0: no gas radiosity unknowns (the gas only absorbs" +
                             std::string(p.medium->emits() ? " and emits, a known source" : "") +
                             "; its exchange areas still attenuate and absorb)");
    if (!z.any_reflect) res.left_out.push_back("black walls (rho = 0 everywhere): no interreflection unknowns");
  }
}

// Refuses, before hours of ray shooting, a zone count whose dense matrices cannot fit: per
// class S; during smoothing S0, H, W and the normal matrix; then the solve's A.
void check_memory(const ZoneSettings& st, const Zones& z) {
  const double bytes = dense_exchange_bytes(z.N, std::size_t(z.classes.size()));
  if (bytes > st.max_memory)
    throw Error(ErrorCategory::CaseFile,
                "zone method: " + std::to_string(z.np) + " patches and " + std::to_string(z.ng) + " gas zones need about " +
                    std::to_string(bytes / 1e9) + " GB of dense exchange areas; raise solver.zone_size or mesh.patch_size",
                SourceLocation({}, 0, 0, "solver.zone_size"));
}

// Phase 2b, smooth: least-squares corrections of each class's ray-shot exchange areas to exact
// reciprocity and conservation, so the radiosity solve conserves energy to its residual.
SmoothingReport smooth(const ZoneSettings& st, const Zones& z, ExchangeAreas& ex, ProgressSink* progress,
                       transport::TransportResult& res) {
  SmoothingReport sm;
  if (!st.smoothing) {
    res.left_out.push_back("smoothing off: raw exchange areas (no exact reciprocity or conservation)");
    return sm;
  }
  ProgressStep step(progress, "zone: smoothing exchange areas", std::size_t(z.classes.size()));
  for (int c = 0; c < z.classes.size(); ++c) {
    const SmoothingReport r = smooth_exchange_areas(ex.S[std::size_t(c)], ex.target[std::size_t(c)], st.dense_threshold);
    sm.max_rel_correction = std::max(sm.max_rel_correction, r.max_rel_correction);
    sm.rms_rel_correction = std::max(sm.rms_rel_correction, r.rms_rel_correction);
    sm.raw_conservation = std::max(sm.raw_conservation, r.raw_conservation);
    sm.raw_reciprocity = std::max(sm.raw_reciprocity, r.raw_reciprocity);
    sm.clamped += r.clamped;
    step.advance(std::size_t(c) + 1);
  }
  return sm;
}

// The solved radiosities of every zone and band and what arrives at each zone (S x).
struct Radiosities {
  std::vector<double> x;       // [zone * bands + b]: J (patches), J_g (gas zones)
  std::vector<double> arrive;  // [zone * bands + b]: A E_c (patches), beta V G_c (gas zones)
  int unknowns = 0;            // rows of the largest solved system
};

// Phase 3, assemble and solve: one linear system per band (radiosity.h) with the band's
// reflectances, albedos and sources; negative round-off is cleared, real negatives are
// failures. The result's iterations, residual and converged are the worst band's.
Radiosities solve_bands(const transport::TransportProblem& p, const ZoneSettings& st, const Zones& z,
                        const ExchangeAreas& ex, ProgressSink* progress, transport::TransportResult& res) {
  const int nb = p.num_bands;
  const std::size_t np = z.np, ng = z.ng, N = z.N, NB = std::size_t(nb);
  Radiosities out;
  out.x.assign(N * NB, 0.0);
  out.arrive.assign(N * NB, 0.0);
  LinearSolveSettings ls{st.tolerance, st.max_iterations, st.dense_threshold, st.skip_unneeded, np};
  ProgressStep step(progress, "zone: radiosity solve", NB);
  for (int b = 0; b < nb; ++b) {
    const int c = z.classes.class_of_band[std::size_t(b)];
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
      r(Eigen::Index(np + g)) = z.gas.omega(g, b);
      s(Eigen::Index(np + g)) = z.gas.source[g * NB + std::size_t(b)];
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
      out.x[i * NB + std::size_t(b)] = x(Eigen::Index(i));
      out.arrive[i * NB + std::size_t(b)] = std::max(0.0, y(Eigen::Index(i)));
    }
    out.unknowns = std::max(out.unknowns, rep.unknowns);
    res.bands[std::size_t(b)] = {rep.iterations, rep.residual, rep.converged};
    res.iterations = std::max(res.iterations, rep.iterations);
    res.residual = std::max(res.residual, rep.residual);
    res.converged = res.converged && rep.converged;
    step.advance(std::size_t(b) + 1);
  }
  return out;
}

// Phase 4a, store walls: the collided irradiance E_c = arrivals / A and the indirect radiance
// rho E_c / pi the projection reads (openings reflect nothing).
void store_walls(const transport::TransportProblem& p, const Zones& z, const Radiosities& rad,
                 transport::TransportResult& res) {
  const int nb = p.num_bands;
  const std::size_t NB = std::size_t(nb);
  for (std::size_t i = 0; i < z.np; ++i)
    for (int b = 0; b < nb; ++b) {
      const std::size_t k = i * NB + std::size_t(b);
      const double E = rad.arrive[i * NB + std::size_t(b)] / p.mesh->patches[i].area;
      check_value(E, "collided irradiance E_c", "patch", i, b);
      res.frame.patch_irradiance[k] = E;
      res.frame.patch_radiance[k] = (p.open[i] ? 0.0 : p.reflectance[k]) * E / std::numbers::pi;
    }
}

// Phase 4b, store tets: each gas zone's G from its extinguished power, distributed over its
// tets by the per-tet gather (header: smooth G inside a zone, the zone's power kept exactly),
// or zone-constant without the gather.
void store_tets(const transport::TransportProblem& p, const ZoneSettings& st, const Zones& z, const RaySettings& rs,
                const Radiosities& rad, ProgressSink* progress, transport::TransportResult& res) {
  const int nb = p.num_bands;
  const std::size_t np = z.np, ng = z.ng, nt = p.num_tets(), NB = std::size_t(nb);
  const std::vector<double>& arrive = rad.arrive;
  std::vector<double>& G = res.frame.tet_fluence;
  std::vector<double>& q = res.frame.tet_flux;
  if (st.tet_gather) {
    const TetGather tg = gather_tets(p, z.gas, z.faces, z.classes, rs, rad.x, progress);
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
        for (std::int32_t t : z.gas.tets[g]) ext += p.medium->extinction(t, b) * tg.GV[std::size_t(t) * NB + std::size_t(b)];
        const double X = arrive[(np + g) * NB + std::size_t(b)];
        const double bv = z.gas.beta_V[g * NB + std::size_t(b)];
        for (std::int32_t t : z.gas.tets[g]) {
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
        const double bv = z.gas.beta_V[g * NB + std::size_t(b)];
        const double Gz = bv > 0 ? arrive[(np + g) * NB + std::size_t(b)] / bv : 0.0;
        for (std::int32_t t : z.gas.tets[g]) G[std::size_t(t) * NB + std::size_t(b)] = Gz;
      }
  }
}

// Phase 4c, store sources: the isotropic collided source c_0 = sqrt(4 pi) (sigma_s G / 4 pi +
// kappa B) the projection integrates along view rays, after checking G and q are usable.
void store_sources(const transport::TransportProblem& p, transport::TransportResult& res) {
  const int nb = p.num_bands;
  const std::size_t nt = p.num_tets(), NB = std::size_t(nb);
  const std::vector<double>& G = res.frame.tet_fluence;
  const std::vector<double>& q = res.frame.tet_flux;
  const double sqrt4pi = std::sqrt(4.0 * std::numbers::pi);
  for (std::size_t t = 0; t < nt; ++t)
    for (int b = 0; b < nb; ++b) {
      const std::size_t k = t * NB + std::size_t(b);
      check_value(G[k], "collided fluence G_c", "tet", t, b);
      const std::int32_t ti = std::int32_t(t);
      res.frame.tet_source[k] =
          sqrt4pi * (p.medium->sigma_s(ti, b) * G[k] / (4.0 * std::numbers::pi) + p.medium->emission(ti, b));
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(q[k * 3 + std::size_t(a)]))
          throw Error(ErrorCategory::Numerical, "zone method: non-finite collided flux of tet " + std::to_string(t));
    }
}

}  // namespace

transport::TransportResult solve_zone(const transport::TransportProblem& p, const ZoneSettings& st, ProgressSink* progress) {
  const auto t_start = Clock::now();
  p.validate();
  require(st.zone_size > 0 && st.rays_per_zone > 0 && st.tolerance > 0 && st.max_iterations > 0,
          "solve_zone: zone_size, rays_per_zone, tolerance and max_iterations must be > 0");
  transport::TransportResult res = empty_result(p);
  res.bands.assign(std::size_t(p.num_bands), {});
  res.tolerance = st.tolerance;
  // The smoothed exchange areas conserve exactly, so the collided field balances to the
  // linear solve's residual (header); raw ones promise nothing.
  res.balance_limit = st.smoothing ? 10 * st.tolerance : 0.0;

  auto t0 = Clock::now();
  const Zones z = build_zones(p, st);
  const double seconds_zones = seconds_since(t0);
  note_left_out(p, st, z, res);
  res.metrics = {
      {"surface_zones", double(z.np)}, {"gas_zones", double(z.ng)}, {"extinction_classes", double(z.classes.size())}};
  if (z.total_source <= 0) {
    res.left_out.push_back(
        "no collided-light source (no exitance, no reflected direct light, no first-collision "
        "source, no emission): the collided field is zero");
    res.iterations = 0;
    res.residual = 0;
    transport::compute_energy_balance(p, res);
    res.metrics.push_back({"seconds_total", seconds_since(t_start)});
    return res;
  }
  check_memory(st, z);

  // Phase 2a, exchange areas: direct exchange areas by ray shooting through the tets.
  t0 = Clock::now();
  const RaySettings rs{st.rays_per_zone, st.seed};
  ExchangeAreas ex = direct_exchange_areas(p, z.gas, z.faces, z.classes, rs, progress);
  const double seconds_exchange = seconds_since(t0);
  t0 = Clock::now();
  const SmoothingReport sm = smooth(st, z, ex, progress, res);
  const double seconds_smoothing = seconds_since(t0);

  t0 = Clock::now();
  const Radiosities rad = solve_bands(p, st, z, ex, progress, res);
  const double seconds_solve = seconds_since(t0);

  store_walls(p, z, rad, res);
  t0 = Clock::now();
  store_tets(p, st, z, rs, rad, progress, res);
  const double seconds_gather = seconds_since(t0);
  store_sources(p, res);

  // Phase 5, balance: the collided field's energy balance, stored with the solution.
  transport::compute_energy_balance(p, res);
  res.metrics.insert(res.metrics.end(),
                     {{"unknowns", double(rad.unknowns)},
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
