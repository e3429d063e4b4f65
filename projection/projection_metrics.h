#pragma once
// The records of metrics.json (docs/projection.md), built apart from the stage driver
// (projection_stage.cpp) so that the driver reads as its steps and the file's layout sits in
// one place: one function per record, one for the file's top level. Keys and their order are
// the file format (format_version 1): change them together with docs/projection.md.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/case.h"
#include "projection/camera.h"
#include "projection/json.h"
#include "projection/projection_stage.h"
#include "projection/render.h"
#include "projection/sensors.h"
#include "projection/signs.h"
#include "projection/tone_map.h"
#include "solver/optics/bands.h"

namespace vst::projection {

// A medium frame of mesh.h5 that the run projects.
struct FrameRef {
  std::size_t index = 0;
  double time = 0;  // s
};

// The per-record arrays, filled frame by frame.
struct MetricsRecords {
  Json frames = Json::array(), cameras = Json::array(), sensors = Json::array(), signs = Json::array();
  Json lighting;  // the emergency-lighting study (lighting_study.h); null when none was made
  Json report;    // the study report's files (study_report.h); null when none was written
};

Json frame_json(const FrameRef& f);
// One image: the camera, the files written (files), its luminance statistics (y: per pixel,
// scale: the false-colour scale) and the renderer's counts and speed.
Json camera_json(const CameraModel& cam, const FrameRef& f, const Json& files, const std::vector<double>& y,
                 const LogScale& scale, const RenderResult& r);
// One sensor grid; base: the file name stem of its CSV and PNG under sensors/.
Json sensor_json(const Sensor& s, const FrameRef& f, const SensorResult& r, const std::string& base);
Json sign_json(const SignVerdict& v, const FrameRef& f);

// The whole file. solution: "montecarlo", the solution's method or "none"; report: the notes,
// totals and timings (total_seconds set); setup_seconds: the time before the first frame.
Json metrics_json(const Case& c, const optics::BandSet& bands, const std::string& solution, const MetricsRecords& records,
                  const SignCriteria& criteria, const ProjectionReport& report, double setup_seconds);

// ---- merging into an earlier metrics.json (vst project --camera / --view, issue 16) ----------
// The earlier file at `file`, read and checked before anything is rendered; nullopt when there
// is none. vst::Error(InputFile) naming the file when it is not JSON, not a vst-metrics file of
// format_version 1 with well-formed records, or holds another band set or solution method than
// this run (bands: BandSet::name(); solution: as for metrics_json): the file is then left as it is.
std::optional<Json> read_metrics_for_merge(const std::filesystem::path& file, const std::string& bands,
                                           const std::string& solution);
// The records of both runs (record_merge.h): camera and sign records of each camera and frame
// rendered now, sensor records of each sensor and frame measured now, frames projected now
// replace the earlier ones; all other earlier records are kept, and so is the earlier
// "lighting" study unless this run made one. `earlier` has passed
// read_metrics_for_merge.
MetricsRecords merge_records(const Json& earlier, const MetricsRecords& now);
// The camera names the metrics.json at `file` records, in first-seen order; none when there
// is no such file. vst::Error(InputFile) naming it when it is not JSON.
std::vector<std::string> recorded_cameras(const std::filesystem::path& file);
// The text of an earlier run's file; nullopt when there is none, vst::Error(Io) naming it when
// it cannot be read.
std::optional<std::string> read_earlier_file(const std::filesystem::path& file);

}  // namespace vst::projection
