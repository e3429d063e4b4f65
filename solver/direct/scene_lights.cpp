#include "solver/direct/scene_lights.h"

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "solver/lights/make_light.h"
#include "solver/lights/spot_light.h"

namespace vst::direct {

void SceneLights::add(std::unique_ptr<lights::LightSource> light, double cone_cos, int region) {
  require(light != nullptr, "SceneLights::add: null light");
  SceneLight s;
  s.source = light.get();
  s.region = region;
  if (const auto* p = dynamic_cast<const lights::PointLikeLight*>(light.get())) {
    s.kind = SceneLight::Kind::Point;
    s.point = p;
    if (cone_cos > 0) {
      const auto* spot = dynamic_cast<const lights::SpotLight*>(p);
      require(spot != nullptr && cone_cos < 1, "SceneLights::add: a cone (cone_cos > 0) needs a spot light");
      s.cone_cos = cone_cos;
      s.cone_axis = spot->axis();
    }
  } else if (const auto* a = dynamic_cast<const lights::RectangleEmitter*>(light.get())) {
    s.kind = SceneLight::Kind::Area;
    s.area = a;
  }
  owned_.push_back(std::move(light));
  lights_.push_back(s);
}

SceneLights SceneLights::from_case(const Case& c, const optics::BandSet& bands, const mesh::TetMesh& mesh) {
  SceneLights out;
  for (const Light& l : c.lights) {
    const double cone = l.type == Light::Type::Spot ? std::cos(l.cone_angle * std::numbers::pi / 180.0) : -1.0;
    out.add(lights::make_light(l, bands), cone);
  }
  for (std::size_t r = 0; r < c.surfaces.size(); ++r) {
    const SurfaceRegion& region = c.surfaces[r];
    const int mi = c.material_index(region.material);
    if (mi < 0 || c.materials[std::size_t(mi)].luminance <= 0) continue;
    // The emitting side faces the fluid: minus the patches' outward (into the wall) normal.
    glm::dvec3 n{0};
    for (const mesh::Patch& p : mesh.patches)
      if (p.region == int(r)) n -= p.normal * p.area;
    const int axis = region.normal_axis();
    if (!(std::abs(n[axis]) > 0)) {
      out.left_out_.push_back("surface '" + region.name + "': emitting, but no boundary patch lies in it");
      continue;
    }
    glm::dvec3 outward{0};
    outward[axis] = n[axis] > 0 ? 1.0 : -1.0;
    out.add(lights::make_surface_emitter(region, c.materials[std::size_t(mi)], outward, bands), -1, int(r));
  }
  return out;
}

bool SceneLights::has_area_lights() const {
  for (const SceneLight& l : lights_)
    if (l.kind != SceneLight::Kind::Point) return true;
  return false;
}

double SceneLights::luminous_flux() const {
  double f = 0;
  for (const SceneLight& l : lights_) f += l.source->luminous_flux();
  return f;
}

}  // namespace vst::direct
