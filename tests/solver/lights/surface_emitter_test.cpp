// Luminous surfaces: luminance units, Lambertian illuminance, textured signs, orientation.
#include "solver/lights/surface_emitter.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "solver/optics/cie.h"

using namespace vst::lights;
using vst::optics::BandSet;

namespace {

const std::filesystem::path kExit = std::filesystem::path(VST_SHARED_DIR) / "assets" / "exit_sign.png";

// Form factor from a differential area to a parallel rectangle a x b whose corner lies on the
// area's normal at distance c (Howell, A Catalog of Radiation Heat Transfer Configuration
// Factors, B-3): F = 1/(2 pi) [A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + B/sqrt(1+B^2) atan(A/sqrt(1+B^2))].
double corner_form_factor(double a, double b, double c) {
  double A = a / c, B = b / c;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
      (2 * std::numbers::pi);
}

}  // namespace

TEST(SurfaceEmitter, LuminanceIsWhatAnObserverSees) {
  BandSet bands = BandSet::rgb();
  auto e = std::make_shared<const SurfaceEmission>(100.0, vst::Rgb(1.0), nullptr, bands);
  // Ceiling panel 2 m x 1 m at z = 3, facing down (edge_u x edge_v = -z).
  RectangleEmitter panel("panel", {{0, 0, 3}, {0, 1, 0}, {2, 0, 0}}, e);
  EXPECT_NEAR(glm::length(panel.normal() - glm::dvec3(0, 0, -1)), 0.0, 1e-15);
  // An emitting surface of 100 cd/m^2 seen in vacuum has luminance 100 cd/m^2, from any angle in front.
  EXPECT_NEAR(bands.luminance(panel.radiance({0.3, 0.6}, glm::normalize(glm::dvec3(0.5, 0.2, -1)))), 100.0, 1e-12);
  EXPECT_EQ(bands.luminance(panel.radiance({0.3, 0.6}, {0, 0, 1})), 0.0);  // one-sided
  EXPECT_NEAR(panel.luminous_flux(), std::numbers::pi * 100 * 2, 1e-9);    // M = pi L
}

TEST(SurfaceEmitter, IlluminanceBelowACornerMatchesTheFormFactor) {
  BandSet bands = BandSet::rgb();
  auto e = std::make_shared<const SurfaceEmission>(250.0, vst::Rgb(1.0, 0.9, 0.7), nullptr, bands);
  RectangleEmitter panel("panel", {{0, 0, 1}, {0, 1, 0}, {2, 0, 0}}, e);
  const glm::dvec3 p(0, 0, 0), n(0, 0, 1);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0, 1);
  const int samples = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < samples; ++i) {
    LightSample s = panel.sample_incident(p, {u(rng), u(rng)});
    ASSERT_GT(s.pdf, 0);
    ASSERT_NEAR(panel.pdf_incident(p, s.wi), s.pdf, 1e-9 * s.pdf);
    double v = bands.luminance(s.value) * std::max(0.0, glm::dot(n, s.wi)) / s.pdf;
    sum += v;
    sum2 += v * v;
  }
  double mean = sum / samples, sd = std::sqrt((sum2 / samples - mean * mean) / samples);
  double exact = std::numbers::pi * 250 * corner_form_factor(2, 1, 1);  // E = pi L F
  EXPECT_NEAR(mean, exact, 4 * sd);
  EXPECT_LT(sd / exact, 5e-3);
  // Behind the panel nothing arrives, and rays that miss it have zero pdf.
  EXPECT_EQ(panel.sample_incident({0.5, 0.5, 2}, {0.5, 0.5}).pdf, 0.0);
  EXPECT_EQ(panel.pdf_incident(p, glm::normalize(glm::dvec3(5, 0, 1))), 0.0);
}

