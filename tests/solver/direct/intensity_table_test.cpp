// The octahedral intensity table of a photometric light against the light's own interpolation
// of its web (solver/direct/intensity_table.h).
#include "solver/direct/intensity_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "solver/lights/ies_reader.h"
#include "solver/lights/photometric_light.h"

using namespace vst;

namespace {
const std::filesystem::path kAssets = std::filesystem::path(VST_SHARED_DIR) / "assets";

struct Comparison {
  double worst_lit = 0;  // largest |table - exact| / exact where exact >= 1 % of the peak
  double worst_abs = 0;  // largest |table - exact| / peak anywhere
  int unlit_lit = 0;     // directions the light sends nothing that the table lights
};

Comparison compare(const lights::PhotometricLight& light, const direct::IntensityTable& table) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  double peak = 0;
  std::vector<glm::dvec3> dirs(200000);
  for (auto& d : dirs) {
    d = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    peak = std::max(peak, light.luminous_intensity(d));
  }
  Comparison c;
  for (const auto& d : dirs) {
    const double exact = light.luminous_intensity(d), got = table(d);
    if (exact == 0 && got != 0) ++c.unlit_lit;
    c.worst_abs = std::max(c.worst_abs, std::abs(got - exact) / peak);
    if (exact >= 0.01 * peak) c.worst_lit = std::max(c.worst_lit, std::abs(got - exact) / exact);
  }
  return c;
}
}  // namespace

TEST(IntensityTable, TiltedDownlightMatchesItsWeb) {
  const optics::BandSet bands = optics::BandSet::rgb();
  const lights::PhotometricLight light("dl", {0, 0, 3}, glm::normalize(glm::dvec3(0.3, 0.2, -1)), {1, 0, 0},
                                       lights::read_ies(kAssets / "downlight_1000lm.ies"), 1.0,
                                       bands.emission({1, 1, 1}, 1.0));
  const auto table = direct::IntensityTable::make(light);
  ASSERT_TRUE(table);
  const Comparison c = compare(light, *table);
  std::printf("downlight: worst relative %.2e where lit, %.2e of the peak anywhere\n", c.worst_lit, c.worst_abs);
  EXPECT_EQ(c.unlit_lit, 0);
  // I = (1000/pi) cos(gamma) sampled every 5 degrees, linear in gamma between: the blend of
  // samples 0.02 degrees apart follows its kinks to 7e-6 of the peak (1e-5 relative where lit).
  EXPECT_LT(c.worst_abs, 2e-5);
  EXPECT_LT(c.worst_lit, 3e-5);
}

TEST(IntensityTable, OnlyForRotationallySymmetricWebs) {
  // The emergency luminaire's web has 9 C planes (I depends on C): its exact interpolation stays.
  const optics::BandSet bands = optics::BandSet::rgb();
  const lights::PhotometricLight light("em", {0, 0, 3}, {0, 0, -1}, {0, 1, 0},
                                       lights::read_ies(kAssets / "emergency_200lm.ies"), 1.0,
                                       bands.emission({1, 1, 1}, 1.0));
  EXPECT_FALSE(direct::IntensityTable::make(light));
}
