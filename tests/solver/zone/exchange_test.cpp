// Direct exchange areas and their smoothing against exact view factors and the invariants of
// the zone method (reciprocity, conservation), Modest, Radiative Heat Transfer, 3rd ed., ch. 18.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <omp.h>

#include "solver/zone/exchange.h"
#include "solver/zone/smoothing.h"
#include "solver/zone/zones.h"
#include "tests/solver/zone/zone_scene.h"

namespace vst::zone {
namespace {

using testing::homogeneous;
using testing::Scene;
using testing::zone_box;

// Parallel, directly opposed equal rectangles a x b at distance c (Howell's catalogue, C-11).
double parallel_rectangles(double a, double b, double c) {
  const double X = a / c, Y = b / c;
  const double t = std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
      X * std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)) +
      Y * std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) - X * std::atan(X) - Y * std::atan(Y);
  return 2.0 / (std::numbers::pi * X * Y) * t;
}

struct Exchange {
  GasZones zones;
  PatchFaces faces;
  ExtinctionClasses classes;
  ExchangeAreas ex;
};
Exchange exchange(const Scene& s, double zone_size, int rays) {
  Exchange e;
  e.zones = make_gas_zones(s.problem, zone_size);
  e.faces = patch_faces(s.mesh);
  e.classes = extinction_classes(s.problem);
  e.ex = direct_exchange_areas(s.problem, e.zones, e.faces, e.classes, RaySettings{rays, 7});
  return e;
}

// Index of the patch opposite to patch i in a one-patch-per-wall cube.
std::size_t opposite(const mesh::TetMesh& m, std::size_t i) {
  for (std::size_t j = 0; j < m.patches.size(); ++j)
    if (glm::dot(m.patches[i].normal, m.patches[j].normal) < -0.5) return j;
  return i;
}

TEST(ZoneExchange, VacuumCubeMatchesExactViewFactors) {
  for (double jitter : {0.0, 0.3}) {
    Scene s(zone_box({4, 4, 4}, {1, 1, 1}, 1, jitter), direct::MediumOptics::vacuum(1));
    // Hit/miss of the walls is the only noise; the Halton points converge about as N^-0.6
    // for this discontinuous 4-D integrand (measured: 5 % at 1e3 rays, 0.5 % at 6.4e4).
    Exchange e = exchange(s, 0.5, 64000);
    ASSERT_EQ(e.ex.size(), 6u);
    EXPECT_EQ(e.ex.lost, 0u);
    const double F_opp = parallel_rectangles(1, 1, 1), F_adj = (1 - F_opp) / 4;  // cube symmetry
    Eigen::MatrixXd& S = e.ex.S[0];
    for (int i = 0; i < 6; ++i) {
      // Every ray ends on a wall, so the raw rows already conserve.
      EXPECT_NEAR(S.row(i).sum(), 1.0, 1e-12);
      EXPECT_EQ(S(i, i), 0.0);
    }
    smooth_exchange_areas(S, e.ex.target[0], 4000);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_NEAR(S.row(Eigen::Index(i)).sum(), 1.0, 1e-12);
      for (std::size_t j = 0; j < 6; ++j) {
        EXPECT_EQ(S(Eigen::Index(i), Eigen::Index(j)), S(Eigen::Index(j), Eigen::Index(i)));
        if (i == j) continue;
        const double F = j == opposite(s.mesh, i) ? F_opp : F_adj;
        EXPECT_NEAR(S(Eigen::Index(i), Eigen::Index(j)), F, 1.2e-2 * F) << i << " " << j;
      }
    }
  }
}

TEST(ZoneExchange, AbsorbingScatteringCubeConservesAndIsReciprocal) {
  Scene s(zone_box({6, 6, 6}, {1, 1, 1}, 2), homogeneous(6 * 6 * 6 * 6, {1.0}, {0.5}));
  Exchange e = exchange(s, 0.5, 20000);
  ASSERT_EQ(e.zones.size(), 8u);
  const std::size_t np = e.ex.num_patches, N = e.ex.size();
  ASSERT_EQ(np, 24u);
  Eigen::MatrixXd S = e.ex.S[0];
  const Eigen::VectorXd& T = e.ex.target[0];
  EXPECT_NEAR(T(Eigen::Index(np)), 4 * 1.5 * 0.125, 1e-12);  // 4 beta V of a 0.5 m cube
  // Raw rows conserve (each ray's share is deposited in full; homogeneous zones).
  for (std::size_t i = 0; i < N; ++i)
    EXPECT_NEAR(S.row(Eigen::Index(i)).sum(), T(Eigen::Index(i)), 1e-9 * T(Eigen::Index(i)));
  // Raw reciprocity holds to the sampling noise for the large entries (a gas zone's rays hit a
  // 0.5 m patch ~400 times: 5 % noise).
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      const double a = S(Eigen::Index(i), Eigen::Index(j)), b = S(Eigen::Index(j), Eigen::Index(i));
      if (a + b > 0.05 * T(Eigen::Index(i))) { EXPECT_NEAR(a, b, 0.12 * (a + b) / 2) << i << " " << j; }
    }
  const SmoothingReport r = smooth_exchange_areas(S, T, 4000);
  EXPECT_LT(r.rms_rel_correction, 0.02);
  EXPECT_EQ(r.clamped, 0);
  for (std::size_t i = 0; i < N; ++i) {
    EXPECT_NEAR(S.row(Eigen::Index(i)).sum(), T(Eigen::Index(i)), 1e-10 * T(Eigen::Index(i)));
    for (std::size_t j = 0; j < N; ++j) {
      EXPECT_EQ(S(Eigen::Index(i), Eigen::Index(j)), S(Eigen::Index(j), Eigen::Index(i)));
      EXPECT_GE(S(Eigen::Index(i), Eigen::Index(j)), 0.0);
    }
  }
}

