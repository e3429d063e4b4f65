#include "projection/disability_glare.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vst::projection {

namespace {
constexpr double kMinAngle = 0.1;    // deg, lower end of the equation's domain
constexpr double kMaxAngle = 100.0;  // deg, upper end
}  // namespace

double glare_factor(double theta_deg, const GlareObserver& o) {
  if (!(theta_deg <= kMaxAngle)) return 0.0;
  const double t = std::max(theta_deg, kMinAngle);
  const double age = std::pow(o.age / 62.5, 4);
  return 10.0 / (t * t * t) + (5.0 / (t * t) + 0.1 * o.pigmentation / t) * (1.0 + age) + 0.0025 * o.pigmentation;
}

VeilingGlare veiling_luminance(const glm::dvec3& eye, std::int32_t eye_tet, const glm::dvec3& target,
                               const direct::SceneLights& lights, const direct::Transmittance& transmittance,
                               const optics::BandSet& bands, const GlareObserver& observer) {
  VeilingGlare g;
  if (!bands.photometric()) return g;
  const glm::dvec3 sight = target - eye;
  if (!(glm::length(sight) > 0)) return g;
  const glm::dvec3 view = glm::normalize(sight);
  for (const direct::SceneLight& l : lights) {
    if (l.kind != direct::SceneLight::Kind::Point) continue;
    const glm::dvec3 to_light = l.point->position() - eye;
    const double d = glm::length(to_light);
    if (!(d > 0)) continue;
    const glm::dvec3 u = to_light / d;
    const double cos_theta = std::clamp(glm::dot(u, view), -1.0, 1.0);
    if (!(cos_theta > 0)) continue;  // behind the eye's plane
    const double theta = std::acos(cos_theta) * 180.0 / M_PI;
    const double f = glare_factor(theta, observer);
    if (!(f > 0)) continue;
    // The light's illuminance at the eye through the smoke, on the plane normal to the view.
    const optics::BandSpectrum E =
        l.point->intensity(-u) * transmittance(direct::ScenePoint{eye, eye_tet, -1}, l.point->position()) * (1.0 / (d * d));
    const double e_glare = bands.luminance(E) * cos_theta;
    const double veil = e_glare * f;
    g.l_veil += veil;
    if (veil > g.strongest_l_veil) {
      g.strongest_l_veil = veil;
      g.strongest = l.source->name();
    }
  }
  return g;
}

}  // namespace vst::projection
