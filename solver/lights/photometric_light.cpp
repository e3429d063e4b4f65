#include "solver/lights/photometric_light.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::lights {

PhotometricLight::PhotometricLight(std::string name, glm::dvec3 position, glm::dvec3 direction, glm::dvec3 up,
                                   PhotometricData data, double multiplier, BandSpectrum chromaticity)
    : PointLikeLight(std::move(name), position, chromaticity), data_(std::move(data)) {
  require(glm::length(direction) > 0, "luminaire direction must be non-zero");
  require(multiplier >= 0, "luminaire multiplier must be >= 0");
  glm::dvec3 nadir = glm::normalize(direction);
  glm::dvec3 c0 = up - glm::dot(up, nadir) * nadir;
  require(glm::length(c0) > 1e-9 * glm::length(up), "luminaire up (C0) must not be parallel to its direction");
  x_ = glm::normalize(c0);
  y_ = glm::cross(x_, nadir);
  z_ = -nadir;
  tilt_angle_ = std::acos(std::clamp(-nadir.z, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  if (data_.tilt) tilt_factor_ = data_.tilt->factor(tilt_angle_);
  scale_ = multiplier * tilt_factor_;
}

glm::dvec3 PhotometricLight::to_local(const glm::dvec3& w) const {
  return {glm::dot(w, x_), glm::dot(w, y_), glm::dot(w, z_)};
}

glm::dvec3 PhotometricLight::to_world(const glm::dvec3& l) const { return l.x * x_ + l.y * y_ + l.z * z_; }

double PhotometricLight::luminous_intensity(const glm::dvec3& direction) const {
  return scale_ * data_.web.intensity(to_local(direction));
}

glm::dvec3 PhotometricLight::sample_direction(glm::dvec2 u, double* pdf) const { return to_world(data_.web.sample(u, pdf)); }

double PhotometricLight::luminous_flux() const { return scale_ * data_.web.flux(); }

double PhotometricLight::rated_flux() const { return data_.rated_flux < 0 ? -1.0 : scale_ * data_.rated_flux; }

}  // namespace vst::lights
