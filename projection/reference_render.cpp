#include "projection/reference_render.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>

#include <omp.h>

#include "core/error.h"
#include "core/parallel.h"
#include "projection/sampling.h"

namespace vst::projection {

montecarlo::SurfaceProperties reference_surfaces(const SurfaceShading& shading, const mesh::TetMesh& mesh,
                                                 const direct::SceneLights& lights) {
  const int nb = shading.num_bands();
  require(shading.size() == mesh.patches.size(), "reference_surfaces: shading does not match the mesh patches");
  montecarlo::SurfaceProperties s = montecarlo::SurfaceProperties::black(mesh.patches.size(), nb);
  std::vector<std::uint8_t> light_patch(mesh.patches.size(), 0);
  for (const direct::SceneLight& l : lights)
    if (l.kind == direct::SceneLight::Kind::Area && l.region >= 0)
      for (std::size_t p = 0; p < mesh.patches.size(); ++p)
        if (mesh.patches[p].region == l.region) light_patch[p] = 1;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    const PatchShading& ps = shading.patch(std::int32_t(p));
    s.open[p] = ps.open ? 1 : 0;
    for (int b = 0; b < nb; ++b) s.reflectance[p * std::size_t(nb) + std::size_t(b)] = ps.open ? 0.0 : ps.reflectance[b];
  }
  // The emission that is not a light: openings' L_open, textures / plain emitters outside a
  // light, and (grey) thermal emission everywhere, also on an area light's patches.
  s.emission_at = [&shading, light_patch, nb](std::int32_t p, const glm::dvec3& x, double* L) {
    const PatchShading& ps = shading.patch(p);
    optics::BandSpectrum e = ps.open ? ps.open_radiance : light_patch[std::size_t(p)] ? ps.thermal : shading.emitted(p, x);
    for (int b = 0; b < nb; ++b) L[b] = e[b];
  };
  // The array form holds the same at the patch centroid (for code that reads it directly).
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    std::vector<double> L(std::size_t(nb), 0.0);
    s.emission_at(std::int32_t(p), mesh.patches[p].centroid, L.data());
    for (int b = 0; b < nb; ++b) s.emission[p * std::size_t(nb) + std::size_t(b)] = L[std::size_t(b)];
  }
  return s;
}

ReferenceImage render_reference(const CameraModel& camera, const montecarlo::PathTracer& tracer,
                                const optics::BandSet& bands, std::int32_t camera_tet, const ReferenceOptions& options,
                                ProgressSink* progress) {
  const auto start = std::chrono::steady_clock::now();
  const int W = camera.width(), H = camera.height(), spp = camera.samples_per_pixel(), nb = tracer.num_bands();
  require(bands.size() == nb, "render_reference: band set and tracer differ");
  require(camera_tet >= 0, "render_reference: the camera must lie in the fluid");
  std::vector<double> weights(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) weights[std::size_t(b)] = bands.photometric() ? bands[b].luminance_weight : 1.0;

  ReferenceImage out;
  out.image = BandImage(W, H, nb);
  out.std_error = BandImage(W, H, nb);
  out.luminance_std_error.assign(std::size_t(W) * std::size_t(H), 0.0);
  ProgressStep step(progress, "reference camera " + camera.settings().name + ", " + options.frame_label, std::size_t(H));
  std::mutex m;
  ExceptionCapture capture;  // the first failing row in row-major order, whatever the schedule
  montecarlo::PathStats total;
  int threads = 1;
  std::size_t rows_done = 0;

#pragma omp parallel
  {
#pragma omp single
    threads = omp_get_num_threads();
    montecarlo::PathStats local;
#pragma omp for schedule(dynamic, 1)
    for (int y = 0; y < H; ++y) {
      capture.run(y, [&] {
        for (int x = 0; x < W; ++x) {
          const std::uint32_t pattern = camera.pixel_pattern(x, y, options.frame_seed);
          montecarlo::SampleStats acc(nb, weights.data());
          for (int s = 0; s < spp; ++s) {
            // Independent uniform position per path (exact standard errors), its own stream.
            Rng pos(mix_seed(pattern, std::uint64_t(s), 0x7265f00d));
            const ViewRay ray = camera.pixel_ray(x, y, pos.uniform2());
            const optics::BandSpectrum L =
                tracer.sample_radiance(ray.origin, ray.dir, camera_tet, mix_seed(pattern, std::uint64_t(s), 0x70a7), local);
            acc.add(L, [&] {
              return "camera '" + camera.settings().name + "', pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                  "), " + options.frame_label + ", path " + std::to_string(s);
            });
          }
          const montecarlo::Estimate e = acc.estimate();
          double* v = out.image.pixel(x, y);
          double* se = out.std_error.pixel(x, y);
          for (int b = 0; b < nb; ++b) {
            v[b] = e.mean[b];
            se[b] = e.std_error[b];
          }
          out.luminance_std_error[std::size_t(y) * std::size_t(W) + std::size_t(x)] = e.weighted_std_error;
        }
        std::lock_guard<std::mutex> lock(m);
        ++rows_done;
        if (omp_get_thread_num() == 0) step.advance(rows_done);
      });
    }
    std::lock_guard<std::mutex> lock(m);
    total += local;
  }
  capture.rethrow();
  step.advance(std::size_t(H));
  out.stats = total;
  out.threads = threads;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

ReferenceSensor measure_sensor_reference(const Sensor& sensor, const montecarlo::PathTracer& tracer,
                                         const optics::BandSet& bands, int samples, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  require(samples >= 1, "measure_sensor_reference: samples must be >= 1");
  const int nb = tracer.num_bands();
  require(bands.size() == nb, "measure_sensor_reference: band set and tracer differ");
  std::vector<double> weights(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) weights[std::size_t(b)] = bands.photometric() ? bands[b].luminance_weight : 1.0;
  ReferenceSensor out;
  out.grid = sensor_points(sensor);
  const std::size_t n = out.grid.points.size();
  out.illuminance.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.std_error.assign(n, std::numeric_limits<double>::quiet_NaN());
  std::mutex m;
  ExceptionCapture capture;  // the first failing point, whatever the schedule
#pragma omp parallel
  {
    montecarlo::PathStats local;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
      capture.run(i, [&] {
        const glm::dvec3& x = out.grid.points[std::size_t(i)];
        const std::int32_t tet = tracer.walker().locate(x);
        if (tet < 0) return;  // inside an obstruction: no value (sensors.h)
        const direct::ScenePoint p{x, tet, -1};
        const std::uint64_t point_seed = mix_seed(seed, std::uint64_t(i));
        montecarlo::SampleStats acc(nb, weights.data());
        for (int s = 0; s < samples; ++s)
          acc.add(tracer.sample_irradiance(p, out.grid.normal, mix_seed(point_seed, std::uint64_t(s)), local), [&] {
            return "sensor '" + sensor.name + "', point " + std::to_string(i) + ", path " + std::to_string(s);
          });
        const montecarlo::Estimate e = acc.estimate();
        out.illuminance[std::size_t(i)] = e.weighted_mean;
        out.std_error[std::size_t(i)] = e.weighted_std_error;
      });
    }
    std::lock_guard<std::mutex> lock(m);
    out.paths += local;
  }
  capture.rethrow();
  out.stats = sensor_statistics(out.illuminance);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace vst::projection
