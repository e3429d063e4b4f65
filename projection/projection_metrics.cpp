#include "projection/projection_metrics.h"

#include <algorithm>
#include <limits>

#include <omp.h>

#include "projection/image.h"

namespace vst::projection {
namespace {

Json luminance_stats(const std::vector<double>& y) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0, sum = 0;
  for (double v : y) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
  }
  return Json::object().set("mean", y.empty() ? 0.0 : sum / static_cast<double>(y.size())).set("min", lo).set("max", hi);
}

Json vec3(const glm::dvec3& v) { return Json(Json::Array{v.x, v.y, v.z}); }

Json criteria_json(const SignCriteria& k) {
  return Json::object()
      .set("min_safety_luminance_cd_m2", k.min_safety_luminance)
      .set("threshold_contrast", k.threshold_contrast)
      .set("jin_C_emitting", k.jin_emitting)
      .set("jin_C_reflecting", k.jin_reflecting)
      .set("fds_visibility_factor", k.fds_visibility_factor)
      .set("fds_max_visibility_m", k.fds_max_visibility);
}

Json timings_json(const ProjectionReport& report, double setup_seconds) {
  return Json::object()
      .set("setup_seconds", setup_seconds)
      .set("render_seconds", report.render_seconds)
      .set("total_seconds", report.total_seconds)
      .set("rays", report.rays)
      .set("tet_steps", report.tet_steps)
      .set("rays_per_second", report.render_seconds > 0 ? report.rays / report.render_seconds : 0.0)
      .set("tet_steps_per_second", report.render_seconds > 0 ? report.tet_steps / report.render_seconds : 0.0);
}

}  // namespace

Json frame_json(const FrameRef& f) {
  return Json::object().set("index", static_cast<std::uint64_t>(f.index)).set("time_s", f.time);
}

Json camera_json(const CameraModel& cam, const FrameRef& f, const Json& files, const std::vector<double>& y,
                 const LogScale& scale, const RenderResult& r) {
  return Json::object()
      .set("camera", cam.settings().name)
      .set("type", cam.settings().type == Camera::Type::Pinhole ? "pinhole" : "equirectangular")
      .set("frame", static_cast<std::uint64_t>(f.index))
      .set("time_s", f.time)
      .set("resolution", Json(Json::Array{cam.width(), cam.height()}))
      .set("samples_per_pixel", cam.samples_per_pixel())
      .set("exposure_ev", cam.settings().exposure)
      .set("files", files)
      .set("luminance", luminance_stats(y))
      .set("false_colour_scale", Json(Json::Array{scale.lo, scale.hi}))
      .set("rays", r.rays)
      .set("rays_escaped", r.rays_escaped)
      .set("tet_steps", r.tet_steps)
      .set("seconds", r.seconds)
      .set("threads", r.threads)
      .set("rays_per_second", r.seconds > 0 ? static_cast<double>(r.rays) / r.seconds : 0.0)
      .set("tet_steps_per_second", r.seconds > 0 ? static_cast<double>(r.tet_steps) / r.seconds : 0.0);
}

Json sensor_json(const Sensor& s, const FrameRef& f, const SensorResult& r, const std::string& base) {
  return Json::object()
      .set("sensor", s.name)
      .set("frame", static_cast<std::uint64_t>(f.index))
      .set("time_s", f.time)
      .set("grid", Json(Json::Array{r.grid.n_u, r.grid.n_v}))
      .set("normal", vec3(r.grid.normal))
      .set("points", static_cast<std::uint64_t>(r.stats.points))
      .set("points_outside", static_cast<std::uint64_t>(r.stats.points_outside))
      .set("E_min", r.stats.min)
      .set("E_mean", r.stats.mean)
      .set("E_max", r.stats.max)
      .set("uniformity_min_mean", r.stats.uniformity)
      .set("csv", "sensors/" + base + ".csv")
      .set("png", "sensors/" + base + ".png")
      .set("seconds", r.seconds);
}

Json sign_json(const SignVerdict& v, const FrameRef& f) {
  Json jin = Json::object()
                 .set("K_mean_per_m", v.jin.k_mean)
                 .set("C", v.jin.c)
                 .set("S_m", v.jin.s)
                 .set("distance_m", v.jin.distance)
                 .set("within_S", v.jin.within)
                 .set("line_of_sight_clear", v.jin.line_of_sight_clear)
                 .set("K_local_per_m", v.jin.k_local)
                 .set("fds_visibility_m", v.jin.s_fds);
  return Json::object()
      .set("sign", v.sign)
      .set("camera", v.camera)
      .set("frame", static_cast<std::uint64_t>(f.index))
      .set("time_s", f.time)
      .set("in_view", v.in_view)
      .set("face_pixels", static_cast<std::uint64_t>(v.face_pixels))
      .set("footprint_pixels", static_cast<std::uint64_t>(v.footprint_pixels))
      .set("surround_pixels", static_cast<std::uint64_t>(v.surround_pixels))
      .set("ring_width_px", v.ring_width)
      .set("L_face", v.l_face)
      .set("L_safety", v.l_safety)
      .set("L_contrast", v.l_contrast)
      .set("L_surround", v.l_surround)
      .set("contrast", v.contrast)
      .set("internal_contrast", v.internal_contrast)
      .set("luminance_ratio", v.ratio)
      .set("visible", v.visible)
      .set("legible", v.legible)
      .set("jin", jin);
}

Json metrics_json(const Case& c, const optics::BandSet& bands, const std::string& solution, const MetricsRecords& records,
                  const SignCriteria& criteria, const ProjectionReport& report, double setup_seconds) {
  Json notes = Json::array();
  for (const std::string& n : report.notes) notes.push(n);
  return Json::object()
      .set("format", "vst-metrics")
      .set("format_version", 1)
      .set("case", c.title)
      .set("bands", bands.name())
      .set("radiance_unit", radiance_unit(bands))
      .set("illuminance_unit", bands.photometric() ? "lx" : "W/m^2")
      .set("solution", solution)
      .set("threads", omp_get_max_threads())
      .set("frames", records.frames)
      .set("cameras", records.cameras)
      .set("sensors", records.sensors)
      .set("sign_criteria", criteria_json(criteria))
      .set("signs", records.signs)
      .set("notes", notes)
      .set("timings", timings_json(report, setup_seconds));
}

}  // namespace vst::projection
