// Cross-method images of the corridor (issue 8): the camera view made from a stored zone or
// discrete-ordinates solution (the projection's Gatherer) against the unbiased Monte Carlo
// path tracer's image of the same view, with its standard error; and the time a Monte Carlo
// render would need to reach the method's error, next to the time of projecting the stored
// solution (the ratio users weigh when they add viewpoints).
//
// | constant            | value      | why                                                        |
// |---------------------|------------|------------------------------------------------------------|
// | image               | 64 x 36 px | the case's first camera, smaller: the reference's cost     |
// | block               | 8 x 6 px   | errors are compared on 48 block means: per-pixel MC noise  |
// |                     |            | would hide the solvers' errors                             |
// | gather spp          | 16         | stratified gather (noise << solver error)                  |
// | reference spp       | 1024       | block-mean relative s.e. ~1 % in the lit blocks            |
//
// Error: RMS over blocks of (L_method - L_MC) divided by the mean MC block luminance (relative
// RMSE of luminance; dark blocks such as the open doorway do not blow up a per-block ratio).
// The reference's own contribution is sigma = RMS block s.e. / mean; the solver's error is
// estimated as sqrt(max(RMSE^2 - sigma^2, 0)) (the MC noise is independent of the solver). The
// time ratio is per pixel: the Monte Carlo time to an image whose per-pixel noise equals the
// solver's per-pixel error is t_MC sigma_px^2 / err_px^2 (error ~ 1/sqrt(paths)).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

#include "mesh/stage/mesh_stage.h"
#include "projection/camera.h"
#include "projection/reference_render.h"
#include "projection/render.h"
#include "solver/montecarlo/path_tracer.h"
#include "solver/stage/solve_stage.h"
#include "validation/scene.h"
#include "validation/validate.h"

