// tetrahedralise() as its steps: facet markers for the boundary triangles, the TetGen call
// (tetgen_run.cpp), then from TetGen's tets the fluid ones, their TetMesh with connectivity,
// the boundary faces' surfaces, and the volume check.
#include "mesh/geometry/tetrahedralise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/geometry/tetgen_run.h"

namespace vst::mesh {
namespace {

// Relative tolerance of the volume check: the boundary is made of planar pieces, so the
// tetrahedra fill the exact volume up to round-off of their coordinates.
constexpr double kVolumeTolerance = 1e-9;

// --- Face bookkeeping --------------------------------------------------------------------

struct FaceKey {
  std::int32_t a, b, c;  // sorted vertex indices
  bool operator==(const FaceKey&) const = default;
};
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::uint64_t h = std::uint64_t(std::uint32_t(k.a)) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(std::uint32_t(k.b)) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= std::uint64_t(std::uint32_t(k.c)) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return std::size_t(h);
  }
};
FaceKey key_of(std::int32_t a, std::int32_t b, std::int32_t c) {
  std::int32_t v[3] = {a, b, c};
  std::sort(v, v + 3);
  return {v[0], v[1], v[2]};
}
// Face -> boundary triangle.
using FaceMap = std::unordered_map<FaceKey, std::int32_t, FaceKeyHash>;

// Vertices of face i of tet {v0..v3}: the three other than vertex i.
FaceKey tet_face_key(const int* v, int i) { return key_of(v[(i + 1) % 4], v[(i + 2) % 4], v[(i + 3) % 4]); }

void check_settings(const MeshSettings& s) {
  auto bad = [&](const std::string& what) { throw Error(ErrorCategory::CaseFile, "mesh." + what, s.where); };
  if (!(s.max_tet_volume > 0)) bad("max_tet_volume must be positive");
  // TetGen's Delaunay refinement terminates for radius-edge bounds above 1 (in practice;
  // its guarantee is for 2), and it rejects dihedral bounds beyond ~70 degrees.
  if (!(s.radius_edge_ratio >= 1.0)) bad("radius_edge_ratio must be at least 1");
  if (!(s.min_dihedral >= 0 && s.min_dihedral < 70)) bad("min_dihedral must lie in [0, 70) degrees");
  if (!(s.min_edge >= 0)) bad("min_edge must not be negative");
}

// Step 1: one facet per boundary triangle, and its marker (TetGen writes 0 for faces on no
// facet): a triangle of an axis-aligned surface gets num_surfaces + 1 + its index, one of a
// slanted surface that surface + 1. TetGen merges adjacent facets of one marker that meet at
// more than facet_ang_tol (179.9 deg) and re-triangulates them. On an axis plane every
// vertex is exactly in the plane and the remeshed triangles stay as they are; on a slanted
// plane the remesher's vertices lie ~1e-17 m off it, and as separate facets those near-flat
// pairs sent TetGen 1.5.0's refinement into an endless loop or a failed assertion (a 64-gon
// column: > 10 min as separate facets, 0.6 s merged). Different surfaces (material, region
// and sign borders) never share a marker, so their borders stay.
struct FacetMarkers {
  std::int32_t num_surfaces = 0;
  std::vector<std::int32_t> representative;  // per surface: its largest triangle
  std::vector<int> marker;                   // per boundary triangle
};

