#pragma once
// FDS PLOT3D output: the solution file .q (one time per file) and the grid file .xyz.
// README "PLOT3D .q and .xyz"; dump.f90 (the .xyz write in INITIALIZE_MESH_DUMPS, the .q
// write in DUMP_SLCF); FDS User's Guide "Output File Formats".
//
// .q:
// | record | type                | meaning                                             |
// |--------|---------------------|-----------------------------------------------------|
// | 1      | int32[3]            | nx ny nz (= IBAR+1, JBAR+1, KBAR+1 nodes)           |
// | 2      | float32[4]          | 0 0 0 0 (PLOT3D's Mach, alpha, Re, time; unused)    |
// | 3      | float32[5 nx ny nz] | q[n][k][j][i], i fastest, quantity n outermost      |
// .xyz:
// | 1      | int32[3]            | nx ny nz                                            |
// | 2      | float32 X,Y,Z [nx ny nz each] then int32 IBLANK[nx ny nz], ONE record      |
//
// Values are node averages like node-based slices (with the same ambient-value quirk in
// nodes surrounded by solid). IBLANK = 0 where all 8 cells around a node are solid. The
// five quantities are FDS's PLOT3D_QUANTITY, labelled in the .smv PL3D entry; the time is
// in the file name (CHID_M_10p01.q), not in the file.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vst::mesh::fds {

inline constexpr int kPlot3dQuantities = 5;

struct Plot3dSolution {
  std::string path;
  std::array<int, 3> nodes{};
  std::array<std::vector<float>, kPlot3dQuantities> q;  // q[n][i + nx*(j + ny*k)]
  std::size_t num_nodes() const { return std::size_t(nodes[0]) * nodes[1] * nodes[2]; }
};

struct Plot3dGrid {
  std::string path;
  std::array<int, 3> nodes{};
  std::vector<float> x, y, z;        // m, per node
  std::vector<std::int32_t> iblank;  // 1 = node touches a fluid cell, 0 = all 8 cells solid
  std::size_t num_nodes() const { return std::size_t(nodes[0]) * nodes[1] * nodes[2]; }
};

Plot3dSolution read_plot3d_solution(const std::string& path);
Plot3dGrid read_plot3d_grid(const std::string& path);

}  // namespace vst::mesh::fds
