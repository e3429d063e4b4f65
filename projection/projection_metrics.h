#pragma once
// The records of metrics.json (docs/projection.md), built apart from the stage driver
// (projection_stage.cpp) so that the driver reads as its steps and the file's layout sits in
// one place: one function per record, one for the file's top level. Keys and their order are
// the file format (format_version 1): change them together with docs/projection.md.
#include <cstddef>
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

}  // namespace vst::projection
