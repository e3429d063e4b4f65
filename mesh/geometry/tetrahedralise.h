#pragma once
// TetGen adapter and surface patches. TetGen types stay in the .cpp.
#include <functional>

#include <glm/vec3.hpp>

#include "core/case.h"
#include "mesh/geometry/light_grading.h"
#include "mesh/geometry/boundary.h"
#include "mesh/tet_mesh.h"

namespace vst::mesh {

// Decides whether a tet (four corners) must be refined for the medium: optical thickness
// (nominal extinction × size) too large, or the extinction changing too fast across it.
using RefineTest = std::function<bool(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&)>;

// Tetrahedralises the closed boundary with TetGen (quality bound, maximum volume, optional
// medium refinement), removes the tets of cavities (the inside of a floating obstruction),
// builds neighbours and boundary faces, and maps each boundary face to the boundary
// triangle's material/region/surface. The result is complete on its own: it has one patch
// per boundary surface (patches[s].surface == s), which build_patches() then cuts to size.
// The medium test is asked only about tets whose edges are all longer than s.min_edge; a
// vst::Error it throws is rethrown after TetGen returns (another exception as
// vst::Error(Internal) with its message). TetGen runs in a forked child process
// (call_isolated()), so that its aborting assertions cannot kill vst. Throws
// vst::Error(CaseFile) for bad settings, vst::Error(Geometry) naming s.where's file when
// TetGen fails or crashes, or when the tets do not fill the exact volume to 1e-9 relative.
TetMesh tetrahedralise(const BoundarySurface& boundary, const MeshSettings& s, const RefineTest& refine = {});

// Groups the boundary faces of each planar surface into patches of about patch_size
// (c.mesh.patch_size), replacing mesh.patches and mesh.boundary_face_patch; each patch lies in
// one surface, so regions (signs, openings, luminaire faces) and every material (emitting,
// textured) get patches of their own. Near the lights of `grading` cells are split further
// (light_grading.h). Idempotent; ends with validate_topology(mesh).
void build_patches(TetMesh& mesh, const BoundarySurface& boundary, const Case& c, const LightGrading& grading = {});

}  // namespace vst::mesh