FacetMarkers facet_markers(const BoundarySurface& boundary) {
  const std::size_t num_triangles = boundary.triangles.size();
  FacetMarkers m;
  m.num_surfaces = 1 + *std::max_element(boundary.triangle_surface.begin(), boundary.triangle_surface.end());
  m.representative.assign(std::size_t(m.num_surfaces), -1);
  std::vector<double> largest(std::size_t(m.num_surfaces), -1.0);
  for (std::size_t f = 0; f < num_triangles; ++f) {
    const auto& t = boundary.triangles[f];
    const double a = glm::length(
        glm::cross(boundary.points[t[1]] - boundary.points[t[0]], boundary.points[t[2]] - boundary.points[t[0]]));
    const auto surface = std::size_t(boundary.triangle_surface[f]);
    if (a > largest[surface]) {
      largest[surface] = a;
      m.representative[surface] = std::int32_t(f);
    }
  }
  // Axis-aligned: one coordinate shared exactly by every vertex of the surface.
  std::vector<std::array<char, 3>> on_axis_plane(std::size_t(m.num_surfaces), {1, 1, 1});
  for (std::size_t f = 0; f < num_triangles; ++f) {
    const auto surface = std::size_t(boundary.triangle_surface[f]);
    const glm::dvec3& p0 = boundary.points[boundary.triangles[std::size_t(m.representative[surface])][0]];
    for (const std::int32_t v : boundary.triangles[f])
      for (int a = 0; a < 3; ++a) on_axis_plane[surface][std::size_t(a)] &= boundary.points[std::size_t(v)][a] == p0[a];
  }
  m.marker.resize(num_triangles);
  for (std::size_t f = 0; f < num_triangles; ++f) {
    const auto& axis = on_axis_plane[std::size_t(boundary.triangle_surface[f])];
    m.marker[f] = axis[0] || axis[1] || axis[2] ? m.num_surfaces + 1 + int(f) : boundary.triangle_surface[f] + 1;
  }
  return m;
}

// Step 3a: TetGen's faces on the PLC, each to its boundary triangle, or for a merged slanted
// surface to that surface's representative triangle (the plane, material, region and surface
// are the surface's).
FaceMap plc_faces(const TetgenResult& out, const FacetMarkers& m, std::size_t num_triangles) {
  FaceMap triangle_of_face;
  triangle_of_face.reserve(out.face_markers.size());
  for (std::size_t f = 0; f < out.face_markers.size(); ++f) {
    const int* v = out.faces.data() + 3 * f;
    const long marker = out.face_markers[f];
    if (marker >= 1 && marker <= m.num_surfaces)
      triangle_of_face[key_of(v[0], v[1], v[2])] = m.representative[std::size_t(marker - 1)];
    else if (marker > m.num_surfaces && std::size_t(marker - m.num_surfaces - 1) < num_triangles)
      triangle_of_face[key_of(v[0], v[1], v[2])] = std::int32_t(marker - m.num_surfaces - 1);
  }
  return triangle_of_face;
}

// Step 3b: the connected sets of tets through the faces not on the PLC (union-find).
class Components {
public:
  Components(const TetgenResult& out, const FaceMap& on_plc) : parent_(out.tets.size() / 4) {
    const int num_tets = int(parent_.size());
    std::iota(parent_.begin(), parent_.end(), 0);
    FaceMap first_tet;
    first_tet.reserve(std::size_t(num_tets) * 2);
    for (int t = 0; t < num_tets; ++t)
      for (int i = 0; i < 4; ++i) {
        const FaceKey k = tet_face_key(out.tets.data() + 4 * t, i);
        if (on_plc.count(k)) continue;
        const auto [it, created] = first_tet.try_emplace(k, t);
        if (!created) parent_[find(t)] = find(it->second);
      }
  }
  std::int32_t find(std::int32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }

private:
  std::vector<std::int32_t> parent_;
};

glm::dvec3 tet_point(const TetgenResult& out, int v) {
  const double* p = out.points.data() + 3 * v;
  return {p[0], p[1], p[2]};
}

