// DOM solver physics on Kuhn box meshes: equilibrium of an isothermal enclosure (exact for
// any albedo, g, wall emissivity), energy balance, the thick limit, thread independence, and
// the collided-source coefficients.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "solver/dom/dom_solver.h"
#include "tests/solver/dom/dom_scenes.h"

namespace vst::dom {
namespace {

constexpr double kPi = std::numbers::pi;

double metric(const transport::TransportResult& r, const std::string& name) {
  for (const auto& [k, v] : r.metrics)
    if (k == name) return v;
  return -1;
}

// An isothermal enclosure: gas at B with any albedo and g, walls at B with emissivity eps
// (M_e = eps pi B, rho = 1 - eps). Exact: L = B everywhere, G = 4 pi B, E = pi B. Exact in the
// DOM too with S4..S8, whose half-range moment is exactly pi on the axis-aligned walls (other
// sets emit J / H_in from walls, which conserves the flux but not the equilibrium radiance).
TEST(DomSolver, IsothermalEnclosureStaysInEquilibrium) {
  struct C {
    double kappa, sigma, g, eps;
    const char* q;
    Scheme scheme;
  };
  for (const C& c : {C{1.0, 0.0, 0.0, 1.0, "S4", Scheme::Step}, C{0.1, 2.0, 0.0, 0.5, "S8", Scheme::Exponential},
                     C{0.01, 3.0, 0.9, 0.3, "S6", Scheme::Exponential}, C{0.0005, 5.0, 0.98, 0.5, "S8", Scheme::Step}}) {
    SCOPED_TRACE(std::string(c.q) + " g=" + std::to_string(c.g));
    testing::GreyBox box;
    box.cells = {3, 3, 3};
    box.kappa = c.kappa;
    box.sigma_s = c.sigma;
    box.g = c.g;
    box.B = 1.0;
    box.rho = 1 - c.eps;
    box.wall_exitance = c.eps * kPi;
    testing::Scene sc(box);
    DomSettings s;
    s.quadrature = parse_quadrature(c.q);
    s.scheme = c.scheme;
    s.tolerance = 1e-10;
    const auto r = solve_dom(sc.problem, s);
    EXPECT_TRUE(r.converged);
    double eG = 0, eE = 0;
    for (double G : r.frame.tet_fluence) eG = std::max(eG, std::abs(G / (4 * kPi) - 1));
    for (double E : r.frame.patch_irradiance) eE = std::max(eE, std::abs(E / kPi - 1));
    EXPECT_LT(eG, 1e-7);
    EXPECT_LT(eE, 1e-7);
    std::printf("max |G/4piB - 1| = %.1e, max |E/piB - 1| = %.1e\n", eG, eE);
    EXPECT_LT(r.balance.rel_error, 1e-8);
    std::printf("%s albedo %.4f g %.2f: %d sweeps, residual %.1e\n", c.q, c.sigma / (c.kappa + c.sigma), c.g, r.iterations,
                r.residual);
  }
}

TEST(DomSolver, HotGasColdWallsConservesEnergy) {
  for (double g : {0.0, 0.8}) {
    testing::GreyBox box;
    box.kappa = 0.5;
    box.sigma_s = 1.5;
    box.g = g;
    box.B = 1.0;
    box.rho = 0.4;
    box.node_jitter = 0.25;
    testing::Scene sc(box);
    DomSettings s;
    s.tolerance = 1e-9;
    const auto r = solve_dom(sc.problem, s);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(r.balance.rel_error, 1e-7);
    for (double G : r.frame.tet_fluence) {
      EXPECT_GT(G, 0);
      EXPECT_LT(G, 4 * kPi);  // cold walls: below the gas blackbody
    }
    EXPECT_EQ(r.sh_order, g == 0 ? 0 : 3);
    // c_00 = sqrt(4 pi) (sigma_s G / 4 pi + kappa B) for any phase function.
    const int K = (r.sh_order + 1) * (r.sh_order + 1);
    for (std::size_t t = 0; t < sc.domain.mesh.num_tets(); ++t)
      EXPECT_NEAR(r.frame.tet_source[t * std::size_t(K)],
                  std::sqrt(4 * kPi) * (1.5 * r.frame.tet_fluence[t] / (4 * kPi) + 0.5), 1e-9);
    std::printf("g %.1f: balance %.2e, %d sweeps, %g cycles broken\n", g, r.balance.rel_error, r.iterations,
                metric(r, "cycles_broken"));
  }
}

TEST(DomSolver, ResultsDoNotDependOnTheThreadCount) {
  testing::GreyBox box;
  box.kappa = 0.3;
  box.sigma_s = 2.0;
  box.g = 0.6;
  box.B = 1.0;
  box.rho = 0.5;
  box.node_jitter = 0.3;
  testing::Scene sc(box);
  DomSettings s;
  s.quadrature = parse_quadrature("S6");
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto r1 = solve_dom(sc.problem, s);
  omp_set_num_threads(3);
  const auto r3 = solve_dom(sc.problem, s);
  omp_set_num_threads(saved);
  EXPECT_EQ(r1.frame.tet_fluence, r3.frame.tet_fluence);
  EXPECT_EQ(r1.frame.patch_irradiance, r3.frame.patch_irradiance);
  EXPECT_EQ(r1.frame.tet_source, r3.frame.tet_source);
  EXPECT_EQ(r1.iterations, r3.iterations);
}

TEST(DomSolver, AbsorbingOnlyNeedsOneSweep) {
  testing::GreyBox box;
  box.kappa = 1.0;
  box.B = 1.0;
  testing::Scene sc(box);
  const auto r = solve_dom(sc.problem, DomSettings{});
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT(r.balance.rel_error, 1e-12);
  bool said = false;
  for (const auto& l : r.left_out) said = said || l.find("no scattering") != std::string::npos;
  EXPECT_TRUE(said);
}

}  // namespace
}  // namespace vst::dom
