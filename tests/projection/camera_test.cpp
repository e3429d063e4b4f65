// Camera ray geometry: the centre ray, the field of view, pixel solid angles (pinhole and
// equirectangular), projection round trips, and the stratification of the pixel samples.
#include <cmath>
#include <numbers>
#include <set>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "projection/camera.h"
#include "projection/sampling.h"

namespace vst::projection {
namespace {

constexpr double kPi = std::numbers::pi;

Camera make(Camera::Type type, int w, int h, double fov = 60) {
  Camera c;
  c.name = "cam";
  c.type = type;
  c.position = {1, 2, 1.5};
  c.look_at = {4, 3, 2};
  c.up = {0, 0, 1};
  c.fov = fov;
  c.resolution = {w, h};
  c.samples_per_pixel = 4;
  return c;
}

double angle(const glm::dvec3& a, const glm::dvec3& b) { return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)); }

TEST(Camera, PinholeCentreRayLooksAtLookAt) {
  for (auto [w, h] : {std::pair{640, 480}, std::pair{641, 361}, std::pair{1, 1}}) {
    const Camera c = make(Camera::Type::Pinhole, w, h);
    CameraModel cam(c);
    ViewRay r = cam.ray(0.5 * w, 0.5 * h);
    glm::dvec3 expect = glm::normalize(c.look_at - c.position);
    EXPECT_LT(glm::length(r.dir - expect), 1e-14);
    EXPECT_EQ(r.origin, c.position);
  }
}

TEST(Camera, PinholeEdgeRaysSubtendTheFieldOfView) {
  for (double fov : {10.0, 60.0, 120.0, 170.0}) {
    const int w = 640, h = 360;
    CameraModel cam(make(Camera::Type::Pinhole, w, h, fov));
    const double vertical = angle(cam.ray(0.5 * w, 0).dir, cam.ray(0.5 * w, h).dir);
    EXPECT_NEAR(vertical, fov * kPi / 180, 1e-12) << fov;
    const double half_x = std::atan(std::tan(0.5 * fov * kPi / 180) * w / h);
    EXPECT_NEAR(angle(cam.ray(0, 0.5 * h).dir, cam.ray(w, 0.5 * h).dir), 2 * half_x, 1e-12);
    // Image up is world up projected; x grows to the right of the view direction.
    EXPECT_GT(glm::dot(cam.ray(0.5 * w, 0).dir - cam.ray(0.5 * w, h).dir, glm::dvec3(0, 0, 1)), 0);
    EXPECT_GT(glm::dot(cam.ray(w, 0.5 * h).dir, cam.right()), 0);
  }
}

TEST(Camera, PinholePixelSolidAnglesSumToTheFrustum) {
  const int w = 64, h = 48;
  const double fov = 70;
  CameraModel cam(make(Camera::Type::Pinhole, w, h, fov));
  double sum = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) sum += cam.pixel_solid_angle(x, y);
  // Rectangular pyramid of half-angles a, b: 4 asin(sin a sin b).
  const double b = 0.5 * fov * kPi / 180, a = std::atan(std::tan(b) * w / h);
  EXPECT_NEAR(sum, 4 * std::asin(std::sin(a) * std::sin(b)), 1e-12);
  // One corner pixel against a fine midpoint rule of dA / (1 + x^2 + y^2)^(3/2).
  const double tx = std::tan(a), ty = std::tan(b);
  const int n = 400;
  double q = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double x = (-1 + 2.0 * (0 + (i + 0.5) / n) / w) * tx, y = (1 - 2.0 * (0 + (j + 0.5) / n) / h) * ty;
      q += 1.0 / std::pow(1 + x * x + y * y, 1.5);
    }
  q *= (2 * tx / w) * (2 * ty / h) / (n * n);
  EXPECT_NEAR(cam.pixel_solid_angle(0, 0), q, 1e-9 * q);
}

TEST(Camera, EquirectangularCoversTheSphere) {
  const int w = 72, h = 36;
  CameraModel cam(make(Camera::Type::Equirectangular, w, h));
  double sum = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) sum += cam.pixel_solid_angle(x, y);
  EXPECT_NEAR(sum, 4 * kPi, 1e-12);
  // Centre: towards look_at's azimuth on the horizon; top row near +z, bottom near -z;
  // longitude grows to the right.
  glm::dvec3 f = glm::normalize(glm::dvec3(3, 1, 0));
  EXPECT_LT(glm::length(cam.ray(0.5 * w, 0.5 * h).dir - f), 1e-14);
  EXPECT_NEAR(cam.ray(0.3 * w, 0).dir.z, 1.0, 1e-14);
  EXPECT_NEAR(cam.ray(0.3 * w, h).dir.z, -1.0, 1e-14);
  EXPECT_LT(glm::length(cam.ray(0.75 * w, 0.5 * h).dir - glm::cross(f, glm::dvec3(0, 0, 1))), 1e-14);
  EXPECT_LT(glm::length(cam.ray(0, 0.5 * h).dir + f), 1e-14);
}

