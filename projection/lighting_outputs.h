#pragma once
// The emergency-lighting study's outputs over one projection run (issue 18), kept apart from
// the stage driver (projection_stage.cpp): per frame the points' CSV, at the end
// lighting/rules.csv, the metrics.json "lighting" record, the log's rule table and the study
// report (study_report.h). Every file goes through the run's Staging, so a failed run writes
// none of them.
#include <optional>
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/tet_mesh.h"
#include "projection/json.h"
#include "projection/lighting_rules.h"
#include "projection/lighting_study.h"
#include "projection/output_staging.h"
#include "projection/sign_history.h"
#include "projection/signs.h"
#include "projection/study_report.h"

namespace vst::projection {

class LightingOutputs {
public:
  // One frame: the study's points and rules; lighting/points_f<NNNN>.csv staged (tag: _f<NNNN>),
  // and lighting/guidance_f<NNNN>.csv with [[sign]]s.
  void add_frame(const LightingStudy& study, const LightingFrame& f, const std::string& tag, Staging& staging);

  // After the last frame: lighting/rules.csv staged, the first failure of every rule; returns
  // the "lighting" record. summary: the rules of record, one line each (rules_summary).
  Json finish(const LightingStudy& study, Staging& staging, std::vector<std::string>& summary);

  // What the report draws that the study does not hold.
  struct ReportScene {
    const Case* c = nullptr;  // title, materials (openings are drawn apart from walls)
    const mesh::TetMesh* mesh = nullptr;
    std::vector<SignInfo> signs;
    std::vector<SignHistoryRow> sign_history;
    std::vector<std::string> notes;
    const Json* lighting = nullptr;  // the record finish() returned (its "guidance" where present)
  };
  // After finish(): report/ staged (linking every CSV and SVG staged so far); returns the
  // metrics.json "report" record.
  Json report(const ReportScene& scene, Staging& staging) const;

private:
  std::vector<RuleRow> rows_;                    // every frame's
  std::vector<std::optional<double>> first_fail_;  // per row, set by finish()
  std::vector<Json> frame_records_;              // per frame: the targets' statistics
  std::vector<std::string> points_csv_;          // lighting/points_f<NNNN>.csv staged
  std::vector<ReportFrame> frames_;              // per frame: every point with its illuminance
  std::vector<GuidanceFrame> guidance_;          // with [[sign]]s: per frame, what the routes see of them
};

}  // namespace vst::projection
