#pragma once
// Sign guidance along escape routes without cameras (issue 18): from every centre-line point of
// a route, at eye height, is at least one of the signs that guide the route ([[sign]] exit /
// routes) legible through the frame's smoke and within its EN 1838 viewing distance. Object
// space: a fixed handful of sight lines per (point, sign), each gathered with Gatherer::trace
// from the stored solution, no images and no random numbers (with the deterministic direct
// gather). The contrasts and criteria are signs.h's judge_sign, the same as the camera verdict.
//
// | quantity         | definition                                                                | unit   |
// |------------------|---------------------------------------------------------------------------|--------|
// | eye              | route centre-line station (route_points.h, every `spacing`, both ends)    | m      |
// |                  | at [rules] eye_height above the route's floor point                        |        |
// | distance         | |sign centre - eye|                                                        | m      |
// | max_distance     | d = Z h, Z = 200 internally / 100 externally lit, h the pictogram height   | m      |
// |                  | (EN 1838:2013 clause 5, ISO 3864-1; [[sign]] height, default the region's        |        |
// |                  | smaller side)                                                              |        |
// | face sight lines | eye -> fixed points on the sign's rectangle: a 16 x 16 cell-centred grid    | -      |
// |                  | split by the emitted texture luminance at signs.h's `split` into safety    |        |
// |                  | (below) and contrast colour; up to 12 evenly chosen points of each part    |        |
// | line_of_sight    | the eye is in the fluid, in front of the face, and every face sight line   | -      |
// |                  | ends on the sign's region at the aimed distance (a wall, an obstruction    |        |
// |                  | or the sign's own back in between: hidden)                                 |        |
// | L_safety         | mean luminance seen along the safety-colour sight lines                    | cd/m^2 |
// | L_contrast       | mean along the contrast-colour sight lines (untextured: = L_safety)        | cd/m^2 |
// | L_face           | f L_safety + (1 - f) L_contrast, f the safety part's share of the grid:    | cd/m^2 |
// |                  | the area mean the camera verdict takes over face pixels                    |        |
// | L_surround       | mean along 16 sight lines to the ring beyond the rectangle, on its plane,  | cd/m^2 |
// |                  | halfway across a band w = min(width, height) / 2 wide (the camera verdict's |        |
// |                  | ring: half the footprint's smaller side)                                   |        |
// | contrast ...     | Weber contrast, internal contrast, ratio, visible, legible: judge_sign     | -      |
// | within_distance  | distance <= max_distance                                                   | -      |
// | jin_S            | Jin's S = C / K_mean on the eye -> centre line (jin_estimate, Jin 1978)     | m      |
// | fds_visibility   | FDS's VISIBILITY at the eye, min(S_max, C_fds / K_local)                   | m      |
// | guided           | some guiding sign is legible and within distance (per point and frame)     | -      |
// | first_unguided   | per point: the first frame time it is not guided (null: never)             | s      |
// | first_lost       | per sign: the first frame time it is not legible from some point it guided | s      |
// |                  | (legible and within distance) in the first frame (null: never, or none)    |        |
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/case.h"
#include "mesh/field/tet_walker.h"
#include "projection/gather.h"
#include "projection/json.h"
#include "projection/lighting_rules.h"
#include "projection/signs.h"
#include "projection/surfaces.h"
#include "solver/optics/bands.h"

namespace vst::projection {

// A [[sign]] placed on the mesh: its region's rectangle and the fixed points its sight lines aim at.
struct GuideSign {
  std::string name, region;
  SignInfo info;               // find_signs' entry of the region (centre, textured, split)
  glm::dvec3 normal{0};        // -, unit normal of the face into the fluid
  glm::dvec3 origin{0}, edge_u{0}, edge_v{0};  // m, the rectangle (lights::upright_frame)
  Sign::Lighting lighting = Sign::Lighting::Internal;
  double height = 0, max_distance = 0;  // m, h and Z h
  std::vector<glm::dvec3> safety, contrast, surround;  // m, aim points
  double safety_share = 1;  // -, f
};

struct GuidePoint {
  std::size_t route = 0;  // index into Case::routes
  double s = 0;           // m, arc length along the route
  glm::dvec3 eye{0};      // m
  std::int32_t eye_tet = -1;
  std::vector<std::size_t> signs;  // indices into RouteGuidance::signs()
};

// What one point sees of one sign in one frame.
struct SignSight {
  double distance = 0, max_distance = 0;  // m
  bool line_of_sight = false, within_distance = false, visible = false, legible = false;
  SignLuminance seen;  // NaN where nothing was seen
  SignJudgement judged;
  JinEstimate jin;
};

struct GuidanceFrame {
  double time = 0;                             // s
  std::string csv;                             // lighting/guidance_f<NNNN>.csv
  std::vector<std::vector<SignSight>> sights;  // per point, per its guiding sign
  std::vector<char> guided;                    // per point
  double guided_fraction = 0;                  // -, of the points (NaN without points)
};

class RouteGuidance {
public:
  // signs: find_signs' list. notes: what is left out and why (a [[sign]] whose region is not in
  // the mesh, route points outside the fluid, no [[sign]] at all).
  RouteGuidance(const Case& c, const mesh::TetMesh& mesh, const SurfaceShading& surfaces, const mesh::TetWalker& walker,
                const std::vector<SignInfo>& signs, std::vector<std::string>& notes);

  bool empty() const { return points_.empty(); }
  const std::vector<GuideSign>& signs() const { return signs_; }
  const std::vector<GuidePoint>& points() const { return points_; }

  // One frame: every (point, sign) sight through the frame's gather scene.
  GuidanceFrame evaluate(const GatherScene& scene, const optics::BandSet& bands, const SignCriteria& criteria,
                         std::size_t frame, double time, const std::string& label) const;
  // Per route (in case order), its "guidance" rule row of the frame (EN 1838 set).
  std::vector<RuleRow> rule_rows(const GuidanceFrame& f, std::size_t frame, const std::string& light) const;
  // metrics.json "lighting" "guidance" over the frames (in time order).
  Json record(const std::vector<GuidanceFrame>& frames) const;

private:
  const Case& c_;
  const mesh::TetMesh& mesh_;
  std::vector<GuideSign> signs_;
  std::vector<GuidePoint> points_;
};

// The sight of one sign from one eye (exposed for tests): gatherer on the frame's scene.
SignSight sight_sign(const GuideSign& sign, const glm::dvec3& eye, std::int32_t eye_tet, const Gatherer& gatherer,
                     const mesh::TetMesh& mesh, const optics::BandSet& bands, const SignCriteria& criteria,
                     std::uint64_t seed);

}  // namespace vst::projection
