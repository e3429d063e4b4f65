// Solution: sizes, real spherical harmonics (orthonormal), the isotropic source convention.
#include "solver/solution.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.h"

using namespace vst::solver;

TEST(Solution, EmptyMeansDirectOnly) {
  Solution s;
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(s.frame_for_time(10.0), -1);
}

TEST(Solution, HandMadeIsotropicSource) {
  Solution s(3, 4, 5, 0, {0.0, 30.0, 60.0}, "zone");
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.frame_for_time(40.0), 1);
  s.frames[1].tet_source[(2 * 3 + 1) * 1] = 2.0;  // tet 2, band 1, c_00
  s.frames[1].patch_radiance[3 * 3 + 2] = 7.0;
  s.validate();
  EXPECT_NEAR(s.source(1, 2, 1, {0.3, -0.2, 0.9}), 2.0 / std::sqrt(4 * std::numbers::pi), 1e-15);
  EXPECT_EQ(s.patch_radiance(1, 3, 2), 7.0);
  s.frames[0].tet_fluence.pop_back();
  EXPECT_THROW(s.validate(), vst::Error);
}

TEST(Solution, RealShAreOrthonormal) {
  const int order = 4, k = (order + 1) * (order + 1);
  std::vector<double> gram(static_cast<std::size_t>(k * k), 0.0), y(static_cast<std::size_t>(k), 0.0);
  // Gauss-Legendre in cos(theta) would be exact; a fine midpoint grid is enough for 1e-6.
  const int nt = 400, np = 800;
  for (int i = 0; i < nt; ++i) {
    const double z = -1 + (i + 0.5) * 2.0 / nt, r = std::sqrt(1 - z * z);
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * 2 * std::numbers::pi / np;
      real_sh(order, {r * std::cos(phi), r * std::sin(phi), z}, y.data());
      for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b) gram[std::size_t(a * k + b)] += y[std::size_t(a)] * y[std::size_t(b)];
    }
  }
  const double dw = 4 * std::numbers::pi / (double(nt) * np);
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) EXPECT_NEAR(gram[std::size_t(a * k + b)] * dw, a == b ? 1.0 : 0.0, 2e-4) << a << " " << b;
  // Y_1^0 = sqrt(3 / 4 pi) z and Y_1^1 = sqrt(3 / 4 pi) x (no Condon-Shortley phase).
  real_sh(1, {0.6, 0.0, 0.8}, y.data());
  EXPECT_NEAR(y[2], std::sqrt(3 / (4 * std::numbers::pi)) * 0.8, 1e-14);
  EXPECT_NEAR(y[3], std::sqrt(3 / (4 * std::numbers::pi)) * 0.6, 1e-14);
}
