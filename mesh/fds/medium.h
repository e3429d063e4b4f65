#pragma once
// FDS output -> the mesh stage's medium: one GridField per FDS mesh, cell-centred, in
// MediumSettings::Quantity units (soot density kg/m^3 or extinction 1/m), with the cells
// inside obstructions masked (GridField::solid = 1, value 0). docs/fds-import.md.
//
// Sources, per mesh, in the order Auto tries them:
//   1. a 3D cell-centred slice (SLCC) of the quantity: exact cell values (ghost index 0 dropped);
//   2. a 3D node-based slice (SLCF): each fluid cell gets the mean of its 8 corner nodes;
//   3. PLOT3D (.q) files with the quantity among their 5: the same node-to-cell mean;
//   4. soot density from SMOKE3D (.s3dd + .s3d.sz; soot density only): the same mean.
// The node-to-cell mean is NOT exact: FDS made each node the mean of its 8 cells, so the
// result is the cell field smoothed twice over (a 27-cell stencil). No corner node of a fluid
// cell is surrounded by solid only, so the ambient-value quirk (1.195 kg/m^3 in solid nodes)
// never enters a fluid cell. Prefer SLCC output (CELL_CENTERED=.TRUE.) for the medium.
#include <cstdint>
#include <vector>

#include "mesh/fds/quantity.h"
#include "mesh/fds/smv.h"
#include "mesh/fds/time_selection.h"
#include "mesh/field/grid_field.h"

namespace vst::mesh::fds {

enum class MediumSource { Auto, CellCentredSlice, NodeSlice, Plot3d, Smoke3dDensity };
const char* to_string(MediumSource s);

struct MediumRequest {
  MediumQuantity quantity = MediumQuantity::SootDensity;  // which FDS output to read
  MediumSource source = MediumSource::Auto;
  TimeSelection times;
  MediumConversion conversion;  // target quantity, K_m, C, S_max, cap policy
};

// What was read for one mesh, for the stage's report.
struct MediumImport {
  GridField field;
  int mesh = 0;
  MediumSource source = MediumSource::Auto;
  std::vector<std::string> files;
  std::size_t visibility_capped_values = 0;  // values (cells or nodes, all frames) at S_max, set by the cap policy
};

// One entry per FDS mesh, in mesh order. vst::Error(InputFile) when a mesh has no usable
// source (the message lists what the .smv has), a source does not cover its whole mesh, a
// file is damaged, or a requested time is missing; CaseFile for a bad request.
std::vector<MediumImport> import_fds_medium(const SmvCase& smv, const MediumRequest& request);

// Convenience: just the fields.
std::vector<GridField> load_fds_medium(const SmvCase& smv, const MediumRequest& request);

// 1 for each cell (i fastest) inside an obstruction of `mesh`: cells i1 <= i < i2 (0-based
// cells between nodes i1 and i2), same for j, k. Zero-thickness OBSTs (thin walls) block no cell.
std::vector<std::uint8_t> solid_cell_mask(const Mesh& mesh);

}  // namespace vst::mesh::fds
