// grading_lights(): the case's point-like lights as the mesh stage's wall-grading lights, with
// the relative intensity I / (Phi / 4 pi) of the solver's own light models.
#include "solver/direct/grading_lights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include "core/case.h"

namespace vst::direct {
namespace {

// The mean of i over the sphere (midpoint rule in cos(theta) and phi).
double sphere_mean(const mesh::GradingLight& g) {
  const int n_mu = 400, n_phi = 64;
  double sum = 0;
  for (int i = 0; i < n_mu; ++i)
    for (int j = 0; j < n_phi; ++j) {
      const double mu = -1 + 2 * (i + 0.5) / n_mu, phi = 2 * M_PI * (j + 0.5) / n_phi, s = std::sqrt(1 - mu * mu);
      sum += g.relative_intensity({s * std::cos(phi), s * std::sin(phi), mu});
    }
  return sum / (n_mu * n_phi);
}

TEST(GradingLights, RelativeIntensityAveragesToOneOverTheSphere) {
  const Case c = load_case(std::filesystem::path(VST_SOURCE_DIR) / "cases/corridor/case.toml");
  const auto lights = grading_lights(c);
  ASSERT_FALSE(lights.empty());
  for (const auto& g : lights) {
    // i = I 4 pi / Phi, so its mean over all directions is 1 for every light.
    EXPECT_NEAR(sphere_mean(g), 1.0, 1e-2) << g.name;
    // The corridor's downlights send nothing up to the ceiling and most of their light down.
    EXPECT_EQ(g.relative_intensity({0, 0, 1}), 0.0) << g.name;
    EXPECT_GT(g.relative_intensity({0, 0, -1}), 1.0) << g.name;
  }
}

TEST(GradingLights, PointLightIsIsotropicAndDarkLightsAreLeftOut) {
  Case c;
  c.file = "case.toml";
  Light on;
  on.name = "bulb";
  on.type = Light::Type::Point;
  on.position = {1, 2, 3};
  on.intensity = 10;
  Light off = on;
  off.name = "off";
  off.intensity = 0;
  c.lights = {on, off};
  const auto lights = grading_lights(c);
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(lights[0].name, "bulb");
  EXPECT_EQ(lights[0].position, glm::dvec3(1, 2, 3));
  for (const glm::dvec3 d : {glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), glm::normalize(glm::dvec3(1, 1, 1))})
    EXPECT_NEAR(lights[0].relative_intensity(d), 1.0, 1e-12);
}

}  // namespace
}  // namespace vst::lights
