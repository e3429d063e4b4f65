#include "solver/lights/point_light.h"

#include <numbers>

#include "core/error.h"

namespace vst::lights {

PointLight::PointLight(std::string name, glm::dvec3 position, double intensity, BandSpectrum chromaticity)
    : PointLikeLight(std::move(name), position, chromaticity), intensity_(intensity) {
  require(intensity >= 0, "point light intensity must be >= 0");
}

glm::dvec3 PointLight::sample_direction(glm::dvec2 u, double* pdf) const {
  *pdf = 1.0 / (4.0 * std::numbers::pi);
  return uniform_sphere(u);
}

double PointLight::luminous_flux() const { return 4.0 * std::numbers::pi * intensity_; }

}  // namespace vst::lights
