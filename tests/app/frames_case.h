#pragma once
// A small case with several medium frames for the tests of frames one at a time (issue 19):
// a 2 x 1 x 1 m box with a point light, a tiny camera and a grid medium whose smoke thickens
// and sinks over `times`, so that every frame's solution differs. Written into `dir` as
// case.toml and smoke.h5.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mesh/io/grid_file.h"

namespace vst::testing {

inline std::filesystem::path write_frames_case(const std::filesystem::path& dir, const std::vector<double>& times,
                                               double max_tet_volume = 0.01) {
  mesh::GridField g;
  for (int i = 0; i <= 4; ++i) g.x.push_back(0.5 * i);
  for (int j = 0; j <= 2; ++j) g.y.push_back(0.5 * j);
  for (int k = 0; k <= 4; ++k) g.z.push_back(0.25 * k);
  g.times = times;
  for (std::size_t t = 0; t < times.size(); ++t) {
    std::vector<double> v(g.num_cells());
    for (int k = 0; k < g.nz(); ++k)
      for (int j = 0; j < g.ny(); ++j)
        for (int i = 0; i < g.nx(); ++i)
          v[g.index(i, j, k)] = 2e-5 * double(t + 1) * (0.3 + 0.2 * i) * (k + 1 >= g.nz() - int(t) ? 1.0 : 0.2);
    g.frames.push_back(v);
  }
  mesh::write_grid_file(dir / "smoke.h5", g);
  std::ofstream(dir / "case.toml") << R"(schema = 1
[mesh]
patch_size = 0.5
max_tet_volume = )" << max_tet_volume << R"(
[[enclosure]]
min = [0, 0, 0]
max = [2, 1, 1]
[medium]
type = "grid"
file = "smoke.h5"
albedo = 0.5
[[light]]
type = "point"
position = [1.5, 0.5, 0.9]
intensity = 100
[solver]
zone_size = 0.5
rays_per_zone = 500
[[camera]]
name = "view"
position = [0.2, 0.5, 0.5]
look_at = [2, 0.5, 0.5]
resolution = [16, 12]
samples_per_pixel = 1
)";
  return dir / "case.toml";
}

}  // namespace vst::testing
