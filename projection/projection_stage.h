#pragma once
// The projection stage: `vst project` / the last step of `vst run`. From mesh.h5 (and, where
// the solver ran, solution.h5) it renders every camera and measures every sensor for every
// medium frame, and writes:
//
// | file                                   | content                                        |
// |----------------------------------------|------------------------------------------------|
// | images/<camera>_f<NNNN>.exr            | linear band radiance (cd/m^2) + Y (image.h)    |
// | images/<camera>_f<NNNN>.png            | tone-mapped sRGB (tone_map.h)                  |
// | images/<camera>_f<NNNN>_false.png      | false-colour luminance, log scale bar (cd/m^2) |
// | sensors/<sensor>_f<NNNN>.csv           | direct illuminance per point (sensors.h)       |
// | sensors/<sensor>_f<NNNN>.png           | heat map, log scale bar (lx)                   |
// | lighting/points_f<NNNN>.csv, rules.csv | routes and areas: lux per point, rules         |
// | report/                                | the study report (study_report.h)              |
// | metrics.json                           | everything measured (docs/projection.md)       |
//
// NNNN is the index of the medium frame in mesh.h5 (its time is in metrics.json and in the
// EXR). [output] exr / png / false_colour switch the image files. All files are first written
// (each through write_atomically) into a hidden staging folder out_dir/.vst-projection.<pid>
// and moved into place only once every camera, sensor and frame has succeeded: a run that
// fails writes nothing (the staging folder is removed), one that succeeds replaces the files it
// names and leaves others alone. metrics.json and signs.csv / signs.svg describe this run only,
// unless ProjectionOptions::merge: then this run's records are merged into those the folder
// already holds (projection_metrics.h, record_merge.h): the records of the cameras and frames
// rendered now replace those of the same camera and frame, all others are kept (issue 16:
// `vst project --camera NAME` or `--view` adds views to an earlier projection). A malformed
// earlier file is an error naming it before anything is rendered, and is left as it is.
//
// Without a solution (nullptr or empty) the images hold direct light only: emission, single
// scattering of direct light and diffusely reflected direct light (gather.h).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "core/progress.h"
#include "projection/signs.h"
#include "solver/direct/direct_light.h"
#include "solver/solution.h"

namespace vst::projection {

struct ProjectionOptions {
  direct::DirectSettings direct;  // seed is replaced by [solver] seed
  SignCriteria criteria;
  bool sensors = true;  // measure [[sensor]]s (the CLI turns this off with --camera)
  bool merge = false;   // merge into the folder's metrics.json and signs.csv (see above)
};

struct ProjectionReport {
  std::vector<std::filesystem::path> files;  // final paths written
  std::vector<std::string> notes;            // what was left out and why
  std::vector<std::string> lighting;         // the emergency-lighting rules of record (rules_summary)
  std::uint64_t rays = 0, tet_steps = 0;
  double render_seconds = 0, total_seconds = 0;
  std::size_t images = 0, sensors = 0, signs = 0;
};

// cameras: only the cameras of these names, in the case's order, and no sensors (vst::Error
// Usage naming one the case lacks); empty: every camera and sensor.
// frame_filter: only the stored frame nearest this time (s).
ProjectionReport run_projection_stage(const Case& c, const mesh::MeshFile& mesh_file, const solver::Solution* solution,
                                      const std::filesystem::path& out_dir, ProgressSink* progress,
                                      const std::vector<std::string>& cameras = {},
                                      const std::optional<double>& frame_filter = std::nullopt,
                                      const ProjectionOptions& options = {});

}  // namespace vst::projection
