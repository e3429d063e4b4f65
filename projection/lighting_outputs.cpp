#include "projection/lighting_outputs.h"

#include "core/atomic_file.h"

namespace vst::projection {

void LightingOutputs::add_frame(const LightingStudy& study, const LightingFrame& f, const std::string& tag,
                                Staging& staging) {
  LightingStudy::FrameResult r = study.evaluate(f);
  const std::string name = "lighting/points" + tag + ".csv";
  write_text_atomically(staging.path(name), r.points_csv);
  points_csv_.push_back(name);
  frame_records_.push_back(std::move(r.record));
  if (r.guidance) {
    write_text_atomically(staging.path("lighting/guidance" + tag + ".csv"), r.guidance->csv);
    r.guidance->csv.clear();  // written; the record needs the verdicts only
    guidance_.push_back(std::move(*r.guidance));
  }
  for (RuleRow& row : r.rows) rows_.push_back(std::move(row));
  frames_.push_back({f.index, f.time, std::move(r.samples)});
}

Json LightingOutputs::finish(const LightingStudy& study, Staging& staging, std::vector<std::string>& summary) {
  first_fail_ = first_failures(rows_);
  write_text_atomically(staging.path("lighting/rules.csv"), rules_csv(rows_, first_fail_));
  summary = rules_summary(rows_, first_fail_);
  return study.record(frame_records_, rows_, first_fail_, points_csv_, guidance_);
}

Json LightingOutputs::report(const ReportScene& scene, Staging& staging) const {
  StudyReportInput in;
  in.title = scene.c->title;
  in.frames = frames_;
  in.rows = rows_;
  in.first_fail = first_fail_;
  in.slice_z = plan_slice_height(frames_);
  std::vector<bool> open;
  for (const Material& m : scene.c->materials) open.push_back(m.open);
  if (scene.mesh) in.walls = slice_boundary(*scene.mesh, in.slice_z, open);
  for (const SignInfo& s : scene.signs) in.signs.push_back({s.name, s.centre});
  in.sign_history = scene.sign_history;
  in.notes = scene.notes;
  for (const auto& rel : staging.staged()) {
    const std::string ext = rel.extension().string();
    if (ext == ".csv" || ext == ".svg") in.linked_files.push_back(rel.generic_string());
  }
  if (scene.lighting) in.guidance = read_guidance(*scene.lighting);
  return stage_study_report(in, staging);
}

}  // namespace vst::projection