TEST(SurfaceEmitter, TexturedSignKeepsTheMeanLuminance) {
  BandSet bands = BandSet::rgb();
  vst::Material m;
  m.luminance = 100;
  m.texture = kExit;
  SurfaceEmission e(m, bands);
  ASSERT_TRUE(e.textured());
  // Mean over the texel centres (the exact area mean of the bilinear lookup) is the material's.
  EmissionTexture t = EmissionTexture::load(kExit);
  double sum = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x) sum += e.luminance({(x + 0.5) / t.width(), 1 - (y + 0.5) / t.height()});
  EXPECT_NEAR(sum / (t.width() * t.height()), 100.0, 1e-9);
  // White letters against safety green: the image's own luminance ratio 1 / Y(green) with
  // Y(green) = 0.7152 * 0.262251 + 0.0722 * 0.0512695 = 0.191264 (by hand): 5.228 : 1.
  EXPECT_NEAR(e.max_luminance() / e.min_luminance(), 1 / 0.191264, 2e-3);
  EXPECT_GT(e.max_luminance(), 100.0);
  EXPECT_LT(e.min_luminance(), 100.0);
  RectangleEmitter sign("exit", upright_frame({0, 1, 2}, {0, 1.5, 2.2}, {1, 0, 0}),
                        std::make_shared<const SurfaceEmission>(e));
  EXPECT_NEAR(sign.luminous_flux(), std::numbers::pi * 100 * 0.5 * 0.2, 1e-9);
}

TEST(SurfaceEmitter, UprightFrameReadsFromTheFront) {
  // Wall facing +x: a viewer at +x looking -x has +y on the right and +z up.
  RectangleFrame f = upright_frame({0, 1, 0}, {0, 3, 1}, {1, 0, 0});
  EXPECT_EQ(f.origin, glm::dvec3(0, 1, 0));
  EXPECT_EQ(f.edge_u, glm::dvec3(0, 2, 0));
  EXPECT_EQ(f.edge_v, glm::dvec3(0, 0, 1));
  // Facing -x: right is -y, so the picture starts at the high-y edge.
  RectangleFrame g = upright_frame({0, 1, 0}, {0, 3, 1}, {-1, 0, 0});
  EXPECT_EQ(g.origin, glm::dvec3(0, 3, 0));
  EXPECT_EQ(g.edge_u, glm::dvec3(0, -2, 0));
  // Floor facing up: image up = +y, right = +x; normal = edge_u x edge_v.
  RectangleFrame h = upright_frame({0, 0, 0}, {2, 1, 0}, {0, 0, 1});
  EXPECT_EQ(h.edge_u, glm::dvec3(2, 0, 0));
  EXPECT_EQ(glm::normalize(glm::cross(h.edge_u, h.edge_v)), glm::dvec3(0, 0, 1));
  // With a 2 x 2 red/green over blue/white texture, the viewer's top-left corner is red.
  BandSet bands = BandSet::rgb();
  auto tex = std::make_shared<const EmissionTexture>(EmissionTexture(2, 2, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}));
  RectangleEmitter wall("w", f, std::make_shared<const SurfaceEmission>(10.0, vst::Rgb(1.0), tex, bands));
  BandSpectrum top_left = wall.radiance({0.01, 0.99}, {1, 0, 0});
  EXPECT_GT(top_left[0], 10 * top_left[1]);
}

TEST(SurfaceEmitter, EmissionSamplesAreCosineWeighted) {
  BandSet bands = BandSet::rgb();
  RectangleEmitter panel("p", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                         std::make_shared<const SurfaceEmission>(40.0, vst::Rgb(1.0), nullptr, bands));
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(0, 1);
  double sum = 0;
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    EmissionSample e = panel.sample_emission({u(rng), u(rng)}, {u(rng), u(rng)});
    ASSERT_GT(e.direction.z, 0);
    ASSERT_NEAR(e.pdf_direction, e.direction.z / std::numbers::pi, 1e-12);
    sum += bands.luminance(e.value) * e.direction.z / (e.pdf_position * e.pdf_direction);
  }
  // L cos / (pdf_A pdf_omega) = pi L A exactly for every sample.
  EXPECT_NEAR(sum / n, panel.luminous_flux(), 1e-9 * panel.luminous_flux());
}
