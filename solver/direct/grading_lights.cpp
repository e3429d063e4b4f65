#include "solver/direct/grading_lights.h"

#include <cmath>
#include <memory>

#include "solver/lights/make_light.h"
#include "solver/optics/bands.h"

namespace vst::direct {

std::vector<mesh::GradingLight> grading_lights(const Case& c) {
  std::vector<mesh::GradingLight> out;
  // Luminous intensity does not depend on the band set; grey keeps the lights cheap to build.
  const optics::BandSet bands = optics::BandSet::grey();
  for (const Light& spec : c.lights) {
    std::shared_ptr<const lights::LightSource> light = lights::make_light(spec, bands);
    const auto* point = dynamic_cast<const lights::PointLikeLight*>(light.get());
    if (!point) continue;
    const double mean_intensity = light->luminous_flux() / (4 * M_PI);
    if (!(mean_intensity > 0)) continue;
    out.push_back({spec.name, point->position(), [light, point, mean_intensity](const glm::dvec3& dir) {
                     return point->luminous_intensity(dir) / mean_intensity;
                   }});
  }
  return out;
}

}  // namespace vst::lights
