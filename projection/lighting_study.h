#pragma once
// The emergency-lighting study of a projection run (issue 18): every [[route]] and [[area]]
// judged per medium frame by the rules of lighting_rules.h on the illuminance of
// route_light.h. Files (staged like every output of the stage, docs/projection.md):
//
// | file                          | content                                                      |
// |-------------------------------|--------------------------------------------------------------|
// | lighting/points_f<NNNN>.csv   | per evaluation point: target, segment, role, s, offset,      |
// |                               | x, y, z (m), E_direct_lux, E_total_lux (nan: not available)  |
// | lighting/rules.csv            | every rule row of every frame, with its first failure time   |
// | metrics.json "lighting"       | the same rows and per-target statistics (record())           |
// | lighting/guidance_f<NNNN>.csv | with [[sign]]s: per route centre-line point and guiding sign, |
// |                               | what the eye sees of it (route_signs.h); metrics.json        |
// |                               | "lighting" "guidance" and a "guidance" rule row per route     |
//
// Which luminaires are on: [rules] mode = "all" (every light), "emergency" (the [[light]]s with
// emergency = true). Emitting [[surface]] regions (internally lit safety signs) stay on in
// both: safety signs are lit in emergency mode (EN 1838:2013 clause 5). The total exists only
// when the frame has a solution solved with the same luminaires on. The solution is solved
// with every light of the case, so in emergency mode with mains lights present the indirect
// part is left out (NaN, and a note says so) rather than taken from a field the mains lights
// made; to get it, solve a case whose only [[light]]s are the emergency ones. Grey (thermal)
// band sets have no photometry: the study is left out with a note.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/case.h"
#include "mesh/field/tet_walker.h"
#include "projection/gather.h"
#include "projection/json.h"
#include "projection/lighting_rules.h"
#include "projection/route_points.h"
#include "projection/route_signs.h"
#include "projection/signs.h"
#include "projection/surfaces.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/scene_lights.h"
#include "solver/direct/view_direct.h"
#include "solver/optics/bands.h"
#include "solver/solution.h"

namespace vst::projection {

// What one frame of the stage lends the study.
struct LightingFrame {
  // The frame's gathering scene, as its views use it: walker, medium, surfaces, the direct
  // engine of every light (null without sources), deterministic view_direct, solution frame.
  GatherScene gather;
  direct::DirectSettings direct;  // for an emergency-only engine
  SignCriteria criteria;          // the sign verdicts' criteria (guidance along routes)
  std::size_t index = 0;          // medium frame
  double time = 0;                // s
  std::string label;
};

// One evaluation point of a frame with its illuminance, for the study report's plans
// (study_report.h).
struct PointSample {
  std::string kind, target;          // "route" or "area"; its name
  EvalPoint point;
  glm::dvec2 cell{0};                // m, an area point's grid cell (0 on a route)
  double e_direct = 0, e_total = 0;  // lx (NaN: outside the fluid / not available)
};

class LightingStudy {
public:
  // notes: what the study leaves out and why. reference: [solver] method = "montecarlo" (no
  // stored solution to gather from).
  // surfaces, walker, signs (find_signs): for the [[sign]] guidance along the routes.
  LightingStudy(const Case& c, const mesh::TetMesh& mesh, const solver::Solution* solution, bool reference,
                const optics::BandSet& bands, const SurfaceShading& surfaces, const mesh::TetWalker& walker,
                const std::vector<SignInfo>& signs, std::vector<std::string>& notes);

  bool empty() const { return routes_.empty() && areas_.empty(); }
  bool total_available() const { return total_; }

  struct FrameResult {
    std::string points_csv;  // lighting/points_f<NNNN>.csv
    std::vector<RuleRow> rows;
    Json record;  // per target: points, statistics of E_direct and E_total
    std::vector<PointSample> samples;  // every point, as points_csv lists them
    std::optional<GuidanceFrame> guidance;  // with [[sign]]s: lighting/guidance_f<NNNN>.csv and more
  };
  FrameResult evaluate(const LightingFrame& f) const;

  // metrics.json "lighting": settings, targets, the per-frame records and every rule row with
  // its first failure time; "guidance" (null without [[sign]]s) from the frames' guidance.
  Json record(const std::vector<Json>& frames, const std::vector<RuleRow>& rows,
              const std::vector<std::optional<double>>& first_fail, const std::vector<std::string>& points_csv,
              const std::vector<GuidanceFrame>& guidance = {}) const;

private:
  const Case& c_;
  optics::BandSet bands_;
  std::vector<RoutePoints> routes_;
  std::vector<AreaPoints> areas_;
  std::optional<RouteGuidance> guidance_;  // [[sign]]s guiding [[route]]s
  std::unique_ptr<direct::SceneLights> emergency_lights_;  // mode = "emergency" only
  std::vector<std::string> lights_on_;
  bool total_ = false;
  std::string indirect_;  // "solution" or why the total is left out
};

}  // namespace vst::projection