namespace vst::validation {

namespace {

constexpr int kWidth = 64, kHeight = 36, kBlockW = 8, kBlockH = 6;
constexpr int kGatherSpp = 16, kReferenceSpp = 1024;

struct BlockImage {
  std::vector<double> mean, std_error;  // per block (row-major), cd/m^2
};

BlockImage blocks_of(const std::vector<double>& y, const std::vector<double>* se) {
  const int bx = kWidth / kBlockW, by = kHeight / kBlockH;
  BlockImage b;
  b.mean.assign(std::size_t(bx * by), 0.0);
  b.std_error.assign(b.mean.size(), 0.0);
  const double n = double(kBlockW * kBlockH);
  for (int py = 0; py < kHeight; ++py)
    for (int px = 0; px < kWidth; ++px) {
      const std::size_t k = std::size_t((py / kBlockH) * bx + px / kBlockW), i = std::size_t(py * kWidth + px);
      b.mean[k] += y[i] / n;
      if (se) b.std_error[k] += (*se)[i] * (*se)[i] / (n * n);  // independent pixels
    }
  for (double& v : b.std_error) v = std::sqrt(v);
  return b;
}

Case small_view(const Case& c) {
  if (c.cameras.empty()) throw Error(ErrorCategory::CaseFile, "this comparison needs a [[camera]]", {c.file.string()});
  Case s = c;
  s.cameras.resize(1);
  s.cameras[0].resolution = {kWidth, kHeight};
  return s;
}

// The Monte Carlo reference, once per optical setting in a process (the manifest compares two
// methods against the same reference). The key leaves out the mesh settings on purpose: the path
// tracer is unbiased on any tet mesh of the same geometry and homogeneous medium, so a row that
// only refines patches or tets is compared against the same reference.
struct Reference {
  BlockImage blocks;
  std::vector<double> y, std_error;  // per pixel, cd/m^2
  double seconds = 0;
  std::uint64_t paths = 0;
};

Reference reference_image(const Case& c, const ValidationScene& scene) {
  static std::mutex m;
  static std::map<std::tuple<std::string, double, double, double>, Reference> cache;
  const auto key = std::make_tuple(c.file.string(), c.medium.value, c.medium.albedo, c.medium.asymmetry);
  std::lock_guard<std::mutex> lock(m);
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  Case rc = c;
  rc.cameras[0].samples_per_pixel = kReferenceSpp;
  const projection::CameraModel cam(rc.cameras[0]);
  const montecarlo::PathTracer tracer(scene.walker, scene.medium, scene.lights,
                                      projection::reference_surfaces(scene.surfaces, scene.file.mesh, scene.lights));
  const std::int32_t tet = scene.walker.locate(rc.cameras[0].position);
  const auto img = projection::render_reference(cam, tracer, scene.bands, tet, {0, "frame 0"}, nullptr);
  const std::vector<double> y = img.image.luminance(scene.bands);
  Reference r{blocks_of(y, &img.luminance_std_error), y, img.luminance_std_error, img.seconds, img.stats.paths};
  cache.emplace(key, r);
  return r;
}

}  // namespace

Evaluation corridor_cross_method_image(const Case& case_in) {
  const Case c = small_view(case_in);
  if (c.solver.method != SolverMethod::Zone && c.solver.method != SolverMethod::Dom && c.solver.method != SolverMethod::Auto)
    throw Error(ErrorCategory::CaseFile, "corridor_cross_method_image compares solver.method = zone or dom", c.solver.where);
  const ValidationScene scene(c);

  // 1. The object-space solution of the method (collided field + direct parts, as stored).
  const auto t0 = std::chrono::steady_clock::now();
  const solver::SolutionFile sf = solver::solve_frames(c, scene.file, nullptr);
  const double solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // 2. The view projected from it (the time of one more viewpoint from a stored solution).
  projection::GatherScene gs = scene.gather_scene(true);
  gs.solution = &sf.solution;
  gs.solution_frame = 0;
  const projection::Gatherer gatherer(gs);
  Case gc = c;
  gc.cameras[0].samples_per_pixel = kGatherSpp;
  const projection::CameraModel cam(gc.cameras[0]);
  const std::int32_t tet = scene.walker.locate(c.cameras[0].position);
  projection::RenderOptions ro;
  const auto img = projection::render(cam, gatherer, tet, ro, nullptr);
  const std::vector<double> y_method = img.image.luminance(scene.bands);
  const BlockImage method = blocks_of(y_method, nullptr);

  // 3. The reference and the errors.
  const Reference ref = reference_image(c, scene);
  double mean = 0, d2 = 0, s2 = 0;
  const double n = double(ref.blocks.mean.size());
  for (std::size_t k = 0; k < ref.blocks.mean.size(); ++k) {
    mean += ref.blocks.mean[k] / n;
    d2 += (method.mean[k] - ref.blocks.mean[k]) * (method.mean[k] - ref.blocks.mean[k]) / n;
    s2 += ref.blocks.std_error[k] * ref.blocks.std_error[k] / n;
  }
  const double rmse = std::sqrt(d2) / mean, sigma = std::sqrt(s2) / mean;
  const double solver_error = std::sqrt(std::max(rmse * rmse - sigma * sigma, 0.0));
  // Per pixel (what a viewer sees): the reference's noise is 7x the block value, the solver's
  // error mostly a smooth bias. The Monte Carlo time to an image with the solver's per-pixel
  // error is t_MC sigma_px^2 / err_px^2; an error below half the reference's own noise is not
  // resolved, so the estimate is then a lower bound at sigma_px / 2.
  double d2_px = 0, s2_px = 0;
  const double n_px = double(ref.y.size());
  for (std::size_t i = 0; i < ref.y.size(); ++i) {
    d2_px += (y_method[i] - ref.y[i]) * (y_method[i] - ref.y[i]) / n_px;
    s2_px += ref.std_error[i] * ref.std_error[i] / n_px;
  }
  const double sigma_px = std::sqrt(s2_px) / mean;
  const double error_px = std::sqrt(std::max(d2_px / (mean * mean) - sigma_px * sigma_px, 0.0));
  const double err_for_time = std::max(error_px, 0.5 * sigma_px);
  const double mc_equal_seconds = ref.seconds * (sigma_px * sigma_px) / (err_for_time * err_for_time);

  Evaluation ev;
  ev.computed = method.mean;
  ev.reference = ref.blocks.mean;
  char note[400];
  std::snprintf(note, sizeof note,
                "%s, albedo %.2g, g %.2g: blocks rel. RMSE %.3g (MC noise %.2g, solver est. %.3g); per pixel solver "
                "est. %.3g, MC noise %.3g; solve %.1f s, projection %.2f s; MC %.1f s (%llu paths), MC to the "
                "solver's per-pixel error ~%.0f s = %.0fx the projection; %zu tets",
                to_string(c.solver.method), c.medium.albedo, c.medium.asymmetry, rmse, sigma, solver_error, error_px,
                sigma_px, solve_seconds, img.seconds, ref.seconds, static_cast<unsigned long long>(ref.paths),
                mc_equal_seconds, mc_equal_seconds / std::max(img.seconds, 1e-9), scene.file.mesh.num_tets());
  ev.note = note;
  return ev;
}

}  // namespace vst::validation