// Step 4: the components on the fluid side of the boundary. The boundary triangles point out
// of the fluid, so a tet resting on one with its fourth vertex behind the triangle's plane is
// fluid; one in front of it fills a cavity (the inside of an obstruction that floats in the
// room, which TetGen meshes as a region of its own).
std::vector<bool> fluid_tets(const TetgenResult& out, const FaceMap& triangle_of_face, Components& components,
                             const BoundarySurface& boundary, const MeshSettings& s) {
  const int num_tets = int(out.tets.size() / 4);
  const int* tet_vertices = out.tets.data();
  std::vector<int> fluid_votes(num_tets, 0), solid_votes(num_tets, 0);
  for (int t = 0; t < num_tets; ++t)
    for (int i = 0; i < 4; ++i) {
      const auto it = triangle_of_face.find(tet_face_key(tet_vertices + 4 * t, i));
      if (it == triangle_of_face.end()) continue;
      const auto& tri = boundary.triangles[it->second];
      const glm::dvec3 a = boundary.points[tri[0]];
      const glm::dvec3 n = glm::cross(boundary.points[tri[1]] - a, boundary.points[tri[2]] - a);
      (glm::dot(n, tet_point(out, tet_vertices[4 * t + i]) - a) < 0 ? fluid_votes : solid_votes)[components.find(t)]++;
    }
  std::vector<bool> keep(num_tets, false);
  for (int t = 0; t < num_tets; ++t) {
    const int root = components.find(t);
    // Seen when TetGen 1.5.0 loses a facet in its recovery (a 64-gon column with fan-
    // triangulated caps at surface_edge 2 m: one component of all 295,995 tets, 95,515 faces
    // voting fluid and 61 solid), or for a boundary that is not consistently oriented.
    if (fluid_votes[root] > 0 && solid_votes[root] > 0)
      throw Error(
          ErrorCategory::Geometry,
          "the tetrahedra cannot be classified as fluid or solid: one connected set of tets lies on the fluid side of " +
              std::to_string(fluid_votes[root]) + " boundary faces and on the solid side of " +
              std::to_string(solid_votes[root]) +
              " (TetGen lost a boundary facet of a near-degenerate surface, or the boundary is not consistently "
              "oriented); a coarser curved surface or another mesh.surface_edge may mesh",
          s.where);
    if (fluid_votes[root] == 0 && solid_votes[root] == 0)
      throw Error(ErrorCategory::Internal, "a tetrahedron component touches no boundary facet");
    keep[t] = fluid_votes[root] > 0;
  }
  return keep;
}

// Step 5: the TetMesh of the kept tets, positively oriented, with connectivity; new_index:
// TetGen's point index -> the mesh's (-1 for points of no kept tet).
TetMesh kept_mesh(const TetgenResult& out, const std::vector<bool>& keep, std::vector<std::int32_t>& new_index) {
  TetMesh mesh;
  new_index.assign(out.points.size() / 3, -1);
  for (std::size_t t = 0; t < keep.size(); ++t) {
    if (!keep[t]) continue;
    std::array<std::int32_t, 4> q{};
    for (int k = 0; k < 4; ++k) {
      const int v = out.tets[4 * t + std::size_t(k)];
      if (new_index[v] < 0) {
        new_index[v] = std::int32_t(mesh.points.size());
        mesh.points.push_back(tet_point(out, v));
      }
      q[k] = new_index[v];
    }
    mesh.tets.push_back(q);
  }
  // Tets and points in space-filling-curve order: every later pass over tets or vertices (the
  // walks of views and solver, per-tet fields, per-vertex light depth) touches memory in the
  // order it touches space. Before connectivity, so that the boundary faces follow too.
  const std::vector<std::int32_t> moved = order_for_locality(mesh);
  for (auto& v : new_index)
    if (v >= 0) v = moved[std::size_t(v)];
  build_connectivity(mesh);  // also turns negatively oriented tets
  return mesh;
}

