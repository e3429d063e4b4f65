#include "solver/lights/spot_light.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::lights {

SpotLight::SpotLight(std::string name, glm::dvec3 position, glm::dvec3 axis, double intensity, double cone_angle_deg,
                     double falloff_angle_deg, BandSpectrum chromaticity)
    : PointLikeLight(std::move(name), position, chromaticity), intensity_(intensity) {
  require(glm::length(axis) > 0, "spot light axis must be non-zero");
  require(intensity >= 0, "spot light intensity must be >= 0");
  require(cone_angle_deg > 0 && cone_angle_deg <= 180 && falloff_angle_deg >= 0 && falloff_angle_deg <= cone_angle_deg,
          "spot light needs 0 <= falloff <= cone <= 180 degrees, cone > 0");
  axis_ = glm::normalize(axis);
  // Frame about the axis for sampling (Duff et al. 2017).
  double sign = std::copysign(1.0, axis_.z);
  double a = -1.0 / (sign + axis_.z), b = axis_.x * axis_.y * a;
  t_ = glm::dvec3(1.0 + sign * axis_.x * axis_.x * a, sign * b, -sign * axis_.x);
  b_ = glm::dvec3(b, sign + axis_.y * axis_.y * a, -axis_.y);
  cos_cone_ = std::cos(cone_angle_deg * std::numbers::pi / 180.0);
  cos_falloff_ = std::cos(falloff_angle_deg * std::numbers::pi / 180.0);
}

double SpotLight::luminous_intensity(const glm::dvec3& direction) const {
  double c = glm::dot(direction, axis_);
  if (c >= cos_falloff_) return intensity_;
  if (c <= cos_cone_) return 0.0;
  double t = std::clamp((c - cos_cone_) / (cos_falloff_ - cos_cone_), 0.0, 1.0);
  return intensity_ * t * t * (3.0 - 2.0 * t);
}

glm::dvec3 SpotLight::sample_direction(glm::dvec2 u, double* pdf) const {
  double cos_t = 1.0 - u.x * (1.0 - cos_cone_);
  double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  double phi = 2.0 * std::numbers::pi * u.y;
  *pdf = 1.0 / (2.0 * std::numbers::pi * (1.0 - cos_cone_));
  return cos_t * axis_ + sin_t * (std::cos(phi) * t_ + std::sin(phi) * b_);
}

double SpotLight::luminous_flux() const {
  return 2.0 * std::numbers::pi * intensity_ * ((1.0 - cos_falloff_) + 0.5 * (cos_falloff_ - cos_cone_));
}

}  // namespace vst::lights
