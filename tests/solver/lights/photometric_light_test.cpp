// Luminaires placed in the scene: orientation, illuminance, flux, tilt.
#include "solver/lights/photometric_light.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "solver/lights/ies_reader.h"

using namespace vst::lights;
using vst::optics::BandSet;

namespace {
const std::filesystem::path kAssets = std::filesystem::path(VST_SHARED_DIR) / "assets";
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

TEST(PhotometricLight, DownlightIlluminanceOnTheFloor) {
  BandSet bands = BandSet::rgb();
  PhotometricLight l("dl", {0, 0, 3}, {0, 0, -1}, {1, 0, 0}, read_ies(kAssets / "downlight_1000lm.ies"), 1.0,
                     bands.emission({1, 1, 1}, 1.0));
  const glm::dvec3 up(0, 0, 1);
  // Straight below: E = I(0) / h^2 = 318.31 / 9.
  LightSample s = l.sample_incident({0, 0, 0}, {0, 0});
  EXPECT_NEAR(bands.luminance(s.value) * glm::dot(up, s.wi) / s.pdf, 318.31 / 9, 1e-9);
  // 1 m aside: gamma = atan(1/3) = 18.4349 deg, I linear between 15 (307.464) and 20 (299.113) deg,
  // E = I cos(gamma) / 10 (hand calculation).
  double gamma = std::atan(1.0 / 3.0) / kDeg, t = (gamma - 15) / 5;
  double i = 307.464 + t * (299.113 - 307.464);
  LightSample a = l.sample_incident({1, 0, 0}, {0, 0});
  EXPECT_NEAR(bands.luminance(a.value) * glm::dot(up, a.wi), i * std::cos(gamma * kDeg) / 10, 1e-9);
  EXPECT_NEAR(l.luminous_flux(), 999.3655, 1e-3);
  EXPECT_NEAR(l.rated_flux(), 1000, 1e-12);
}

TEST(PhotometricLight, OrientationFollowsDirectionAndUp) {
  // Emergency luminaire (bilateral about C0-C180) pointing down with C0 along world +y:
  // C90 = C0 x nadir = +y x -z = -x (anticlockwise seen from above).
  PhotometricLight l("em", {0, 0, 0}, {0, 0, -1}, {0, 1, 0}, read_ies(kAssets / "emergency_200lm.ies"), 1.0,
                     vst::optics::BandSpectrum(3, 1.0));
  auto world = [](glm::dvec3 horizontal, double gamma) {
    return std::sin(gamma * kDeg) * horizontal + std::cos(gamma * kDeg) * glm::dvec3(0, 0, -1);
  };
  EXPECT_NEAR(l.luminous_intensity(world({0, 1, 0}, 60)), 50.93, 1e-9);    // C0, table
  EXPECT_NEAR(l.luminous_intensity(world({-1, 0, 0}, 60)), 31.831, 1e-9);  // C90
  EXPECT_NEAR(l.luminous_intensity(world({0, -1, 0}, 60)), 12.732, 1e-9);  // C180
  EXPECT_NEAR(l.luminous_intensity(world({1, 0, 0}, 60)), 31.831, 1e-9);   // C270 mirrors C90
  // Aimed sideways (+x) with C0 up: nadir is +x, gamma = 60 towards world +z is C0.
  PhotometricLight side("wall", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, read_ies(kAssets / "emergency_200lm.ies"), 2.0,
                        vst::optics::BandSpectrum(3, 1.0));
  glm::dvec3 d = std::cos(60 * kDeg) * glm::dvec3(1, 0, 0) + std::sin(60 * kDeg) * glm::dvec3(0, 0, 1);
  EXPECT_NEAR(side.luminous_intensity(d), 2 * 50.93, 1e-9);
  EXPECT_NEAR(side.luminous_flux(), 2 * l.luminous_flux(), 1e-9);
  EXPECT_NEAR(side.tilt_angle(), 90.0, 1e-12);
}

TEST(PhotometricLight, TiltFactorAtTheLuminaireTilt) {
  std::string f =
      "IESNA:LM-63-2002\n[TEST] t\nTILT=INCLUDE\n1\n3\n0 45 90\n1.0 0.8 0.5\n1 1000 1 2 1 1 2 0 0 0\n1 1 0\n0 90\n0\n100 "
      "0\n";
  glm::dvec3 dir(std::sin(30 * kDeg), 0, -std::cos(30 * kDeg));  // 30 deg from straight down
  PhotometricLight l("tilted", {0, 0, 0}, dir, {0, 0, 1}, parse_ies(f, "t.ies"), 1.0, vst::optics::BandSpectrum(3, 1.0));
  double factor = 1.0 - (30.0 / 45) * 0.2;
  EXPECT_NEAR(l.tilt_angle(), 30.0, 1e-9);
  EXPECT_NEAR(l.tilt_factor(), factor, 1e-12);
  EXPECT_NEAR(l.luminous_intensity(dir), 100 * factor, 1e-9);
  EXPECT_NEAR(l.rated_flux(), 1000 * factor, 1e-9);
}

TEST(PhotometricLight, EmissionSamplingEstimatesTheFlux) {
  PhotometricLight l("em", {1, 2, 3}, glm::normalize(glm::dvec3(0.2, 0.1, -1)), {1, 0, 0},
                     read_ies(kAssets / "emergency_200lm.ies"), 1.0, vst::optics::BandSpectrum(3, 1.0));
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    EmissionSample e = l.sample_emission({0, 0}, {u(rng), u(rng)});
    double w = e.value[0] / e.pdf_direction;
    sum += w;
    sum2 += w * w;
  }
  double mean = sum / n, sd = std::sqrt((sum2 / n - mean * mean) / n);
  EXPECT_NEAR(mean, l.luminous_flux(), 4 * sd);
  EXPECT_LT(sd / mean, 2e-3);  // sampling proportional to the cells' flux keeps the variance low
}

TEST(PhotometricLight, UpParallelToDirectionIsRefused) {
  EXPECT_THROW(PhotometricLight("x", {0, 0, 0}, {0, 0, -1}, {0, 0, 2}, read_ies(kAssets / "downlight_1000lm.ies"), 1.0,
                                vst::optics::BandSpectrum(3, 1.0)),
               vst::Error);
}
