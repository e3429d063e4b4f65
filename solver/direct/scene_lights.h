#pragma once
// All light sources of a case, in the forms the direct-light engine evaluates.
//
// | kind  | from                                   | evaluated                                     |
// |-------|----------------------------------------|-----------------------------------------------|
// | point | [[light]] point / spot / ies / eulumdat | exactly: I(-wi) T / r^2 (no sampling noise)   |
// |       | (lights::PointLikeLight)               | in-scatter: equiangular in distance, clipped  |
// |       |                                        | to the spot cone when cone_cos > 0            |
// | area  | [[surface]] regions whose material has | stratified points on the rectangle (count:    |
// |       | luminance > 0 (lights::RectangleEmitter)| DirectSettings), seeded per query             |
// | other | any other non-delta LightSource        | its sample_incident (stratified u)            |
//
// cone_cos: cos of the spot's cone half-angle (the intensity is exactly 0 outside it, spot_light.h);
// -1 (no cone) for every other light. Only cones narrower than a half-space (cone_cos > 0) are
// clipped, because then the lit part of a ray is one interval.
// A [[surface]] region emits towards the fluid: its normal is taken from the mesh patches of
// that region (Patch::normal points out of the fluid). An emitting region without a patch is
// not in the domain: it is left out and named in left_out().
#include <memory>
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/tet_mesh.h"
#include "solver/lights/light.h"
#include "solver/lights/surface_emitter.h"
#include "solver/optics/bands.h"

namespace vst::direct {

struct SceneLight {
  enum class Kind { Point, Area, Other };
  Kind kind = Kind::Other;
  const lights::LightSource* source = nullptr;     // always set
  const lights::PointLikeLight* point = nullptr;   // Kind::Point
  const lights::RectangleEmitter* area = nullptr;  // Kind::Area
  double cone_cos = -1;                            // -, see above
  glm::dvec3 cone_axis{0};                         // -, unit spot axis where cone_cos > 0
  int region = -1;                                 // the [[surface]] region of an area light, or -1
};

class SceneLights {
public:
  SceneLights() = default;
  SceneLights(SceneLights&&) = default;
  SceneLights& operator=(SceneLights&&) = default;

  // Every [[light]] and every emitting [[surface]] region of the case (make_light,
  // make_surface_emitter). Throws what those throw for invalid inputs.
  static SceneLights from_case(const Case& c, const optics::BandSet& bands, const mesh::TetMesh& mesh);

  // Adds a source (tests, programmatic scenes). cone_cos as above (> 0 only for a
  // lights::SpotLight, whose axis is taken); region for area lights.
  void add(std::unique_ptr<lights::LightSource> light, double cone_cos = -1, int region = -1);

  std::size_t size() const { return lights_.size(); }
  bool empty() const { return lights_.empty(); }
  const SceneLight& operator[](std::size_t i) const { return lights_[i]; }
  auto begin() const { return lights_.begin(); }
  auto end() const { return lights_.end(); }
  bool has_area_lights() const;
  double luminous_flux() const;  // lm (W in grey mode), sum over the sources
  const std::vector<std::string>& left_out() const { return left_out_; }

private:
  std::vector<std::unique_ptr<lights::LightSource>> owned_;
  std::vector<SceneLight> lights_;
  std::vector<std::string> left_out_;
};

}  // namespace vst::direct
