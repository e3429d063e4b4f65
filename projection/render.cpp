#include "projection/render.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include <omp.h>

#include "core/error.h"
#include "core/parallel.h"
#include "projection/sampling.h"

namespace vst::projection {

RenderResult render(const CameraModel& camera, const Gatherer& gatherer, std::int32_t camera_tet,
                    const RenderOptions& options, ProgressSink* progress) {
  const auto start = std::chrono::steady_clock::now();
  const int W = camera.width(), H = camera.height(), spp = camera.samples_per_pixel(), nb = gatherer.num_bands();
  RenderResult out;
  out.image = BandImage(W, H, nb);
  const std::size_t npix = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
  for (int r : options.tracked_regions)
    out.coverage.push_back({r, std::vector<std::uint32_t>(npix, 0), std::vector<double>(npix, 0.0)});
  const SurfaceShading& surfaces = *gatherer.scene().surfaces;

  ProgressStep step(progress, "camera " + camera.settings().name + ", " + options.frame_label, static_cast<std::size_t>(H));
  std::atomic<std::size_t> rows_done{0};
  ExceptionCapture capture;  // the first failing row in row-major order, whatever the schedule
  std::uint64_t rays = 0, steps = 0, escaped = 0;
  int threads = 1;

#pragma omp parallel reduction(+ : rays, steps, escaped)
  {
#pragma omp single
    threads = omp_get_num_threads();
#pragma omp for schedule(dynamic, 1)
    for (int y = 0; y < H; ++y) {
      capture.run(y, [&] {
        for (int x = 0; x < W; ++x) {
          const std::size_t pix = static_cast<std::size_t>(y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x);
          const std::uint32_t pattern =
              options.fixed_pattern ? *options.fixed_pattern : camera.pixel_pattern(x, y, options.frame_seed);
          double* value = out.image.pixel(x, y);
          for (int s = 0; s < spp; ++s) {
            const ViewRay ray =
                camera.pixel_ray(x, y, cmj_sample(static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(spp), pattern));
            const GatherSample g =
                gatherer.trace(ray.origin, ray.dir, camera_tet, mix_seed(pattern, static_cast<std::uint64_t>(s), 0x5eed));
            ++rays;
            steps += g.tet_steps;
            if (g.hit_patch < 0) ++escaped;
            for (int b = 0; b < nb; ++b) {
              const double v = g.radiance[b];
              if (!std::isfinite(v) || v < 0)
                throw Error(ErrorCategory::Numerical,
                            "camera '" + camera.settings().name + "', pixel (" + std::to_string(x) + ", " +
                                std::to_string(y) + "), " + options.frame_label + ": band " + std::to_string(b) +
                                " radiance " + std::to_string(v) + " is " + (std::isfinite(v) ? "negative" : "not finite"),
                            camera.settings().where);
              value[b] += v;
            }
            if (g.hit_patch >= 0) {
              const int region = surfaces.patch(g.hit_patch).region;
              for (RegionCoverage& c : out.coverage)
                if (c.region == region) {
                  ++c.hits[pix];
                  c.emitted_luminance[pix] += surfaces.emitted_luminance(g.hit_patch, g.hit_point);
                }
            }
          }
          for (int b = 0; b < nb; ++b) value[b] /= spp;
        }
        const std::size_t done = ++rows_done;
        if (omp_get_thread_num() == 0) step.advance(done);
      });
    }
  }
  capture.rethrow();
  step.advance(static_cast<std::size_t>(H));
  out.rays = rays;
  out.tet_steps = steps;
  out.rays_escaped = escaped;
  out.threads = threads;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace vst::projection
