#pragma once
// The solver stage tests' scene: a 2 m box, a point light, scattering smoke in three frames.
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "tests/solver/direct/scenes.h"

namespace vst::solver {

// A 2 m box with a point light and scattering smoke; `overrides` as -D gives them.
inline Case box_case(const std::vector<std::string>& overrides = {}) {
  const std::string text = R"(schema = 1
[[enclosure]]
min = [0.0, 0.0, 0.0]
max = [2.0, 2.0, 2.0]
material = "wall"
[[material]]
name = "wall"
reflectance = 0.6
[[light]]
type = "point"
position = [1.0, 1.0, 1.7]
intensity = 200.0
[medium]
type = "homogeneous"
value = 2e-5
albedo = 0.5
[solver]
zone_size = 1.0
rays_per_zone = 300
[[camera]]
name = "view"
position = [0.2, 1.0, 1.0]
look_at = [2.0, 1.0, 1.0]
)";
  return parse_case(text, "box.toml", overrides);
}

// The Kuhn box mesh of the same box with three medium frames, t = 0, 10, 20 s: smoke that
// thickens and sinks, so that every frame's solution differs.
inline mesh::MeshFile box_file(int cells = 3) {
  mesh::MeshFile f;
  f.mesh = direct::testing::box_mesh(glm::ivec3(cells), glm::dvec3(0), glm::dvec3(2));
  for (auto& p : f.mesh.patches) p.material = 0;
  f.material_names = {"wall"};
  f.medium_times = {0.0, 10.0, 20.0};
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<double> rho(f.mesh.num_tets());
    for (std::size_t t = 0; t < rho.size(); ++t) {
      double z = 0;
      for (int v = 0; v < 4; ++v) z += 0.25 * f.mesh.points[std::size_t(f.mesh.tets[t][std::size_t(v)])].z;
      rho[t] = 1e-5 * double(k + 1) * (0.2 + z / (2.0 - 0.5 * double(k)));
    }
    f.medium_frames.push_back(rho);
  }
  return f;
}

}  // namespace vst::solver
