#pragma once
// The tetrahedral fluid domain: what the mesh stage produces and every later stage reads.
//
// Conventions (every producer and consumer relies on them):
// - tets[t] = {a,b,c,d} is positively oriented: dot(b-a, cross(c-a, d-a)) > 0.
// - Face i of tet t is the face opposite its vertex i; its vertices are tet_face(t, i), ordered
//   so that the face normal (right-hand rule) points OUT of tet t.
// - neighbors[t][i] >= 0 is the tet across face i; neighbors[t][i] < 0 encodes the boundary
//   face index b = -1 - neighbors[t][i].
// - boundary_faces[b] are oriented with their normal pointing out of the fluid (into walls).
// - Every boundary face belongs to exactly one patch (boundary_face_patch[b]).
// Units: metres, m^2, m^3.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vst::mesh {

// A surface zone: part of the boundary with one material, about the target patch size.
struct Patch {
  int material = -1;       // index into the case's material list
  int region = -1;         // index of the case's [[surface]] region it lies in, or -1
  int surface = -1;        // the connected planar group it was cut from
  double area = 0;         // m^2, exact sum of its boundary triangles
  glm::dvec3 normal{0};    // area-weighted unit normal, pointing out of the fluid
  glm::dvec3 centroid{0};  // area-weighted centroid, m
};

struct TetMesh {
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::int32_t, 4>> tets;
  std::vector<std::array<std::int32_t, 4>> neighbors;
  std::vector<std::array<std::int32_t, 3>> boundary_faces;
  std::vector<std::int32_t> boundary_face_tet;    // owning tet of each boundary face
  std::vector<std::int32_t> boundary_face_patch;  // patch of each boundary face
  std::vector<Patch> patches;

  std::size_t num_tets() const { return tets.size(); }
  std::array<std::int32_t, 3> tet_face(std::size_t t, int i) const;
  double tet_volume(std::size_t t) const;
  glm::dvec3 tet_centroid(std::size_t t) const;
  double boundary_face_area(std::size_t b) const;
  glm::dvec3 boundary_face_normal(std::size_t b) const;  // unit, out of the fluid
};

// Quality and size figures reported in the log and stored in mesh.h5.
struct MeshStatistics {
  std::size_t num_points = 0, num_tets = 0, num_boundary_faces = 0, num_patches = 0;
  double fluid_volume_exact = 0;   // m^3, from the exact boundary surface
  double tet_volume_sum = 0;       // m^3
  double volume_rel_error = 0;     // |sum - exact| / exact
  double boundary_area_exact = 0;  // m^2
  double boundary_area_sum = 0;    // m^2
  double area_rel_error = 0;
  double min_dihedral_deg = 0, max_dihedral_deg = 0;
  double max_radius_edge_ratio = 0;
  double min_tet_volume = 0, max_tet_volume = 0;
  double seconds_geometry = 0, seconds_tetgen = 0, seconds_medium = 0, seconds_total = 0;
};

// Dihedral angles (degrees) of one tet, min and max over its six edges.
std::array<double, 2> dihedral_range_deg(const TetMesh& m, std::size_t t);

// Recomputes the checkable statistics (counts, volume/area sums, angle ranges) from the mesh.
// fluid_volume_exact / boundary_area_exact and timings are left for the caller to fill.
void fill_mesh_statistics(const TetMesh& m, MeshStatistics& s);

// Fills neighbors, boundary_faces and boundary_face_tet from points and tets (face hashing).
// Reorients negatively oriented tets first. Throws vst::Error(Geometry) if a face is shared by
// more than two tets. boundary_face_patch is resized (filled with -1) for the caller.
void build_connectivity(TetMesh& m);

// Renumbers tets along a Morton (Z-order) curve of their centroids, and points in the order the
// sorted tets first use them, so that tets and vertices close in space are close in memory
// (a ray walk touches neighbours: fewer cache misses, and per-tet and per-vertex fields follow
// the same order). A mesh with connectivity gets it rebuilt, each boundary face keeping its
// patch. Deterministic: ties in the code keep the old order. Returns each old point's new index.
std::vector<std::int32_t> order_for_locality(TetMesh& m);

// Checks the invariants above; throws vst::Error(Internal) naming the first one broken.
void validate_topology(const TetMesh& m);

}  // namespace vst::mesh