TEST(Camera, EquirectangularSamplesAreUniformInSolidAngle) {
  // Within a pixel, z = sin(latitude) is linear in u.y: equal areas of u are equal solid angles.
  const int w = 16, h = 8;
  CameraModel cam(make(Camera::Type::Equirectangular, w, h));
  for (int y : {0, 3, 7}) {
    double z_top = std::sin(kPi * (0.5 - double(y) / h)), z_bottom = std::sin(kPi * (0.5 - double(y + 1) / h));
    for (double t : {0.0, 0.25, 0.5, 0.9}) {
      ViewRay r = cam.pixel_ray(5, y, {0.5, t});
      EXPECT_NEAR(r.dir.z, z_top + t * (z_bottom - z_top), 1e-13) << y << " " << t;
    }
  }
  // The mean of z over a pixel's samples is the solid-angle centroid (z_top + z_bottom)/2.
  const int n = 4096;
  double zsum = 0;
  for (int s = 0; s < n; ++s) zsum += cam.pixel_ray(3, 0, cmj_sample(s, n, 77)).dir.z;
  EXPECT_NEAR(zsum / n, 0.5 * (1 + std::sin(kPi * (0.5 - 1.0 / h))), 1e-4);
}

TEST(Camera, ProjectInvertsRay) {
  for (auto type : {Camera::Type::Pinhole, Camera::Type::Equirectangular}) {
    CameraModel cam(make(type, 320, 200));
    for (auto [px, py] : {std::pair{10.25, 20.5}, std::pair{160.0, 100.0}, std::pair{300.7, 190.1}}) {
      ViewRay r = cam.ray(px, py);
      auto p = cam.project(r.origin + 3.7 * r.dir);
      ASSERT_TRUE(p.has_value());
      EXPECT_NEAR(p->x, px, 1e-9);
      EXPECT_NEAR(p->y, py, 1e-9);
    }
  }
  CameraModel pin(make(Camera::Type::Pinhole, 320, 200));
  EXPECT_FALSE(pin.project(pin.settings().position - pin.forward()).has_value());
}

TEST(Camera, InvalidSettingsNameTheKey) {
  Camera c = make(Camera::Type::Pinhole, 10, 10);
  c.fov = 180;
  try {
    CameraModel m(c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::CaseFile);
    EXPECT_EQ(e.where().key, "camera.fov");
  }
  c = make(Camera::Type::Pinhole, 10, 10);
  c.up = c.look_at - c.position;
  EXPECT_THROW(CameraModel{c}, Error);
  c = make(Camera::Type::Pinhole, 0, 10);
  EXPECT_THROW(CameraModel{c}, Error);
  c = make(Camera::Type::Pinhole, 10, 10);
  c.samples_per_pixel = 0;
  EXPECT_THROW(CameraModel{c}, Error);
}

TEST(Sampling, CorrelatedMultiJitterIsStratified) {
  for (std::uint32_t n : {1u, 4u, 16u, 64u}) {
    const std::uint32_t m = static_cast<std::uint32_t>(std::sqrt(double(n)));
    std::set<int> cells, xs, ys;
    for (std::uint32_t s = 0; s < n; ++s) {
      glm::dvec2 u = cmj_sample(s, n, 1234);
      ASSERT_GE(u.x, 0.0);
      ASSERT_LT(u.x, 1.0);
      ASSERT_GE(u.y, 0.0);
      ASSERT_LT(u.y, 1.0);
      cells.insert(int(u.x * m) * 1000 + int(u.y * m));
      xs.insert(int(u.x * n));
      ys.insert(int(u.y * n));
    }
    EXPECT_EQ(cells.size(), n);  // one per cell of the m x m grid
    EXPECT_EQ(xs.size(), n);     // and one per 1/n slab in each projection
    EXPECT_EQ(ys.size(), n);
  }
  // Arbitrary counts stay in the unit square; patterns differ by seed, repeat for the same seed.
  for (std::uint32_t s = 0; s < 7; ++s) {
    glm::dvec2 u = cmj_sample(s, 7, 5);
    EXPECT_TRUE(u.x >= 0 && u.x < 1 && u.y >= 0 && u.y < 1);
    EXPECT_EQ(u, cmj_sample(s, 7, 5));
  }
  EXPECT_NE(cmj_sample(0, 16, 1), cmj_sample(0, 16, 2));
}

TEST(Sampling, PixelPatternsFollowTheCameraName) {
  Camera a = make(Camera::Type::Pinhole, 10, 10), b = a;
  b.position += glm::dvec3(0.1);
  EXPECT_EQ(CameraModel(a).pixel_pattern(3, 4, 0), CameraModel(b).pixel_pattern(3, 4, 0));
  EXPECT_NE(CameraModel(a).pixel_pattern(3, 4, 0), CameraModel(a).pixel_pattern(4, 3, 0));
  EXPECT_NE(CameraModel(a).pixel_pattern(3, 4, 0), CameraModel(a).pixel_pattern(3, 4, 1));
  b.name = "other";
  EXPECT_NE(CameraModel(a).pixel_pattern(3, 4, 0), CameraModel(b).pixel_pattern(3, 4, 0));
}

}  // namespace
}  // namespace vst::projection
