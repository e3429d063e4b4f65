// libFuzzer target: OBJ / PLY / STL / OFF import (OpenMesh behind mesh/geometry). The first
// byte picks the format (the readers choose by extension), the rest is the file.
#include <array>
#include <vector>

#include "mesh/geometry/boundary.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".stl", ".off"};
  vst::GeometryFile g;
  g.name = "fuzz";
  g.file = vst::fuzz::as_file(data + 1, size - 1, kExtensions[data[0] % 4]);
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::int32_t, 3>> triangles;
  return vst::fuzz::expect_vst_errors_only([&] { vst::mesh::read_triangle_mesh(g, points, triangles); });
}
