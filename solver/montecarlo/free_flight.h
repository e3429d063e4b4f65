#pragma once
// Exact free-flight sampling through the piecewise-constant extinction of the tet mesh.
//
// | input / result | unit | meaning                                                             |
// |----------------|------|---------------------------------------------------------------------|
// | from, dir      | m, - | start (a medium point with tet hint, or a wall point on its boundary |
// |                |      | face) and unit direction                                            |
// | hero           | -    | the band whose extinction beta_h drives the sampling                 |
// | u              | -    | uniform in [0, 1): target optical depth tau* = -ln(1 - u)            |
// | t              | m    | collision distance (tau_h(t) = tau*) or the wall distance            |
// | tau[b]         | -    | optical depth from `from` to t, every band (Beer-Lambert, exact)     |
//
// The walk accumulates tau_h = sum beta_h,k l_k over the walked segments and stops in the
// segment where tau_h crosses tau*, solving t = t0 + (tau* - tau_h(t0)) / beta_h there: the
// inverse of the CDF 1 - e^{-tau_h(t)}, so a collision has density beta_h(t) e^{-tau_h(t)} and
// the wall is reached with probability e^{-tau_h(d)} (PBRT 4th ed. sec. 11.2 / 14.1 "analog"
// sampling; Novák et al. 2018 sec. 3). No majorant, no null collisions: the walker gives the
// exact segments, so the sampling is exact and tracks are never wasted.
//
// With `record`, the walk goes on past the collision to the wall (or until every band's optical
// depth exceeds 46, T < 1e-20, the cut-off of transmittance.h) and lists the tet segments of the
// whole ray [0, t_end]: the path tracer's equiangular in-scatter estimator integrates point
// lights over the whole ray, not only up to the collision.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/field/tet_walker.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/medium_optics.h"
#include "solver/direct/transmittance.h"

namespace vst::montecarlo {

struct Flight {
  enum class End : std::uint8_t {
    Collision,  // a real collision at t inside tet
    Wall,       // reached boundary face `face` at t (tet: the last tet crossed)
    Lost        // the walk could not start or failed (a point outside the fluid, a broken mesh)
  };
  End end = End::Lost;
  double t = 0;              // m
  std::int32_t tet = -1;     // tet of the collision / the last tet before the wall
  std::int32_t face = -1;    // boundary face at the wall
  optics::BandSpectrum tau;  // optical depth from the start to t, per band
  std::uint32_t steps = 0;   // tet segments walked
  double t_end = 0;          // m, end of the recorded segments (record != nullptr)
};

Flight free_flight(const mesh::TetWalker& walker, const direct::MediumOptics& medium, const direct::ScenePoint& from,
                   const glm::dvec3& dir, int hero, double u, std::vector<direct::PathSegment>* record = nullptr);

}  // namespace vst::montecarlo
