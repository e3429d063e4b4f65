#pragma once
// The TetGen call of tetrahedralise() (tetgen_run.cpp): the one place that speaks TetGen's
// library API. Internal to mesh/geometry; it names no TetGen type, so tetrahedralise.cpp's
// bookkeeping builds without tetgen.h.
#include <vector>

#include "core/case.h"
#include "mesh/geometry/boundary.h"
#include "mesh/geometry/tetrahedralise.h"

namespace vst::mesh {

// What tetrahedralise() needs of TetGen's output, in a form that crosses a process boundary.
struct TetgenResult {
  std::vector<double> points;     // xyz
  std::vector<int> tets;          // 4 per tet
  std::vector<int> faces;         // 3 per boundary face (faces on the PLC)
  std::vector<int> face_markers;  // the facet marker of each face
};

// Tetrahedralises the PLC of the boundary, one facet per triangle with facet_marker[f], with
// the quality and volume bounds of s and the medium test `refine` (may be empty), in a child
// process under a time limit (call_isolated()). Throws vst::Error(Geometry) naming s.where's
// file when TetGen fails, crashes or runs out of time; rethrows what `refine` threw.
TetgenResult run_tetgen(const BoundarySurface& boundary, const std::vector<int>& facet_marker, const MeshSettings& s,
                        const RefineTest& refine);

}  // namespace vst::mesh
