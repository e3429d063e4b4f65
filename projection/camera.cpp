#include "projection/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "projection/sampling.h"

namespace vst::projection {
namespace {

constexpr double kPi = std::numbers::pi;

void check(bool ok, const Camera& c, const char* key, const std::string& what) {
  if (ok) return;
  SourceLocation w = c.where;
  w.key = std::string("camera.") + key;
  throw Error(ErrorCategory::CaseFile, "camera '" + c.name + "': " + what, w);
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Solid angle of the image-plane rectangle [0,a] x [0,b] at unit distance seen from the eye
// (corner at the principal point): atan(a b / sqrt(1 + a^2 + b^2)) (e.g. Mathar 2014), signed
// with a and b so that a pixel is the inclusion-exclusion of four such corners.
double corner_solid_angle(double a, double b) { return std::atan(a * b / std::sqrt(1 + a * a + b * b)); }

}  // namespace

CameraModel::CameraModel(const Camera& c) : camera_(c), name_seed_(name_hash(c.name)) {
  check(finite(c.position), c, "position", "position must be finite");
  check(finite(c.look_at) && glm::length(c.look_at - c.position) > 0, c, "look_at",
        "look_at must be finite and differ from position");
  check(finite(c.up) && glm::length(c.up) > 0, c, "up", "up must be a non-zero vector");
  check(c.resolution[0] >= 1 && c.resolution[1] >= 1 && c.resolution[0] <= 65536 && c.resolution[1] <= 65536, c,
        "resolution", "resolution must be 1..65536 pixels per side");
  check(c.samples_per_pixel >= 1 && c.samples_per_pixel <= 1 << 20, c, "samples_per_pixel",
        "samples_per_pixel must be 1..1048576");
  forward_ = glm::normalize(c.look_at - c.position);
  glm::dvec3 up = glm::normalize(c.up);
  glm::dvec3 r = glm::cross(forward_, up);
  check(glm::length(r) > 1e-9, c, "up", "up must not be parallel to the view direction");
  right_ = glm::normalize(r);
  if (c.type == Camera::Type::Pinhole) {
    check(c.fov > 0 && c.fov < 180, c, "fov", "fov must lie in (0, 180) degrees");
    up_ = glm::cross(right_, forward_);
    tan_half_y_ = std::tan(0.5 * c.fov * kPi / 180.0);
    tan_half_x_ = tan_half_y_ * c.resolution[0] / c.resolution[1];
  } else {
    // The pole is `up` itself; longitude 0 is look_at's direction projected on the horizon.
    up_ = up;
    forward_ = glm::normalize(glm::cross(up_, right_));
  }
}

ViewRay CameraModel::ray(double px, double py) const {
  const double W = width(), H = height();
  ViewRay r;
  r.origin = camera_.position;
  if (camera_.type == Camera::Type::Pinhole) {
    double sx = (2.0 * px / W - 1.0) * tan_half_x_;
    double sy = (1.0 - 2.0 * py / H) * tan_half_y_;
    r.dir = glm::normalize(forward_ + sx * right_ + sy * up_);
  } else {
    double lon = 2.0 * kPi * (px / W - 0.5);
    double lat = kPi * (0.5 - py / H);
    double cl = std::cos(lat);
    r.dir = glm::normalize(cl * (std::cos(lon) * forward_ + std::sin(lon) * right_) + std::sin(lat) * up_);
  }
  return r;
}

ViewRay CameraModel::pixel_ray(int x, int y, glm::dvec2 u) const {
  if (camera_.type == Camera::Type::Pinhole) return ray(x + u.x, y + u.y);
  const double H = height();
  double z_top = std::sin(kPi * (0.5 - y / H)), z_bottom = std::sin(kPi * (0.5 - (y + 1) / H));
  double z = std::clamp(z_top + u.y * (z_bottom - z_top), -1.0, 1.0);
  double lat = std::asin(z);
  return ray(x + u.x, (0.5 - lat / kPi) * H);
}

std::uint32_t CameraModel::pixel_pattern(int x, int y, std::uint64_t frame_seed) const {
  return static_cast<std::uint32_t>(
      mix_seed(name_seed_, frame_seed, static_cast<std::uint64_t>(y), static_cast<std::uint64_t>(x)));
}

double CameraModel::pixel_solid_angle(int x, int y) const {
  const double W = width(), H = height();
  if (camera_.type == Camera::Type::Pinhole) {
    double x0 = (2.0 * x / W - 1.0) * tan_half_x_, x1 = (2.0 * (x + 1) / W - 1.0) * tan_half_x_;
    double y0 = (1.0 - 2.0 * (y + 1) / H) * tan_half_y_, y1 = (1.0 - 2.0 * y / H) * tan_half_y_;
    return corner_solid_angle(x1, y1) - corner_solid_angle(x0, y1) - corner_solid_angle(x1, y0) + corner_solid_angle(x0, y0);
  }
  double z_top = std::sin(kPi * (0.5 - y / H)), z_bottom = std::sin(kPi * (0.5 - (y + 1) / H));
  return 2.0 * kPi / W * (z_top - z_bottom);
}

std::optional<glm::dvec2> CameraModel::project(const glm::dvec3& p) const {
  glm::dvec3 d = p - camera_.position;
  double len = glm::length(d);
  if (!(len > 0)) return std::nullopt;
  const double W = width(), H = height();
  if (camera_.type == Camera::Type::Pinhole) {
    double f = glm::dot(d, forward_);
    if (f <= 0) return std::nullopt;
    double sx = glm::dot(d, right_) / f, sy = glm::dot(d, up_) / f;
    return glm::dvec2((sx / tan_half_x_ + 1.0) * 0.5 * W, (1.0 - sy / tan_half_y_) * 0.5 * H);
  }
  d /= len;
  double lat = std::asin(std::clamp(glm::dot(d, up_), -1.0, 1.0));
  double lon = std::atan2(glm::dot(d, right_), glm::dot(d, forward_));
  return glm::dvec2((lon / (2.0 * kPi) + 0.5) * W, (0.5 - lat / kPi) * H);
}

}  // namespace vst::projection
