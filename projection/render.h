#pragma once
// Rendering one camera for one frame: every pixel's samples through the Gatherer, in parallel
// over rows (OpenMP, dynamic schedule), each pixel from its own seeds, so the image is the same
// for any number of threads.
//
// Per pixel: value = mean over samples_per_pixel rays at correlated multi-jittered positions
// (camera.h, sampling.h). Each sample's radiance must be finite and non-negative, otherwise
// vst::Error(Numerical) names camera, pixel and frame (the first such pixel in row-major order).
//
// Sign coverage: for each tracked [[surface]] region, per pixel the number of samples whose
// ray ended on that region and the sum of the emitted luminance (unattenuated, surfaces.h) at
// those hits: signs.h finds the sign's footprint and its pictogram parts from them.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "projection/camera.h"
#include "projection/gather.h"
#include "projection/image.h"

namespace vst::projection {

struct RenderOptions {
  std::uint64_t frame_seed = 0;      // mixes into every pixel's seed (the frame index)
  std::string frame_label;           // for messages, e.g. "frame 0 (t = 0 s)"
  std::vector<int> tracked_regions;  // [[surface]] region indices to record coverage for
  // Set: every pixel uses this one sample pattern (a fixed CMJ pattern, the same sub-pixel
  // positions in every pixel and frame) instead of a pattern seeded per pixel and frame.
  std::optional<std::uint32_t> fixed_pattern;
};

struct RegionCoverage {
  int region = -1;
  std::vector<std::uint32_t> hits;        // per pixel (row-major): samples ending on the region
  std::vector<double> emitted_luminance;  // per pixel: sum over those samples, cd/m^2
};

struct RenderResult {
  BandImage image;
  std::vector<RegionCoverage> coverage;  // one per tracked region, in that order
  std::uint64_t rays = 0, tet_steps = 0;
  std::uint64_t rays_escaped = 0;  // samples whose walk did not end on a wall
  double seconds = 0;              // wall time
  int threads = 1;
};

// camera_tet: the tet containing the camera position (TetWalker::locate), >= 0.
RenderResult render(const CameraModel& camera, const Gatherer& gatherer, std::int32_t camera_tet,
                    const RenderOptions& options, ProgressSink* progress);

}  // namespace vst::projection
