// Photometric webs: coordinate systems, symmetry expansion, exact flux, sampling.
#include "solver/lights/photometric_web.h"

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"

using namespace vst::lights;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

double dist(const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b); }
}  // namespace

TEST(PhotometricWeb, ConstantWebHasFlux4PiI) {
  PhotometricWeb w(PhotometricSystem::C, {0}, {0, 90, 180}, {{50, 50, 50}}, true);
  EXPECT_NEAR(w.flux(), 4 * std::numbers::pi * 50, 1e-10);
  EXPECT_DOUBLE_EQ(w.intensity(glm::normalize(glm::dvec3(0.3, -0.2, 0.5))), 50.0);
  // Half a sphere lit: 0..90 only, dark above.
  PhotometricWeb down(PhotometricSystem::C, {0}, {0, 90}, {{50, 50}}, true);
  EXPECT_NEAR(down.flux(), 2 * std::numbers::pi * 50, 1e-10);
  EXPECT_EQ(down.intensity({0, 0, 1}), 0.0);
}

TEST(PhotometricWeb, SystemsMapAnglesToDirections) {
  // Luminaire frame: x = C0, y = C90, nadir -z.
  PhotometricWeb c(PhotometricSystem::C, {0}, {0, 180}, {{1, 1}}, true);
  EXPECT_LT(dist(c.direction(0, 0), {0, 0, -1}), 1e-15);
  EXPECT_LT(dist(c.direction(90, 90), {0, 1, 0}), 1e-15);  // C90 is +y, anticlockwise from above
  // Type B: theta = 90 + H towards +y (polar axis y); V rotates the plane from nadir to +x.
  PhotometricWeb b(PhotometricSystem::B, {-90, 90}, {0, 180}, {{1, 1}, {1, 1}}, false);
  EXPECT_LT(dist(b.direction(0, 90), {0, 0, -1}), 1e-15);
  EXPECT_LT(dist(b.direction(40, 90), {std::sin(40 * kDeg), 0, -std::cos(40 * kDeg)}), 1e-15);
  EXPECT_LT(dist(b.direction(0, 120), {0, std::sin(30 * kDeg), -std::cos(30 * kDeg)}), 1e-15);
  // Type A: polar axis x; V rotates towards +y, H towards +x.
  PhotometricWeb a(PhotometricSystem::A, {-90, 90}, {0, 180}, {{1, 1}, {1, 1}}, false);
  EXPECT_LT(dist(a.direction(40, 90), {0, std::sin(40 * kDeg), -std::cos(40 * kDeg)}), 1e-15);
  EXPECT_LT(dist(a.direction(0, 120), {std::sin(30 * kDeg), 0, -std::cos(30 * kDeg)}), 1e-15);
  for (const PhotometricWeb* w : {&c, &b, &a})
    for (double phi : {-60.0, 10.0, 80.0})
      for (double theta : {20.0, 90.0, 150.0}) {
        glm::dvec2 back = w->angles(w->direction(phi, theta));
        double expect_phi = w->periodic() && phi < 0 ? phi + 360 : phi;
        EXPECT_NEAR(back.x, expect_phi, 1e-9);
        EXPECT_NEAR(back.y, theta, 1e-9);
      }
}

TEST(PhotometricWeb, MirrorExpansions) {
  std::vector<double> planes = {0, 45, 90};
  std::vector<std::vector<double>> cd = {{1}, {2}, {3}};
  mirror_planes(planes, cd, 90, true);
  mirror_planes(planes, cd, 180, true);
  ASSERT_EQ(planes, (std::vector<double>{0, 45, 90, 135, 180, 225, 270, 315}));
  EXPECT_EQ(cd[3][0], 2);  // 135 mirrors 45
  EXPECT_EQ(cd[4][0], 1);  // 180 mirrors 0
  EXPECT_EQ(cd[6][0], 3);  // 270 mirrors 90
  std::vector<double> polars = {90, 120, 180};
  std::vector<std::vector<double>> rows = {{5, 6, 7}};
  mirror_polars(polars, rows);
  ASSERT_EQ(polars, (std::vector<double>{0, 60, 90, 120, 180}));
  EXPECT_EQ(rows[0], (std::vector<double>{7, 6, 5, 6, 7}));
}

TEST(PhotometricWeb, FluxIsTheExactIntegralOfTheInterpolant) {
  // I = 100 cos(gamma) at 5 degree steps: the interpolant's flux is 0.9993649 of the cosine's
  // 100 pi (closed form per interval in an independent script; the assets README's 999.37 lm
  // per 1000 lm).
  std::vector<double> g, v;
  for (int i = 0; i <= 36; ++i) {
    g.push_back(5.0 * i);
    v.push_back(i <= 18 ? 100 * std::cos(5.0 * i * kDeg) : 0.0);
  }
  PhotometricWeb w(PhotometricSystem::C, {0}, g, {v}, true);
  EXPECT_NEAR(w.flux() / (100 * std::numbers::pi), 0.9993649, 1e-7);
  // Non-uniform planes give the same flux as the rotational table when every plane is equal.
  PhotometricWeb w4(PhotometricSystem::C, {0, 30, 100, 250}, g, {v, v, v, v}, true);
  EXPECT_NEAR(w4.flux(), w.flux(), 1e-9);
}

TEST(PhotometricWeb, SamplingPdfIsNormalisedAndUnbiased) {
  std::vector<double> g = {0, 30, 60, 90, 120}, v0 = {100, 90, 40, 10, 0}, v1 = {100, 60, 20, 5, 0};
  PhotometricWeb w(PhotometricSystem::C, {0, 90, 180, 270}, g, {v0, v1, v0, v1}, true);
  // ∫ pdf dOmega = 1 by a midpoint grid.
  const int nt = 360, np = 720;
  double integral = 0;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      double t = (i + 0.5) * std::numbers::pi / nt, p = (j + 0.5) * 2 * std::numbers::pi / np;
      integral +=
          w.pdf(w.direction(p / kDeg, t / kDeg)) * std::sin(t) * (std::numbers::pi / nt) * (2 * std::numbers::pi / np);
    }
  EXPECT_NEAR(integral, 1.0, 1e-3);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    double pdf;
    glm::dvec3 d = w.sample({u(rng), u(rng)}, &pdf);
    ASSERT_NEAR(pdf, w.pdf(d), 1e-9 * pdf);
    double x = w.intensity(d) / pdf;
    sum += x;
    sum2 += x * x;
  }
  double mean = sum / n, sd = std::sqrt((sum2 / n - mean * mean) / n);
  EXPECT_NEAR(mean, w.flux(), 4 * sd);
}

TEST(PhotometricWeb, OffTableDirectionsAreDark) {
  PhotometricWeb b(PhotometricSystem::B, {-40, 40}, {60, 120}, {{10, 10}, {10, 10}}, false);
  EXPECT_DOUBLE_EQ(b.intensity(b.direction(0, 90)), 10.0);
  EXPECT_EQ(b.intensity(b.direction(50, 90)), 0.0);
  EXPECT_EQ(b.intensity(b.direction(0, 130)), 0.0);
  EXPECT_EQ(b.intensity({0, 0, 1}), 0.0);  // behind the luminaire
  EXPECT_THROW(PhotometricWeb(PhotometricSystem::C, {0, 10}, {0, 90}, {{1, 1}}, true), vst::Error);
}
