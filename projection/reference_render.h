#pragma once
// The Monte Carlo reference of the projection: one camera rendered with the unbiased path
// tracer (solver/montecarlo/path_tracer.h) instead of the Gatherer, with a standard error per
// pixel, and sensors' illuminance (direct + indirect) with standard errors. The yardstick for
// images made from a zone / DOM solution.
//
// | input / output         | unit                   | meaning                                        |
// |------------------------|------------------------|------------------------------------------------|
// | samples_per_pixel      | -                      | the camera's: paths per pixel, each at an      |
// |                        |                        | independent uniform position in the pixel      |
// |                        |                        | (i.i.d., so the standard error is exact; not   |
// |                        |                        | the Gatherer's stratified pattern)             |
// | image                  | cd/m^2 (grey W/m^2/sr) | per pixel and band: mean radiance over the     |
// |                        |                        | pixel (the box filter of camera.h)             |
// | std_error              | same                   | per pixel and band: s / sqrt(spp)              |
// | luminance_std_error    | cd/m^2                 | per pixel: of Y (bands correlated per path)    |
// | sensor illuminance     | lx (grey W/m^2)        | E on the sensor normal's side: total (direct + |
// |                        |                        | indirect) unless the tracer is collided_only   |
//
// Surfaces follow the projection's rules (surfaces.h) in the solver's split
// (solver/stage/frame_problem.h): reflectance rho and openings (L_open) per patch, emission
// (textures through SurfaceShading::emitted) for every patch that is not an area light; an
// area light's patches get their radiance from the light itself (grey mode adds the thermal
// emission, as the frame problem's exitance does).
// Seeds: pixel (x, y) sample s uses the camera's pixel_pattern(x, y, frame_seed) mixed with s,
// so the image is the same for any thread count; a non-finite or negative sample is
// vst::Error(Numerical) naming camera, pixel and frame.
#include <cstdint>
#include <string>
#include <vector>

#include "core/case.h"
#include "core/progress.h"
#include "projection/camera.h"
#include "projection/image.h"
#include "projection/sensors.h"
#include "projection/surfaces.h"
#include "solver/direct/scene_lights.h"
#include "solver/montecarlo/path_tracer.h"
#include "solver/optics/bands.h"

namespace vst::projection {

// The path tracer's wall table from the projection's surface shading (kept alive by the
// callback: `shading` must outlive the returned properties).
montecarlo::SurfaceProperties reference_surfaces(const SurfaceShading& shading, const mesh::TetMesh& mesh,
                                                 const direct::SceneLights& lights);

struct ReferenceOptions {
  std::uint64_t frame_seed = 0;  // mixes into every pixel's seed (the frame index)
  std::string frame_label;       // for messages, e.g. "frame 0 (t = 0 s)"
};

struct ReferenceImage {
  BandImage image, std_error;
  std::vector<double> luminance_std_error;  // per pixel, row-major
  montecarlo::PathStats stats;
  double seconds = 0;
  int threads = 1;
  double paths_per_second() const { return seconds > 0 ? double(stats.paths) / seconds : 0.0; }
};

// camera_tet: the tet containing the camera position (TetWalker::locate), >= 0.
ReferenceImage render_reference(const CameraModel& camera, const montecarlo::PathTracer& tracer,
                                const optics::BandSet& bands, std::int32_t camera_tet, const ReferenceOptions& options,
                                ProgressSink* progress);

struct ReferenceSensor {
  SensorGrid grid;
  std::vector<double> illuminance, std_error;  // lx per point (NaN outside the fluid)
  SensorStats stats;                           // of the means (sensors.h)
  montecarlo::PathStats paths;
  double seconds = 0;
};

// samples paths per point; point i uses seed mix(seed, i).
ReferenceSensor measure_sensor_reference(const Sensor& sensor, const montecarlo::PathTracer& tracer,
                                         const optics::BandSet& bands, int samples, std::uint64_t seed);

}  // namespace vst::projection
