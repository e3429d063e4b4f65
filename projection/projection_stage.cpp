#include "projection/projection_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unistd.h>

#include <omp.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/field/tet_walker.h"
#include "projection/camera.h"
#include "projection/gather.h"
#include "projection/image.h"
#include "projection/json.h"
#include "projection/render.h"
#if VST_HAVE_MONTECARLO
#include "projection/reference_render.h"
#endif
#include "projection/sampling.h"
#include "projection/sensors.h"
#include "projection/sign_history.h"
#include "projection/surfaces.h"
#include "projection/tone_map.h"
#include "solver/direct/medium_optics.h"
#include "solver/direct/scene_lights.h"

namespace vst::projection {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Files go to a hidden staging folder first and move into place together (see the header).
class Staging {
public:
  // A run killed before its commit leaves its staging folder: the next run clears those of
  // processes that no longer exist.
  explicit Staging(fs::path out) : out_(std::move(out)), dir_(out_ / (".vst-projection." + std::to_string(::getpid()))) {
    remove_stale_temporaries(out_, ".vst-projection.");
  }
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
  ~Staging() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path path(const fs::path& rel) {
    rel_.push_back(rel);
    return dir_ / rel;
  }
  std::vector<fs::path> commit() {
    std::vector<fs::path> done;
    for (const fs::path& rel : rel_) {
      std::error_code ec;
      fs::create_directories((out_ / rel).parent_path(), ec);
      fs::rename(dir_ / rel, out_ / rel, ec);
      if (ec) throw Error(ErrorCategory::Io, "cannot move the finished output into place: " + ec.message(), {(out_ / rel).string()});
      done.push_back(out_ / rel);
    }
    return done;
  }

private:
  fs::path out_, dir_;
  std::vector<fs::path> rel_;
};

struct FrameRef {
  std::size_t index = 0;
  double time = 0;  // s
};

std::string frame_tag(std::size_t i) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "_f%04zu", i);
  return buf;
}
std::string frame_label(const FrameRef& f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame %zu (t = %g s)", f.index, f.time);
  return buf;
}

std::vector<FrameRef> select_frames(const mesh::MeshFile& file, const std::optional<double>& filter) {
  std::vector<FrameRef> frames;
  if (file.medium_times.empty()) frames.push_back({0, 0.0});
  for (std::size_t i = 0; i < file.medium_times.size(); ++i) frames.push_back({i, file.medium_times[i]});
  if (!filter) return frames;
  if (!std::isfinite(*filter)) throw Error(ErrorCategory::Usage, "--frame needs a finite time in s");
  auto best = std::min_element(frames.begin(), frames.end(), [&](const FrameRef& a, const FrameRef& b) {
    return std::abs(a.time - *filter) < std::abs(b.time - *filter);
  });
  return {*best};
}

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

}  // namespace