// Optically thin limit (Modest eq. 18.10 with tau -> 1): s_i g = beta ∫_V cos th / (pi r^2) dV
// = beta A_i <L>_i, <L>_i the mean chord of cosine-distributed rays from wall i. Such rays from
// the whole surface of a convex body are mu-random chords, whose mean is Cauchy's 4 V / S
// (2/3 m for the unit cube; each wall alike by symmetry). And ss_ij -> A_i F_ij.
TEST(ZoneExchange, ThinMediumSurfaceExchangeTendsToViewFactors) {
  Scene s(zone_box({4, 4, 4}, {1, 1, 1}, 1), homogeneous(4 * 4 * 4 * 6, {1e-6}, {0.0}));
  Exchange e = exchange(s, 1.0, 16000);
  const Eigen::MatrixXd& S = e.ex.S[0];
  const double F_opp = parallel_rectangles(1, 1, 1);
  for (Eigen::Index i = 0; i < 6; ++i) {
    EXPECT_NEAR(S(i, Eigen::Index(opposite(s.mesh, std::size_t(i)))), F_opp, 2.5e-2 * F_opp);
    EXPECT_NEAR(S(i, 6), 1e-6 * 2.0 / 3.0, 1e-2 * 1e-6 * 2.0 / 3.0);
  }
}

TEST(ZoneExchange, ExtinctionClassesShareIdenticalBands) {
  Scene grey(zone_box({2, 2, 2}, {1, 1, 1}, 1), homogeneous(48, {0.3, 0.3, 0.3}, {0.1, 0.1, 0.1}));
  EXPECT_EQ(extinction_classes(grey.problem).size(), 1);
  Scene spectral(zone_box({2, 2, 2}, {1, 1, 1}, 1), homogeneous(48, {0.3, 0.2, 0.3}, {0.1, 0.2, 0.2}));
  const ExtinctionClasses c = extinction_classes(spectral.problem);  // beta 0.4, 0.4, 0.5
  EXPECT_EQ(c.size(), 2);
  EXPECT_EQ(c.class_of_band[0], c.class_of_band[1]);
  EXPECT_NE(c.class_of_band[0], c.class_of_band[2]);
}

TEST(ZoneExchange, IndependentOfThreadCount) {
  Scene s(zone_box({4, 4, 4}, {1, 1, 1}, 2, 0.2), homogeneous(4 * 4 * 4 * 6, {0.7}, {0.7}));
  omp_set_num_threads(1);
  const Exchange a = exchange(s, 0.5, 500);
  omp_set_num_threads(2);
  const Exchange b = exchange(s, 0.5, 500);
  EXPECT_TRUE(a.ex.S[0] == b.ex.S[0]);
}

TEST(ZoneSmoothing, RestoresReciprocityAndConservationOfAPerturbedMatrix) {
  // Exact exchange areas of the unit cube (6 walls), perturbed by +-5 % without symmetry.
  const double F_opp = parallel_rectangles(1, 1, 1), F_adj = (1 - F_opp) / 4;
  Scene s(zone_box({1, 1, 1}, {1, 1, 1}, 1), direct::MediumOptics::vacuum(1));
  Eigen::MatrixXd exact(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      exact(i, j) = i == j ? 0.0 : (std::size_t(j) == opposite(s.mesh, std::size_t(i)) ? F_opp : F_adj);
  const Eigen::VectorXd target = Eigen::VectorXd::Ones(6);
  Eigen::MatrixXd S = exact;
  SmoothingReport r0 = smooth_exchange_areas(S, target, 10);
  EXPECT_LT(r0.max_rel_correction, 1e-13);  // an exact matrix is left alone
  Eigen::MatrixXd P = exact;
  std::uint64_t state = 12345;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      P(i, j) *= 1.0 + 0.1 * (double(state >> 11) / 9007199254740992.0 - 0.5);
    }
  for (int dense_threshold : {10, 0}) {  // LDLT and conjugate gradients
    S = P;
    const SmoothingReport r = smooth_exchange_areas(S, target, dense_threshold);
    EXPECT_GT(r.raw_conservation, 0.0);
    EXPECT_LT(r.max_rel_correction, 0.1);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(S.row(i).sum(), 1.0, 1e-12);
      EXPECT_EQ(S(i, i), 0.0);
      for (int j = 0; j < 6; ++j) EXPECT_EQ(S(i, j), S(j, i));
    }
    EXPECT_LT((S - exact).norm(), (P - exact).norm());
  }
}

}  // namespace
}  // namespace vst::zone
