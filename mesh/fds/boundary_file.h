#pragma once
// FDS boundary file (.bf, &BNDF): per-patch wall data such as WALL TEMPERATURE (degC),
// INCIDENT HEAT FLUX and RADIATIVE HEAT FLUX (kW/m^2). README "corridor_100kw_rad" (boundary
// file layout); FDS User's Guide "Output File Formats"; dump.f90 DUMP_BNDF.
//
// | record            | type           | meaning                                            |
// |-------------------|----------------|----------------------------------------------------|
// | 1, 2, 3           | char[30]       | long label, short label, units                     |
// | 4                 | int32          | npatch                                             |
// | npatch records    | int32[9]       | i1 i2 j1 j2 k1 k2 ior obst_index mesh              |
// | then per frame    | float32        | time, s                                            |
// |   npatch records  | float32[n_p]   | n_p = (i2-i1+1)(j2-j1+1)(k2-k1+1), i fastest       |
//
// Patch indices are grid nodes; one of the three ranges is flat (the wall plane). ior = ±1,
// ±2, ±3 is the outward normal axis of the face (sign: pointing into the gas), obst_index 0
// is the mesh's exterior wall, otherwise the 1-based OBST of that mesh. The values sit at
// the patch's nodes (Smokeview draws them node-based).
// Cell-centred boundary files (BNDC in the .smv) are not read: no FDS 6.10.1 sample was at
// hand to check their data layout, so read_boundary_file refuses them (NotImplemented).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vst::mesh::fds {

struct BoundaryPatch {
  std::array<int, 6> ijk{};  // node index ranges i1 i2 j1 j2 k1 k2
  int ior = 0;               // outward normal axis, ±1..±3
  int obst_index = 0;        // 0 = exterior wall, else 1-based OBST of the mesh
  int mesh = 0;              // 1-based mesh number
  std::size_t num_values() const {
    return std::size_t(ijk[1] - ijk[0] + 1) * std::size_t(ijk[3] - ijk[2] + 1) * std::size_t(ijk[5] - ijk[4] + 1);
  }
};

struct BoundaryFile {
  std::string path;
  std::string label, short_label, units;
  std::vector<BoundaryPatch> patches;
  std::vector<double> times;  // s, strictly increasing
  // frames[f][p][n]: frame f, patch p, value n of that patch (i fastest)
  std::vector<std::vector<std::vector<float>>> frames;
};

// vst::Error(InputFile, file + byte offset) on a bad marker, a cut frame, a patch record that
// makes no sense, a time that does not increase, or NaN. cell_centred = true (a BNDC entry)
// throws NotImplemented.
BoundaryFile read_boundary_file(const std::string& path, bool cell_centred = false);

}  // namespace vst::mesh::fds
