// The zone solver end to end: analytic enclosure solutions, energy balance, leave-out rules
// that change nothing, dense against iterative solves, thread-count independence and guards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <omp.h>

#include "core/error.h"
#include "solver/zone/zone_solver.h"
#include "tests/solver/zone/zone_scene.h"

namespace vst::zone {
namespace {

using testing::homogeneous;
using testing::Scene;
using testing::zone_box;

constexpr double kPi = std::numbers::pi;

ZoneSettings fast(int rays = 800) {
  ZoneSettings s;
  s.zone_size = 0.5;
  s.rays_per_zone = rays;
  s.tolerance = 1e-10;
  return s;
}

bool left_out_mentions(const transport::TransportResult& r, const std::string& what) {
  return std::any_of(r.left_out.begin(), r.left_out.end(),
                     [&](const std::string& s) { return s.find(what) != std::string::npos; });
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 1e-300, d = 0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d / scale;
}

// Closed isothermal-like enclosure: uniform exitance M and reflectance rho everywhere gives the
// uniform radiosity J = M / (1 - rho) and E = J on every wall (Modest sec. 5.3); an albedo-1
// medium leaves it unchanged and holds G = 4 J (isotropic radiance J / pi). Exact for smoothed
// exchange areas (their rows sum to A and 4 beta V), whatever the sampling noise.
TEST(ZoneSolver, ClosedBoxUniformRadiosity) {
  const double rho = 0.6, M = 1.0, J = M / (1 - rho);
  Scene vac(zone_box({4, 4, 4}, {1, 1, 1}, 3), direct::MediumOptics::vacuum(2));
  vac.uniform_walls(rho, M);
  const auto r = solve_zone(vac.problem, fast());
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(left_out_mentions(r, "no medium"));
  for (std::size_t k = 0; k < r.frame.patch_irradiance.size(); ++k) {
    EXPECT_NEAR(r.frame.patch_irradiance[k], J, 1e-9 * J);
    EXPECT_NEAR(r.frame.patch_radiance[k], rho * J / kPi, 1e-9 * J);
  }
  EXPECT_LT(r.balance.rel_error, 1e-10);

  for (bool gather : {false, true}) {
    Scene s(zone_box({4, 4, 4}, {1, 1, 1}, 3), homogeneous(4 * 4 * 4 * 6, {0.0}, {2.0}));
    s.uniform_walls(rho, M);
    ZoneSettings st = fast();
    st.tet_gather = gather;
    const auto g = solve_zone(s.problem, st);
    for (double E : g.frame.patch_irradiance) EXPECT_NEAR(E, J, 1e-9 * J);
    double GV = 0, V = 0;
    for (std::size_t t = 0; t < s.mesh.num_tets(); ++t) {
      const double Vt = s.mesh.tet_volume(t);
      GV += g.frame.tet_fluence[t] * Vt;
      V += Vt;
      // Zone values are exact; gathered tet values carry the sampling noise of their tets.
      EXPECT_NEAR(g.frame.tet_fluence[t], 4 * J, (gather ? 0.25 : 1e-9) * 4 * J);
      EXPECT_NEAR(g.frame.tet_source[t], std::sqrt(4 * kPi) * 2.0 * g.frame.tet_fluence[t] / (4 * kPi), 1e-12 * J);
    }
    EXPECT_NEAR(GV / V, 4 * J, 1e-9 * J);
    EXPECT_LT(g.balance.rel_error, 1e-9);
  }
}

// Everything at once: two bands of different extinction, emission, a first-collision source,
// direct wall irradiance, reflectances varying per patch and an opening.
Scene& mixed_scene(Scene& s) {
  const std::size_t np = s.mesh.patches.size(), nt = s.mesh.num_tets();
  for (std::size_t i = 0; i < np; ++i)
    for (int b = 0; b < 2; ++b) {
      s.problem.reflectance[i * 2 + std::size_t(b)] = 0.2 + 0.7 * double((i * 7 + std::size_t(b) * 3) % 10) / 10.0;
      s.problem.exitance[i * 2 + std::size_t(b)] = i % 5 == 0 ? 3.0 + b : 0.0;
    }
  s.problem.open[1] = 1;
  s.problem.reflectance[2] = s.problem.reflectance[3] = 0.0;
  s.problem.exitance[2] = 2.0;
  s.problem.patch_direct.irradiance = direct::BandField(np, 2);
  for (std::size_t i = 0; i < np; ++i)
    s.problem.patch_direct.irradiance(i, 0) = s.problem.patch_direct.irradiance(i, 1) = double(i % 4);
  s.problem.tet_direct.source = direct::BandField(nt, 2);
  s.problem.tet_direct.fluence = direct::BandField(nt, 2);
  s.problem.tet_direct.absorbed = direct::BandField(nt, 2);
  s.problem.tet_direct.flux.assign(nt * 2 * 3, 0.0);
  for (std::size_t t = 0; t < nt; ++t)
    for (int b = 0; b < 2; ++b) {
      const double G = 1.0 + double(t % 13);
      s.problem.tet_direct.fluence(t, b) = G;
      s.problem.tet_direct.source(t, b) = s.medium.sigma_s(std::int32_t(t), b) * G;
    }
  return s;
}

TEST(ZoneSolver, EnergyBalanceClosesWithEverySource) {
  Scene s(zone_box({4, 4, 4}, {2, 1.5, 1}, 3, 0.25), homogeneous(4 * 4 * 4 * 6, {0.5, 2.0}, {1.5, 0.5}, {0.2, 0.1}));
  mixed_scene(s);
  const auto r = solve_zone(s.problem, fast());
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.residual, 1e-10);
  EXPECT_LT(r.balance.rel_error, 1e-9);
  EXPECT_GT(r.balance.escaped[0], 0.0);
  EXPECT_GT(r.balance.absorbed_gas[1], 0.0);
  for (double v : r.frame.tet_fluence) EXPECT_GE(v, 0.0);
  // Both bands have their own exchange areas.
  const auto classes =
      std::find_if(r.metrics.begin(), r.metrics.end(), [](auto& m) { return m.first == "extinction_classes"; });
  ASSERT_NE(classes, r.metrics.end());
  EXPECT_EQ(classes->second, 2.0);
}

// Stiff: optical thickness ~1e3 per cell and ~1e-6, albedo 0.9999.
TEST(ZoneSolver, StiffMediaStayFiniteAndConserve) {
  for (auto [kappa, sigma] : {std::pair{1e3, 1e3}, std::pair{1e-6, 1e-6}, std::pair{1e-4, 0.9999}}) {
    Scene s(zone_box({3, 3, 3}, {1, 1, 1}, 2), homogeneous(3 * 3 * 3 * 6, {kappa}, {sigma}, {kappa * 1.0}));
    s.uniform_walls(0.5, 1.0);
    const auto r = solve_zone(s.problem, fast(400));
    EXPECT_TRUE(r.converged);
    EXPECT_LT(r.balance.rel_error, 1e-9) << kappa << " " << sigma;
    for (double v : r.frame.patch_irradiance) EXPECT_TRUE(std::isfinite(v) && v >= 0);
  }
}

// Leaving out black-wall and non-scattering-gas unknowns gives the full system's answer.
TEST(ZoneSolver, SkippingUnneededUnknownsChangesNothing) {
  struct Case {
    double rho, kappa, sigma, emission;
    const char* mention;
  };
  for (const Case& c : {Case{0.0, 0.4, 0.8, 0.3, "black walls"}, Case{0.5, 0.8, 0.0, 0.0, "albedo 0"},
                        Case{0.5, 0.8, 0.0, 0.3, "albedo 0"}}) {
    Scene s(zone_box({4, 4, 4}, {1, 1, 1}, 2), homogeneous(4 * 4 * 4 * 6, {c.kappa}, {c.sigma}, {c.emission}));
    s.uniform_walls(c.rho, 1.0);
    ZoneSettings st = fast(400);
    const auto skipped = solve_zone(s.problem, st);
    st.skip_unneeded = false;
    const auto full = solve_zone(s.problem, st);
    EXPECT_TRUE(left_out_mentions(skipped, c.mention)) << c.mention;
    EXPECT_LT(max_rel_diff(full.frame.patch_irradiance, skipped.frame.patch_irradiance), 1e-10);
    EXPECT_LT(max_rel_diff(full.frame.tet_fluence, skipped.frame.tet_fluence), 1e-10);
    EXPECT_LT(skipped.balance.rel_error, 1e-9);
  }
}

TEST(ZoneSolver, IterativeSolveMatchesDenseAndReportsTheCap) {
  Scene s(zone_box({4, 4, 4}, {1, 1, 1}, 3), homogeneous(4 * 4 * 4 * 6, {0.3}, {1.2}, {0.1}));
  s.uniform_walls(0.8, 1.0);
  ZoneSettings st = fast(400);
  const auto dense = solve_zone(s.problem, st);
  st.dense_threshold = 0;
  st.tolerance = 1e-9;
  const auto it = solve_zone(s.problem, st);
  EXPECT_TRUE(it.converged);
  EXPECT_GT(it.iterations, 1);
  EXPECT_LE(it.residual, 1e-9);
  EXPECT_LT(max_rel_diff(dense.frame.patch_irradiance, it.frame.patch_irradiance), 1e-7);
  EXPECT_LT(it.balance.rel_error, 1e-7);
  st.max_iterations = 1;
  st.tolerance = 1e-14;
  const auto capped = solve_zone(s.problem, st);
  EXPECT_FALSE(capped.converged);
  EXPECT_GT(capped.residual, 1e-14);
}

TEST(ZoneSolver, IndependentOfThreadCount) {
  Scene s(zone_box({3, 3, 3}, {1, 1, 1}, 2, 0.2), homogeneous(3 * 3 * 3 * 6, {0.5, 0.7}, {1.0, 0.5}));
  mixed_scene(s);
  omp_set_num_threads(1);
  const auto a = solve_zone(s.problem, fast(300));
  omp_set_num_threads(2);
  const auto b = solve_zone(s.problem, fast(300));
  EXPECT_EQ(a.frame.patch_irradiance, b.frame.patch_irradiance);
  EXPECT_EQ(a.frame.tet_fluence, b.frame.tet_fluence);
  EXPECT_EQ(a.frame.tet_flux, b.frame.tet_flux);
}

TEST(ZoneSolver, NoSourceGivesZeroAndSaysSo) {
  Scene s(zone_box({2, 2, 2}, {1, 1, 1}, 1), homogeneous(48, {0.5}, {0.5}));
  s.uniform_walls(0.5, 0.0);
  const auto r = solve_zone(s.problem, fast(100));
  EXPECT_TRUE(left_out_mentions(r, "no collided-light source"));
  for (double v : r.frame.patch_irradiance) EXPECT_EQ(v, 0.0);
}

// The radiosity system scatters isotropically: a forward-peaked phase function is physics the
// zone method leaves out, and its result must say so (and must not for isotropic scattering).
TEST(ZoneSolver, AnisotropicScatteringIsReportedAsLeftOut) {
  for (const double g : {0.0, 0.7}) {
    const std::vector<double> kappa{0.5}, sigma_s{0.5};
    std::vector<optics::PhaseFunction> phase{g == 0.0 ? optics::PhaseFunction(optics::IsotropicPhase{})
                                                      : optics::PhaseFunction(optics::HenyeyGreensteinPhase(g))};
    Scene s(zone_box({2, 2, 2}, {1, 1, 1}, 1), direct::MediumOptics::homogeneous(48, kappa, sigma_s, std::move(phase)));
    s.uniform_walls(0.5, 1.0);
    const auto r = solve_zone(s.problem, fast(100));
    EXPECT_EQ(left_out_mentions(r, "scattering anisotropy (g = 0.7)"), g != 0.0) << "g = " << g;
  }
}

TEST(ZoneSolver, OverflowIsANumericalError) {
  Scene s(zone_box({2, 2, 2}, {1, 1, 1}, 1), direct::MediumOptics::vacuum(1));
  s.uniform_walls(0.99, 1.7e308);
  try {
    solve_zone(s.problem, fast(100));
    FAIL() << "expected vst::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Numerical);
    EXPECT_NE(std::string(e.what()).find("patch"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vst::zone
