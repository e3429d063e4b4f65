// The one generator and seed mixer of every stage (core/random.h): pinned to its published
// algorithm (SplitMix64), so a stored seed gives the same stream on every platform and build.
#include "core/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace vst {
namespace {

TEST(Rng, IsSplitMix64) {
  // SplitMix64's reference first output for seed 0 (Vigna's splitmix64.c).
  Rng r(0);
  EXPECT_EQ(r.bits(), 0xE220A8397B1DCDAFull);
  Rng a(12345), b(12345);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.bits(), b.bits());
}

TEST(Rng, UniformInUnitIntervalWithMeanAndVarianceOfU01) {
  Rng r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(var, 1.0 / 12, 2e-3);
  // uniform2 draws x, then y, from the same stream.
  Rng s(9), t(9);
  const glm::dvec2 u = s.uniform2();
  EXPECT_EQ(u.x, t.uniform());
  EXPECT_EQ(u.y, t.uniform());
}

TEST(MixSeed, PinnedValues) {
  static_assert(mix_seed(0, 0) == 0x74BFFC1F1533ED0Cull, "mix_seed is constexpr and fixed");
  EXPECT_EQ(mix_seed(1, 2), 0x16A88B8DD2BE5C06ull);
  // More indices chain through the same mixer.
  EXPECT_EQ(mix_seed(1, 2, 3), mix_seed(mix_seed(1, 2), 3));
  EXPECT_EQ(mix_seed(1, 2, 3), 0x074835895D3D2A88ull);
  EXPECT_EQ(mix_seed(1, 2, 3, 4), mix_seed(mix_seed(mix_seed(1, 2), 3), 4));
}

TEST(MixSeed, SeparatesNeighbours) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t a = 0; a < 100; ++a)
    for (std::uint64_t b = 0; b < 100; ++b) seen.insert(mix_seed(a, b));
  EXPECT_EQ(seen.size(), 10000u);
  // Streams of neighbouring seeds do not overlap in their first values.
  std::set<std::uint64_t> values;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    Rng r(mix_seed(42, i));
    for (int k = 0; k < 10; ++k) values.insert(r.bits());
  }
  EXPECT_EQ(values.size(), 10000u);
}

TEST(MixSeed, BitsOfNeighbouringIndicesAreUncorrelated) {
  // Avalanche between b and b + 1: each output bit flips with probability 1/2.
  const int n = 4096;
  int flips[64] = {};
  for (std::uint64_t b = 0; b < std::uint64_t(n); ++b) {
    const std::uint64_t d = mix_seed(3, b) ^ mix_seed(3, b + 1);
    for (int k = 0; k < 64; ++k) flips[k] += int((d >> k) & 1u);
  }
  for (int k = 0; k < 64; ++k) EXPECT_NEAR(flips[k], n / 2, 5 * std::sqrt(n / 4.0)) << "bit " << k;
}

}  // namespace
}  // namespace vst
