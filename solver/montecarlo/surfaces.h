#pragma once
// Wall properties the path tracer needs, per mesh patch, in plain arrays (no projection types):
// the solver's conventions (solver/transport/problem.h, solver/stage/frame_problem.h), which the
// projection's SurfaceShading follows for what it draws.
//
// | field        | layout                  | unit                 | meaning                                  |
// |--------------|-------------------------|----------------------|------------------------------------------|
// | reflectance  | [patch * bands + b]     | -                    | diffuse (Lambertian) rho; 0 for openings |
// | emission     | [patch * bands + b]     | cd/m^2 (grey         | diffuse emitted radiance that is NOT a   |
// |              |                         | W m^-2 sr^-1)        | light of SceneLights: M_e / pi (grey     |
// |              |                         |                      | eps sigma T^4 / pi, the ambient L_open of|
// |              |                         |                      | openings, emitters outside any region)   |
// | open         | [patch]                 | -                    | 1: an opening (absorbs, reflects nothing)|
// | emission_at  | callback (optional)     | as emission          | emitted radiance at a point of a patch   |
// |              |                         |                      | (textures); replaces `emission` when set |
//
// Area lights (SceneLights, Kind::Area: [[surface]] regions with luminance > 0) are NOT part of
// `emission`: the path tracer evaluates their radiance from the light itself where a path hits
// one of the region's patches, so next-event estimation and hits agree by construction.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "solver/transport/problem.h"

namespace vst::montecarlo {

struct SurfaceProperties {
  int num_bands = 0;
  std::vector<double> reflectance;  // [patch * bands + b]
  std::vector<double> emission;     // [patch * bands + b]
  std::vector<std::uint8_t> open;   // [patch]
  // Writes num_bands radiance values emitted by `patch` at point x (on the patch).
  std::function<void(std::int32_t patch, const glm::dvec3& x, double* radiance)> emission_at;

  std::size_t num_patches() const { return open.size(); }
  // Black, non-emitting, closed walls.
  static SurfaceProperties black(std::size_t patches, int bands);
  // rho, M_e / pi and the openings of a transport problem.
  static SurfaceProperties from_problem(const transport::TransportProblem& problem);
  // Throws vst::Error(Internal) unless the sizes fit `patches` and every value is finite,
  // 0 <= rho <= 1 and emission >= 0.
  void validate(std::size_t patches) const;
};

}  // namespace vst::montecarlo
