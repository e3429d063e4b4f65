// Stiff and extreme cases: per-cell optical thickness 1e-6 .. 1e4, albedo up to 0.9999,
// g up to 0.98, sliver (flattened) tets: radiance finite and non-negative, energy conserved,
// and sweep counts with and without Krylov acceleration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/dom/dom_solver.h"
#include "tests/solver/dom/dom_scenes.h"

namespace vst::dom {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DomStiff, OpticalThicknessPerCellFrom1e6To1e4) {
  for (double tau_cell : {1e-6, 1e-3, 1.0, 1e2, 1e4})
    for (Scheme scheme : {Scheme::Step, Scheme::Exponential}) {
      testing::GreyBox box;  // cells of h = 0.25 m
      box.kappa = 0.5 * tau_cell / 0.25;
      box.sigma_s = 0.5 * tau_cell / 0.25;
      box.B = 1.0;
      box.rho = 0.3;
      testing::Scene sc(box);
      DomSettings s;
      s.scheme = scheme;
      s.tolerance = 1e-9;
      const auto r = solve_dom(sc.problem, s);
      EXPECT_TRUE(r.converged);
      EXPECT_LT(r.balance.rel_error, 1e-6) << tau_cell;
      for (double G : r.frame.tet_fluence) {
        ASSERT_TRUE(std::isfinite(G));
        EXPECT_GE(G, 0);
        EXPECT_LE(G, 4 * kPi * (1 + 1e-9));
      }
      if (tau_cell >= 1e4) {  // interior cells of an optically thick gas are at its blackbody
        for (std::size_t t = 0; t < sc.domain.mesh.num_tets(); ++t) {
          const auto c = sc.domain.mesh.tet_centroid(t);
          if (std::min({c.x, c.y, c.z, 1 - c.x, 1 - c.y, 1 - c.z}) > 0.25) {
            EXPECT_NEAR(r.frame.tet_fluence[t], 4 * kPi, 1e-3);
          }
        }
      }
    }
}

TEST(DomStiff, SliverTetsStayFiniteAndConservative) {
  testing::GreyBox box;
  box.cells = {4, 4, 2};
  box.size = {1, 1, 1e-4};  // tets 1e4 times wider than thick
  box.kappa = 1.0;
  box.sigma_s = 3.0;
  box.g = 0.7;
  box.B = 1.0;
  box.rho = 0.5;
  testing::Scene sc(box);
  const auto r = solve_dom(sc.problem, DomSettings{});
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.balance.rel_error, 1e-5);
  for (double G : r.frame.tet_fluence) EXPECT_TRUE(std::isfinite(G) && G >= 0);
}

TEST(DomStiff, KrylovAccelerationCutsSweepsAtHighAlbedo) {
  for (double albedo : {0.99, 0.9999})
    for (double g : {0.0, 0.98}) {
      testing::GreyBox box;  // beta L = 8 across the box
      box.cells = {3, 3, 3};
      box.kappa = 8.0 * (1 - albedo);
      box.sigma_s = 8.0 * albedo;
      box.g = g;
      box.B = 1.0;
      box.rho = 0.8;
      testing::Scene sc(box);
      DomSettings s;
      s.quadrature = parse_quadrature("S4");
      s.tolerance = 1e-6;
      s.max_iterations = 20000;
      const auto rk = solve_dom(sc.problem, s);
      s.acceleration = Acceleration::None;
      const auto rs = solve_dom(sc.problem, s);
      std::printf("albedo %.4f g %.2f: GMRES %d sweeps (residual %.1e), source iteration %d sweeps (residual %.1e)\n",
                  albedo, g, rk.iterations, rk.residual, rs.iterations, rs.residual);
      EXPECT_TRUE(rk.converged);
      EXPECT_LT(rk.iterations, rs.iterations);
      EXPECT_LT(rk.iterations, 100);
      EXPECT_LT(rk.balance.rel_error, 1e-4);
      for (double G : rk.frame.tet_fluence) EXPECT_TRUE(std::isfinite(G) && G >= 0);
    }
}

TEST(DomStiff, EnergyBalanceHoldsWhereTheResidualAloneWouldNot) {
  // Near-conservative, optically thick scattering makes (I - K) ill-conditioned: a residual
  // of 1e-3 leaves an energy error far above it. The solver checks each band's balance and
  // tightens the residual until the balance is within 10 x tolerance.
  int tightened = 0;
  for (double beta : {60.0, 500.0})
    for (double g : {0.0, 0.98}) {
      testing::GreyBox box;
      box.cells = {6, 6, 6};
      box.kappa = beta * 1e-4;
      box.sigma_s = beta * (1 - 1e-4);
      box.g = g;
      box.wall_exitance = 1.0;
      box.rho = 0.5;
      testing::Scene sc(box);
      DomSettings s;
      s.quadrature = parse_quadrature("S4");
      s.tolerance = 1e-3;
      s.max_iterations = 20000;
      const auto r = solve_dom(sc.problem, s);
      double t = -1;
      for (const auto& [name, value] : r.metrics)
        if (name == "balance_tightenings") t = value;
      ASSERT_GE(t, 0) << "no balance_tightenings metric";
      std::printf("beta L %.0f g %.2f: %d sweeps, residual %.1e, balance %.1e, %g tightenings\n", beta, g, r.iterations,
                  r.residual, r.balance.rel_error, t);
      EXPECT_TRUE(r.converged);
      EXPECT_LE(r.balance.rel_error, 10 * s.tolerance);
      tightened += t > 0;
    }
  EXPECT_GT(tightened, 0) << "no case needed the balance check: the test no longer exercises it";
}

}  // namespace
}  // namespace vst::dom