// Step 6: each boundary face of the mesh to the boundary triangle it lies in, and one
// provisional patch per surface so the mesh is complete; build_patches() subdivides them.
void assign_surfaces(TetMesh& mesh, const BoundarySurface& boundary, const FaceMap& triangle_of_face,
                     const std::vector<std::int32_t>& new_index, std::int32_t num_surfaces) {
  FaceMap triangle_of_kept_face;
  for (const auto& [k, tri] : triangle_of_face)
    if (new_index[k.a] >= 0 && new_index[k.b] >= 0 && new_index[k.c] >= 0)
      triangle_of_kept_face[key_of(new_index[k.a], new_index[k.b], new_index[k.c])] = tri;
  mesh.patches.assign(std::size_t(num_surfaces), Patch{});
  std::vector<glm::dvec3> moment(std::size_t(num_surfaces), glm::dvec3(0));
  for (std::size_t b = 0; b < mesh.boundary_faces.size(); ++b) {
    const auto& f = mesh.boundary_faces[b];
    const auto it = triangle_of_kept_face.find(key_of(f[0], f[1], f[2]));
    if (it == triangle_of_kept_face.end())
      throw Error(ErrorCategory::Internal, "a boundary face of the tetrahedra lies on no boundary triangle");
    const std::int32_t tri = it->second, surface = boundary.triangle_surface[tri];
    const auto& t = boundary.triangles[tri];
    const glm::dvec3 tri_normal =
        glm::cross(boundary.points[t[1]] - boundary.points[t[0]], boundary.points[t[2]] - boundary.points[t[0]]);
    const glm::dvec3 area_vector =
        0.5 * glm::cross(mesh.points[f[1]] - mesh.points[f[0]], mesh.points[f[2]] - mesh.points[f[0]]);
    if (!(glm::dot(area_vector, tri_normal) > 0))
      throw Error(ErrorCategory::Internal, "a boundary face of the tetrahedra points into the fluid");
    Patch& p = mesh.patches[surface];
    p.material = boundary.triangle_material[tri];
    p.region = boundary.triangle_region[tri];
    p.surface = surface;
    const double area = glm::length(area_vector);
    p.area += area;
    p.normal += area_vector;
    moment[surface] += area * (mesh.points[f[0]] + mesh.points[f[1]] + mesh.points[f[2]]) / 3.0;
    mesh.boundary_face_patch[b] = surface;
  }
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    Patch& patch = mesh.patches[p];
    if (patch.area > 0) {
      patch.centroid = moment[p] / patch.area;
      patch.normal = glm::normalize(patch.normal);
    }
  }
}

// Step 7: the tets must fill the exact fluid volume (a lost or extra region shows here).
void check_volume(const TetMesh& mesh, const BoundarySurface& boundary) {
  double volume = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) volume += mesh.tet_volume(t);
  if (!(std::abs(volume - boundary.exact_volume) <= kVolumeTolerance * boundary.exact_volume))
    throw Error(ErrorCategory::Geometry,
                "the tetrahedra fill " + std::to_string(volume) + " m^3 instead of the fluid's " +
                    std::to_string(boundary.exact_volume) + " m^3");
}

}  // namespace

TetMesh tetrahedralise(const BoundarySurface& boundary, const MeshSettings& s, const RefineTest& refine) {
  check_settings(s);
  const std::size_t num_triangles = boundary.triangles.size();
  require(num_triangles > 0 && boundary.triangle_surface.size() == num_triangles, "boundary surface is complete");
  const FacetMarkers markers = facet_markers(boundary);                      // step 1
  const TetgenResult out = run_tetgen(boundary, markers.marker, s, refine);  // step 2
  const FaceMap triangle_of_face = plc_faces(out, markers, num_triangles);   // step 3
  Components components(out, triangle_of_face);
  const std::vector<bool> keep = fluid_tets(out, triangle_of_face, components, boundary, s);  // step 4
  std::vector<std::int32_t> new_index;
  TetMesh mesh = kept_mesh(out, keep, new_index);                                      // step 5
  assign_surfaces(mesh, boundary, triangle_of_face, new_index, markers.num_surfaces);  // step 6
  check_volume(mesh, boundary);                                                        // step 7
  return mesh;
}

}  // namespace vst::mesh
