#include "mesh/fds/plot3d_file.h"

#include "mesh/fds/fortran_file.h"

namespace vst::mesh::fds {
namespace {

// Reads and checks the nx ny nz record; bounds the node count by the file size so that the
// data record that follows cannot ask for more memory than the file has.
std::array<int, 3> read_dimensions(FortranFile& f, double bytes_per_node) {
  const auto d = f.read_ints(3, "PLOT3D dimension record (nx ny nz)");
  for (int v : d)
    if (v < 2) f.fail("PLOT3D dimension " + std::to_string(v) + " is below 2 nodes", 4);
  if (double(d[0]) * d[1] * d[2] * bytes_per_node > double(f.size()))
    f.fail("PLOT3D dimensions " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]) +
               " need more bytes than the file has",
           4);
  return {d[0], d[1], d[2]};
}

}  // namespace

Plot3dSolution read_plot3d_solution(const std::string& path) {
  FortranFile f(path);
  Plot3dSolution s;
  s.path = path;
  s.nodes = read_dimensions(f, 4.0 * kPlot3dQuantities);
  f.read_floats(4, "PLOT3D reference record (4 floats)");
  const std::size_t n = s.num_nodes();
  const auto all = f.read_floats(n * kPlot3dQuantities, "PLOT3D solution record");
  for (int q = 0; q < kPlot3dQuantities; ++q)
    s.q[q].assign(all.begin() + std::ptrdiff_t(q * n), all.begin() + std::ptrdiff_t((q + 1) * n));
  if (!f.at_end()) f.fail("data after the PLOT3D solution record", f.position());
  return s;
}

Plot3dGrid read_plot3d_grid(const std::string& path) {
  FortranFile f(path);
  Plot3dGrid g;
  g.path = path;
  g.nodes = read_dimensions(f, 16.0);
  const std::size_t n = g.num_nodes();
  const Record r = f.read_exact(16 * n, "PLOT3D grid record (X, Y, Z, IBLANK)");
  auto floats = [&](std::size_t block, std::vector<float>& out) {
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = 4 * (block * n + i);
      out[i] = le_float32(r.bytes.data() + at);
      if (!(out[i] == out[i]) || out[i] - out[i] != 0.0f)
        f.fail("non-finite PLOT3D grid coordinate", r.payload_offset() + std::int64_t(at));
    }
  };
  floats(0, g.x);
  floats(1, g.y);
  floats(2, g.z);
  g.iblank.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t at = 4 * (3 * n + i);
    g.iblank[i] = le_int32(r.bytes.data() + at);
    if (g.iblank[i] != 0 && g.iblank[i] != 1)
      f.fail("PLOT3D IBLANK is neither 0 nor 1", r.payload_offset() + std::int64_t(at));
  }
  if (!f.at_end()) f.fail("data after the PLOT3D grid record", f.position());
  return g;
}

}  // namespace vst::mesh::fds
