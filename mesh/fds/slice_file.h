#pragma once
// FDS slice file (.sf), 2D planes and 3D volumes, node-based (&SLCF) or cell-centred
// (&SLCF CELL_CENTERED=.TRUE., listed as SLCC in the .smv). Layout (README "Slice file .sf",
// FDS User's Guide "Output File Formats", dump.f90 INITIALIZE_MESH_DUMPS / DUMP_SLCF):
//
// | record            | type            | meaning                                   |
// |-------------------|-----------------|-------------------------------------------|
// | 1                 | char[30]        | long label, e.g. "SOOT DENSITY"           |
// | 2                 | char[30]        | short label, e.g. "rho_C"                 |
// | 3                 | char[30]        | units, e.g. "kg/m3"                       |
// | 4                 | int32[6]        | i1 i2 j1 j2 k1 k2                         |
// | then per frame    | float32         | time, s                                   |
// |                   | float32[n]      | n=(i2-i1+1)(j2-j1+1)(k2-k1+1), i fastest  |
//
// Node-based: the indices are grid nodes. Cell-centred: the indices are cells, and along each
// axis with extent FDS lowered the first index by one, so array index 0 is the ghost cell
// outside the mesh and index i is FDS cell i (x(i-1)..x(i)). Where all cells around a node
// are solid, FDS writes the quantity's ambient value (1.195 kg/m^3 for soot density!):
// callers must mask obstructions (README).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vst::mesh::fds {

struct SliceFile {
  std::string path;
  std::string label, short_label, units;
  std::array<int, 6> ijk{};                 // i1 i2 j1 j2 k1 k2 as in the header
  std::vector<double> times;                // s, strictly increasing
  std::vector<std::vector<float>> frames;   // frames[f][(i-i1) + ni*((j-j1) + nj*(k-k1))]
  std::vector<std::int64_t> frame_offsets;  // byte offset of each frame's time record

  int ni() const { return ijk[1] - ijk[0] + 1; }
  int nj() const { return ijk[3] - ijk[2] + 1; }
  int nk() const { return ijk[5] - ijk[4] + 1; }
  std::size_t values_per_frame() const { return std::size_t(ni()) * nj() * nk(); }
  float at(std::size_t frame, int i, int j, int k) const {  // header indices, as in the .smv
    return frames[frame][std::size_t(i - ijk[0]) +
                         std::size_t(ni()) * (std::size_t(j - ijk[2]) + std::size_t(nj()) * std::size_t(k - ijk[4]))];
  }
};

// Reads the header only (labels, ijk): cheap, for matching .smv entries.
SliceFile read_slice_header(const std::string& path);

// Reads all frames. With `wanted_frames` non-empty, only those frame indices keep their data
// (the others are still checked record by record, but skipped without allocation).
// vst::Error(InputFile, file + byte offset) on a bad marker, a cut frame, a time that does not
// increase, or a NaN/Inf value.
SliceFile read_slice_file(const std::string& path, const std::vector<std::size_t>& wanted_frames = {});

}  // namespace vst::mesh::fds
