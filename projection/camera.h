#pragma once
// Cameras: from a [[camera]] of the case to view rays.
//
// | parameter          | unit | meaning                                                           |
// |--------------------|------|-------------------------------------------------------------------|
// | position           | m    | eye point                                                         |
// | look_at            | m    | the point at the image centre                                     |
// | up                 | -    | pinhole: image up (made orthogonal to the view direction);        |
// |                    |      | equirectangular: the pole (latitude +90 deg), usually +z          |
// | fov                | deg  | pinhole: vertical field of view, 0 < fov < 180                    |
// | resolution         | px   | width x height                                                    |
// | samples_per_pixel  | -    | rays per pixel (correlated multi-jittered, sampling.h)            |
//
// Image coordinates are continuous: (px, py) in [0, W] x [0, H], x to the right, y DOWN (row 0
// at the top, as in the image files). Pixel (x, y) covers [x, x+1] x [y, y+1].
// - Pinhole: the image plane at unit distance spans tan(fov/2) * (W/H, 1); a pixel's value is
//   the mean radiance over its area on that plane (box filter).
// - Equirectangular (360 deg): longitude lambda = 2 pi (px/W - 1/2) about `up`, 0 towards
//   look_at, growing to the right; latitude phi = pi (1/2 - py/H). Within a pixel, samples are
//   uniform in (lambda, sin phi), i.e. uniform in solid angle, so a pixel's value is the mean
//   radiance over its solid angle Delta lambda (sin phi_top - sin phi_bottom); these sum to 4 pi.
#include <cstdint>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/case.h"

namespace vst::projection {

struct ViewRay {
  glm::dvec3 origin{0};
  glm::dvec3 dir{0};  // unit
};

class CameraModel {
public:
  // Validates the camera (vst::Error CaseFile at camera.where naming the key).
  explicit CameraModel(const Camera& camera);

  const Camera& settings() const { return camera_; }
  int width() const { return camera_.resolution[0]; }
  int height() const { return camera_.resolution[1]; }
  int samples_per_pixel() const { return camera_.samples_per_pixel; }
  const glm::dvec3& forward() const { return forward_; }  // unit, towards look_at
  const glm::dvec3& right() const { return right_; }      // unit
  const glm::dvec3& up() const { return up_; }            // unit, orthogonal to forward (pinhole)

  // The ray through continuous image point (px, py).
  ViewRay ray(double px, double py) const;
  // Sample s of pixel (x, y): u in [0,1)^2 is the position inside the pixel (sampling.h); for
  // the equirectangular camera u.y is taken uniform in sin(latitude) (equal solid angle).
  ViewRay pixel_ray(int x, int y, glm::dvec2 u) const;
  // Seed of the sample pattern of pixel (x, y) for a frame (from the camera name, not its index).
  std::uint32_t pixel_pattern(int x, int y, std::uint64_t frame_seed) const;

  // Solid angle of pixel (x, y), sr (pinhole: exact integral of the image-plane area element).
  double pixel_solid_angle(int x, int y) const;
  // Where a world point appears (continuous image coordinates), or nothing if behind the
  // pinhole camera (or at the eye).
  std::optional<glm::dvec2> project(const glm::dvec3& p) const;

private:
  Camera camera_;
  glm::dvec3 forward_, right_, up_;
  double tan_half_y_ = 0, tan_half_x_ = 0;
  std::uint64_t name_seed_ = 0;
};

}  // namespace vst::projection
