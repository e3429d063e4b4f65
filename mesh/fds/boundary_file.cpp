#include "mesh/fds/boundary_file.h"

#include <cstdlib>

#include "core/error.h"
#include "mesh/fds/fortran_file.h"

namespace vst::mesh::fds {

BoundaryFile read_boundary_file(const std::string& path, bool cell_centred) {
  if (cell_centred)
    throw Error(ErrorCategory::NotImplemented,
                "cell-centred boundary files (BNDC) are not supported; their layout could not be checked against FDS "
                "6.10.1 output. Use node-based &BNDF (the default) output",
                {path});
  FortranFile f(path);
  BoundaryFile b;
  b.path = path;
  b.label = f.read_string(30, "boundary long label");
  b.short_label = f.read_string(30, "boundary short label");
  b.units = f.read_string(30, "boundary units");
  const std::int64_t at_count = f.position();
  const int npatch = f.read_ints(1, "boundary patch count")[0];
  // Each patch costs a 44-byte header record; bound the count by the file before reserving.
  if (npatch < 0 || double(npatch) * 44 > double(f.size() - f.position()))
    f.fail("boundary patch count " + std::to_string(npatch) + " does not fit in the file", at_count);
  std::size_t frame_values = 0;
  for (int p = 0; p < npatch; ++p) {
    const std::int64_t at = f.position();
    const auto v = f.read_ints(9, "boundary patch record (i1 i2 j1 j2 k1 k2 ior obst mesh)");
    BoundaryPatch patch;
    for (int a = 0; a < 6; ++a) patch.ijk[a] = v[a];
    patch.ior = v[6];
    patch.obst_index = v[7];
    patch.mesh = v[8];
    for (int a = 0; a < 3; ++a)
      if (patch.ijk[2 * a] < 0 || patch.ijk[2 * a + 1] < patch.ijk[2 * a] || patch.ijk[2 * a + 1] > (1 << 24))
        f.fail("boundary patch " + std::to_string(p + 1) + " has an empty or negative index range", at);
    if (patch.ior == 0 || std::abs(patch.ior) > 3 || patch.obst_index < 0 || patch.mesh < 1)
      f.fail("boundary patch " + std::to_string(p + 1) + " has ior " + std::to_string(patch.ior) + ", obst " +
                 std::to_string(patch.obst_index) + ", mesh " + std::to_string(patch.mesh) +
                 " (expected ior ±1..±3, obst >= 0, mesh >= 1)",
             at);
    const int axis = std::abs(patch.ior) - 1;
    if (patch.ijk[2 * axis] != patch.ijk[2 * axis + 1])
      f.fail("boundary patch " + std::to_string(p + 1) + " is not flat along its normal axis", at);
    frame_values += patch.num_values();
    if (double(frame_values) * 4 > double(f.size())) f.fail("boundary patches need more bytes than the file has", at);
    b.patches.push_back(patch);
  }
  while (!f.at_end()) {
    const std::int64_t at = f.position();
    const double t = f.read_floats(1, "boundary time record")[0];
    if (!b.times.empty() && !(t > b.times.back()))
      f.fail(
          "boundary time " + std::to_string(t) + " s does not increase (previous " + std::to_string(b.times.back()) + " s)",
          at);
    std::vector<std::vector<float>> frame;
    frame.reserve(b.patches.size());
    for (const auto& patch : b.patches) frame.push_back(f.read_floats(patch.num_values(), "boundary patch data record"));
    b.frames.push_back(std::move(frame));
    b.times.push_back(t);
  }
  if (b.times.empty()) f.fail("boundary file has a header but no frames", f.position());
  return b;
}

}  // namespace vst::mesh::fds