ProjectionReport run_projection_stage(const Case& c, const mesh::MeshFile& file, const solver::Solution* solution,
                                      const fs::path& out_dir, ProgressSink* progress,
                                      const std::optional<std::string>& camera_filter,
                                      const std::optional<double>& frame_filter, const ProjectionOptions& options) {
  const auto t_start = Clock::now();
  ProjectionReport report;
  SignCriteria sign_criteria = options.criteria;
  sign_criteria.fds_visibility_factor = c.medium.visibility_factor;
  std::vector<SignHistoryRow> history;
  const optics::BandSet bands = optics::BandSet::from_settings(c.solver);
  const bool photometric = bands.photometric();

  // Everything the user can get wrong is checked before any work.
  std::vector<CameraModel> cameras;
  for (const Camera& cam : c.cameras)
    if (!camera_filter || cam.name == *camera_filter) cameras.emplace_back(cam);
  if (camera_filter && cameras.empty())
    throw Error(ErrorCategory::Usage, "the case has no camera named '" + *camera_filter + "'");
  const bool do_sensors = options.sensors && !camera_filter;
  if (do_sensors)
    for (const Sensor& s : c.sensors) sensor_points(s);
  const std::vector<FrameRef> frames = select_frames(file, frame_filter);
  if (solution && !solution->empty()) solution->validate();

  mesh::TetWalker walker(file.mesh);
  const SurfaceShading surfaces(c, file, bands);
  const direct::SceneLights lights = direct::SceneLights::from_case(c, bands, file.mesh);
  for (const std::string& s : lights.left_out()) report.notes.push_back("light left out: " + s);
  std::vector<std::int32_t> camera_tets;
  for (const CameraModel& cam : cameras) {
    std::int32_t t = walker.locate(cam.settings().position);
    if (t < 0) {
      SourceLocation w = cam.settings().where;
      w.key = "camera.position";
      throw Error(ErrorCategory::CaseFile, "camera '" + cam.settings().name + "' is not inside the fluid domain", w);
    }
    camera_tets.push_back(t);
  }
  const std::vector<SignInfo> signs = photometric ? find_signs(c, surfaces, file.mesh) : std::vector<SignInfo>{};
  if (!photometric) report.notes.push_back("sign verdicts left out: grey (thermal) band set has no photometry");
  const bool reference = c.solver.method == "montecarlo";
#if !VST_HAVE_MONTECARLO
  if (reference)
    throw Error(ErrorCategory::NotImplemented, "this VST build has no Monte Carlo path tracer", c.solver.where);
#endif
  if (reference) {
    report.notes.push_back("Monte Carlo reference: images from the path tracer (all light paths), with their "
                           "standard error in *_stderr.exr; sign verdicts left out (the reference renderer tracks "
                           "no sign footprints); sensors hold direct light only");
  } else if (!solution || solution->empty()) {
    report.notes.push_back("no solution: images hold direct light only");
  }
  if (!do_sensors && !c.sensors.empty()) report.notes.push_back("sensors left out: a single camera was asked for");
  std::vector<int> tracked;
  for (const SignInfo& s : signs) tracked.push_back(s.region);

  direct::DirectSettings dsettings = options.direct;
  dsettings.seed = c.solver.seed;
  Staging staging(out_dir);
  Json jcams = Json::array(), jsensors = Json::array(), jsigns = Json::array(), jframes = Json::array();
  const double setup_seconds = since(t_start);

  std::vector<std::vector<Raster>> animation(cameras.size());  // [output] gif: per camera, per frame
  for (const FrameRef& f : frames) {
    jframes.push(Json::object().set("index", static_cast<std::uint64_t>(f.index)).set("time_s", f.time));
    const direct::MediumOptics medium = direct::MediumOptics::from_mesh_file(file, f.index, c.medium, bands);
    std::optional<direct::DirectLight> engine;
    if (!lights.empty()) engine.emplace(walker, medium, lights, dsettings);
    GatherScene scene;
    scene.walker = &walker;
    scene.medium = &medium;
    scene.surfaces = &surfaces;
    scene.direct = engine ? &*engine : nullptr;
    if (solution && !solution->empty()) {
      scene.solution = solution;
      scene.solution_frame = solution->frame_for_time(f.time);
    }
    const Gatherer gatherer(scene);
    const std::string label = frame_label(f);
#if VST_HAVE_MONTECARLO
    // [solver] method = "montecarlo": every image is the unbiased path tracer's reference
    // (reference_render.h), with its standard error; no object-space solution is used.
    std::optional<montecarlo::PathTracer> tracer;
    if (reference) tracer.emplace(walker, medium, lights, reference_surfaces(surfaces, file.mesh, lights));
#endif

    for (std::size_t ci = 0; ci < cameras.size(); ++ci) {
      const CameraModel& cam = cameras[ci];
      RenderOptions ro;
      ro.frame_seed = f.index;
      ro.frame_label = label;
      ro.tracked_regions = tracked;
      RenderResult r;
      std::optional<BandImage> std_error;
#if VST_HAVE_MONTECARLO
      if (tracer) {
        ReferenceImage ref = render_reference(cam, *tracer, bands, camera_tets[ci], {f.index, label}, progress);
        r.image = std::move(ref.image);
        r.rays = ref.stats.paths;
        r.tet_steps = ref.stats.tet_steps;
        r.seconds = ref.seconds;
        r.threads = ref.threads;
        std_error = std::move(ref.std_error);
      } else
#endif
        r = render(cam, gatherer, camera_tets[ci], ro, progress);
      report.rays += r.rays;
      report.tet_steps += r.tet_steps;
      report.render_seconds += r.seconds;
      ++report.images;
      const std::vector<double> y = r.image.luminance(bands);
      const std::string base = cam.settings().name + frame_tag(f.index);
      Json files = Json::object();
      if (c.output.exr) {
        ExrMetadata meta{cam.settings().name, f.time, cam.samples_per_pixel(), {}};
        meta.extra["exposure_ev"] = std::to_string(cam.settings().exposure);
        write_exr(staging.path(fs::path("images") / (base + ".exr")), r.image, bands, meta);
        files.set("exr", "images/" + base + ".exr");
        if (std_error) {
          write_exr(staging.path(fs::path("images") / (base + "_stderr.exr")), *std_error, bands, meta);
          files.set("std_error_exr", "images/" + base + "_stderr.exr");
        }
      }
      if (c.output.png || c.output.gif) {
        Raster tone_mapped = tone_map(r.image, bands, cam.settings().exposure);
        if (c.output.png) {
          write_png(staging.path(fs::path("images") / (base + ".png")), tone_mapped);
          files.set("png", "images/" + base + ".png");
        }
        if (c.output.gif) animation[ci].push_back(std::move(tone_mapped));
      }
      LogScale scale = log_scale_for(y);
      if (c.output.false_colour) {
        write_png(staging.path(fs::path("images") / (base + "_false.png")),
                  false_colour(y, cam.width(), cam.height(), scale, photometric ? "cd/m2" : "W/m2/sr"));
        files.set("false_colour", "images/" + base + "_false.png");
      }
      jcams.push(Json::object()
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
                     .set("tet_steps_per_second", r.seconds > 0 ? static_cast<double>(r.tet_steps) / r.seconds : 0.0));
      for (std::size_t k = 0; k < signs.size() && r.coverage.size() == signs.size(); ++k) {
        const JinEstimate jin =
            jin_estimate(signs[k], cam.settings().position, camera_tets[ci], walker, medium, bands, sign_criteria);
        const SignVerdict v = sign_verdict(signs[k], cam, r.coverage[k], y, jin, sign_criteria);
        jsigns.push(sign_json(v, f));
        history.push_back({v.sign, v.camera, int(f.index), f.time, v});
        ++report.signs;
      }
    }

    if (do_sensors)
      for (const Sensor& s : c.sensors) {
        SensorResult r = measure_sensor(s, walker, engine ? &*engine : nullptr, bands, mix_seed(name_hash(s.name), f.index));
        const std::string base = s.name + frame_tag(f.index);
        write_text_atomically(staging.path(fs::path("sensors") / (base + ".csv")), sensor_csv(s, r, bands, label));
        // About 400 px wide and at least 120 px high (the scale bar's height), whole pixels per cell.
        const int magnify = std::clamp(std::max((400 + r.grid.n_u - 1) / r.grid.n_u, (120 + r.grid.n_v - 1) / r.grid.n_v), 1, 64);
        // Row 0 of the picture is the sensor's last v row, so +v points up in the picture.
        std::vector<double> flipped(r.illuminance.size());
        for (int j = 0; j < r.grid.n_v; ++j)
          for (int i = 0; i < r.grid.n_u; ++i)
            flipped[static_cast<std::size_t>(r.grid.n_v - 1 - j) * r.grid.n_u + i] = r.illuminance[static_cast<std::size_t>(j) * r.grid.n_u + i];
        const LogScale scale = log_scale_for(r.illuminance, 4);
        write_png(staging.path(fs::path("sensors") / (base + ".png")),
                  false_colour(flipped, r.grid.n_u, r.grid.n_v, scale, photometric ? "lx" : "W/m2", magnify));
        ++report.sensors;
        jsensors.push(Json::object()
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
                          .set("seconds", r.seconds));
      }
  }

  const SignCriteria& k = sign_criteria;
  Json criteria = Json::object()
                      .set("min_safety_luminance_cd_m2", k.min_safety_luminance)
                      .set("threshold_contrast", k.threshold_contrast)
                      .set("jin_C_emitting", k.jin_emitting)
                      .set("jin_C_reflecting", k.jin_reflecting)
                      .set("fds_visibility_factor", k.fds_visibility_factor)
                      .set("fds_max_visibility_m", k.fds_max_visibility);
  Json notes = Json::array();
  for (const std::string& n : report.notes) notes.push(n);
  report.total_seconds = since(t_start);
  Json metrics = Json::object()
                     .set("format", "vst-metrics")
                     .set("format_version", 1)
                     .set("case", c.title)
                     .set("bands", bands.name())
                     .set("radiance_unit", radiance_unit(bands))
                     .set("illuminance_unit", photometric ? "lx" : "W/m^2")
                     .set("solution", reference ? std::string("montecarlo") : solution && !solution->empty() ? solution->method() : std::string("none"))
                     .set("threads", omp_get_max_threads())
                     .set("frames", jframes)
                     .set("cameras", jcams)
                     .set("sensors", jsensors)
                     .set("sign_criteria", criteria)
                     .set("signs", jsigns)
                     .set("notes", notes)
                     .set("timings", Json::object()
                                         .set("setup_seconds", setup_seconds)
                                         .set("render_seconds", report.render_seconds)
                                         .set("total_seconds", report.total_seconds)
                                         .set("rays", report.rays)
                                         .set("tet_steps", report.tet_steps)
                                         .set("rays_per_second", report.render_seconds > 0 ? report.rays / report.render_seconds : 0.0)
                                         .set("tet_steps_per_second",
                                              report.render_seconds > 0 ? report.tet_steps / report.render_seconds : 0.0));
  for (std::size_t ci = 0; ci < cameras.size() && c.output.gif; ++ci)
    if (!animation[ci].empty())
      write_gif_animation(staging.path(fs::path("images") / (cameras[ci].settings().name + ".gif")), animation[ci],
                          c.output.gif_fps);
  if (!history.empty()) {
    write_text_atomically(staging.path("signs.csv"), sign_history_csv(history));
    write_text_atomically(staging.path("signs.svg"), sign_history_svg(history, sign_criteria));
  }
  write_text_atomically(staging.path("metrics.json"), metrics.dump());
  report.files = staging.commit();
  return report;
}

}  // namespace vst::projection
