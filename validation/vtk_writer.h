#pragma once
// Legacy VTK (ASCII, "# vtk DataFile Version 3.0", UNSTRUCTURED_GRID) of the tet mesh or its
// boundary triangles with per-cell scalar fields: what ParaView, VisIt and meshio open without
// plugins (VTK User's Guide, "VTK File Formats", simple legacy formats).
//
// | file part      | content                                                          |
// |----------------|------------------------------------------------------------------|
// | POINTS         | mesh points, m (double)                                          |
// | CELLS          | tets (VTK_TETRA = 10) or boundary faces (VTK_TRIANGLE = 5)       |
// | CELL_DATA      | one SCALARS block per field (double, LOOKUP_TABLE default)       |
// Non-finite values are written as `missing` (the field's documented "no value" marker), since
// legacy readers do not all parse "nan".
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/tet_mesh.h"

namespace vst::validation::vtk {

struct CellField {
  std::string name;            // no blanks (VTK array names are tokens)
  std::vector<double> values;  // one per cell
  double missing = -1;         // written for NaN / Inf
};

// Tets as cells. vst::Error(Internal) when a field has the wrong size or a blank in its
// name, Io when the file cannot be written (atomic write: core/atomic_file.h).
void write_tets(const std::filesystem::path& file, const mesh::TetMesh& m, const std::vector<CellField>& fields,
                const std::string& title);
// Boundary faces as triangles (fields one value per boundary face).
void write_boundary(const std::filesystem::path& file, const mesh::TetMesh& m, const std::vector<CellField>& fields,
                    const std::string& title);

}  // namespace vst::validation::vtk
