// tetrahedralise(): the TetGen adapter (TetGen 1.5 library API: tetgenio in/out,
// tetgenbehavior switches, tetrahedralize()).
#include "mesh/geometry/tetrahedralise.h"

#include <tetgen.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <numbers>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/geometry/isolated_call.h"

namespace vst::mesh {
namespace {

// Relative tolerance of the volume check: the boundary is made of planar pieces, so the
// tetrahedra fill the exact volume up to round-off of their coordinates.
constexpr double kVolumeTolerance = 1e-9;

// --- The refinement callback -------------------------------------------------------------

struct RefineContext {
  const RefineTest* test = nullptr;
  double min_edge = 0;           // m, no medium refinement of tets with a shorter edge
  std::exception_ptr error;      // first exception thrown by the test
};

// TetGen's refinement hook, tetgenio::tetunsuitable, is a plain function pointer without a
// user-data argument, so the RefineTest of the current call is published through this
// pointer while tetrahedralize() runs. It is thread_local so that concurrent calls on
// different threads each see their own test; a guard resets it even when TetGen throws.
thread_local RefineContext* active_refinement = nullptr;

struct ActiveRefinementGuard {
  explicit ActiveRefinementGuard(RefineContext* c) { active_refinement = c; }
  ~ActiveRefinementGuard() { active_refinement = nullptr; }
  ActiveRefinementGuard(const ActiveRefinementGuard&) = delete;
  ActiveRefinementGuard& operator=(const ActiveRefinementGuard&) = delete;
};

double shortest_edge(const glm::dvec3 (&p)[4]) {
  double e = 1e300;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) e = std::min(e, glm::length(p[i] - p[j]));
  return e;
}

// The Debian TetGen 1.5.0 build applies its own -q bounds besides the callback (a callback
// that always declines gives the same mesh as none), and it knows which tets it must not try
// to improve (those pinned by small input angles, e.g. at a thin sign plate). Re-applying the
// radius-edge bound here forced splits of exactly those tets until TetGen inserted points so
// close that insphere_s() aborted on an assertion (the corridor with any graded medium), so
// the callback asks only the medium question, and never at or below min_edge.
bool tet_is_unsuitable(REAL* a, REAL* b, REAL* c, REAL* d, REAL* /*edge lengths*/, REAL /*area*/) {
  RefineContext& ctx = *active_refinement;
  const glm::dvec3 p[4] = {{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]}, {d[0], d[1], d[2]}};
  const double edge = shortest_edge(p);
  if (ctx.error || edge <= ctx.min_edge) return false;
  try {
    return (*ctx.test)(p[0], p[1], p[2], p[3]);
  } catch (...) {
    ctx.error = std::current_exception();  // rethrown after TetGen returns
    return false;
  }
}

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

// Vertices of face i of tet {v0..v3}: the three other than vertex i.
FaceKey tet_face_key(const int* v, int i) { return key_of(v[(i + 1) % 4], v[(i + 2) % 4], v[(i + 3) % 4]); }

std::string tetgen_failure(int code) {
  switch (code) {
    case 1: return "TetGen ran out of memory";
    case 2: return "TetGen hit an internal error";
    case 3: return "TetGen found a self-intersection in the boundary surface";
    case 4: return "TetGen found a feature smaller than its tolerance";
    case 5: return "TetGen found two boundary facets too close to each other";
    case 10: return "TetGen rejected the boundary surface as input";
    default: return "TetGen failed with code " + std::to_string(code);
  }
}

// What the adapter needs of TetGen's output, in a form that crosses a process boundary.
struct TetgenResult {
  std::vector<REAL> points;       // xyz
  std::vector<int> tets;          // 4 per tet
  std::vector<int> faces;         // 3 per boundary face (faces on the PLC)
  std::vector<int> face_markers;  // the facet marker of each face
};

template <class T>
void append(std::vector<char>& out, const std::vector<T>& v) {
  // resize + memcpy rather than insert(): GCC 12 misreads the latter (-Wstringop-overflow).
  const std::uint64_t n = v.size();
  const std::size_t at = out.size();
  out.resize(at + sizeof n + n * sizeof(T));
  std::memcpy(out.data() + at, &n, sizeof n);
  if (n > 0) std::memcpy(out.data() + at + sizeof n, v.data(), n * sizeof(T));
}

template <class T>
void extract(const std::vector<char>& in, std::size_t& at, std::vector<T>& v) {
  std::uint64_t n = 0;
  require(in.size() - at >= sizeof n, "the TetGen result is complete");
  std::memcpy(&n, in.data() + at, sizeof n);
  at += sizeof n;
  require((in.size() - at) / sizeof(T) >= n, "the TetGen result is complete");
  v.resize(n);
  std::memcpy(v.data(), in.data() + at, n * sizeof(T));
  at += n * sizeof(T);
}

std::vector<char> serialise(const TetgenResult& r) {
  std::vector<char> out;
  append(out, r.points);
  append(out, r.tets);
  append(out, r.faces);
  append(out, r.face_markers);
  return out;
}

TetgenResult deserialise(const std::vector<char>& in) {
  TetgenResult r;
  std::size_t at = 0;
  extract(in, at, r.points);
  extract(in, at, r.tets);
  extract(in, at, r.faces);
  extract(in, at, r.face_markers);
  require(at == in.size() && r.faces.size() == 3 * r.face_markers.size(), "the TetGen result is consistent");
  return r;
}

void check_settings(const MeshSettings& s) {
  auto bad = [&](const std::string& what) { throw Error(ErrorCategory::CaseFile, "mesh." + what, s.where); };
  if (!(s.max_tet_volume > 0)) bad("max_tet_volume must be positive");
  // TetGen's Delaunay refinement terminates for radius-edge bounds above 1 (in practice;
  // its guarantee is for 2), and it rejects dihedral bounds beyond ~70 degrees.
  if (!(s.radius_edge_ratio >= 1.0)) bad("radius_edge_ratio must be at least 1");
  if (!(s.min_dihedral >= 0 && s.min_dihedral < 70)) bad("min_dihedral must lie in [0, 70) degrees");
  if (!(s.min_edge >= 0)) bad("min_edge must not be negative");
}

}  // namespace

TetMesh tetrahedralise(const BoundarySurface& boundary, const MeshSettings& s, const RefineTest& refine) {
  check_settings(s);
  const std::size_t num_triangles = boundary.triangles.size();
  require(num_triangles > 0 && boundary.triangle_surface.size() == num_triangles, "boundary surface is complete");

  // Step 1: the PLC, one facet per boundary triangle. Markers (TetGen writes 0 for faces on no
  // facet): a triangle of an axis-aligned surface gets num_surfaces + 1 + its index, one of a
  // slanted surface that surface + 1. TetGen merges adjacent facets of one marker that meet at
  // more than facet_ang_tol (179.9 deg) and re-triangulates them. On an axis plane every
  // vertex is exactly in the plane and the remeshed triangles stay as they are; on a slanted
  // plane the remesher's vertices lie ~1e-17 m off it, and as separate facets those near-flat
  // pairs sent TetGen 1.5.0's refinement into an endless loop or a failed assertion (a 64-gon
  // column: > 10 min as separate facets, 0.6 s merged). Different surfaces (material, region
  // and sign borders) never share a marker, so their borders stay.
  const std::int32_t num_surfaces = 1 + *std::max_element(boundary.triangle_surface.begin(), boundary.triangle_surface.end());
  std::vector<std::int32_t> representative(std::size_t(num_surfaces), -1);  // largest triangle
  std::vector<double> largest(std::size_t(num_surfaces), -1.0);
  for (std::size_t f = 0; f < num_triangles; ++f) {
    const auto& t = boundary.triangles[f];
    const double a = glm::length(glm::cross(boundary.points[t[1]] - boundary.points[t[0]], boundary.points[t[2]] - boundary.points[t[0]]));
    const auto surface = std::size_t(boundary.triangle_surface[f]);
    if (a > largest[surface]) {
      largest[surface] = a;
      representative[surface] = std::int32_t(f);
    }
  }
  // Axis-aligned: one coordinate shared exactly by every vertex of the surface.
  std::vector<std::array<char, 3>> on_axis_plane(std::size_t(num_surfaces), {1, 1, 1});
  for (std::size_t f = 0; f < num_triangles; ++f) {
    const auto surface = std::size_t(boundary.triangle_surface[f]);
    const glm::dvec3& p0 = boundary.points[boundary.triangles[std::size_t(representative[surface])][0]];
    for (const std::int32_t v : boundary.triangles[f])
      for (int a = 0; a < 3; ++a) on_axis_plane[surface][std::size_t(a)] &= boundary.points[std::size_t(v)][a] == p0[a];
  }
  auto facet_marker = [&](std::size_t f) {
    const auto& axis = on_axis_plane[std::size_t(boundary.triangle_surface[f])];
    return axis[0] || axis[1] || axis[2] ? num_surfaces + 1 + int(f) : boundary.triangle_surface[f] + 1;
  };
  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = int(boundary.points.size());
  in.pointlist = new REAL[3 * boundary.points.size()];
  for (std::size_t i = 0; i < boundary.points.size(); ++i)
    for (int a = 0; a < 3; ++a) in.pointlist[3 * i + a] = boundary.points[i][a];
  in.numberoffacets = int(num_triangles);
  in.facetlist = new tetgenio::facet[num_triangles];
  in.facetmarkerlist = new int[num_triangles];
  for (std::size_t f = 0; f < num_triangles; ++f) {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) facet.polygonlist[0].vertexlist[k] = boundary.triangles[f][k];
    in.facetmarkerlist[f] = facet_marker(f);
  }

  // Step 2: switches (TetGen manual, section 4.2): p = PLC, z = zero-based output, Q = quiet,
  // q = radius-edge ratio [/ minimum dihedral], a = maximum volume. Not M: facets of one
  // surface are merged (step 1); but close vertices are not (nomergevertex, half of what M
  // sets): every vertex is an exact boundary point, and merging one would move the geometry.
  char switches[256];
  if (s.min_dihedral > 0)
    std::snprintf(switches, sizeof switches, "pzQq%.17g/%.17ga%.17g", s.radius_edge_ratio, s.min_dihedral, s.max_tet_volume);
  else
    std::snprintf(switches, sizeof switches, "pzQq%.17ga%.17g", s.radius_edge_ratio, s.max_tet_volume);
  tetgenbehavior behaviour;
  if (!behaviour.parse_commandline(switches)) throw Error(ErrorCategory::Internal, std::string("TetGen rejected switches ") + switches);
  behaviour.nomergevertex = 1;

  // TetGen 1.5.0 (Debian's libtet) keeps its internal assert()s, and on a near-degenerate
  // surface it aborts or segfaults instead of returning an error code; in a child process
  // that becomes a vst::Error naming the case instead of killing vst.
  auto run_tetgen = [&]() -> std::vector<char> {
    RefineContext context{&refine, s.min_edge, nullptr};
    if (refine) in.tetunsuitable = &tet_is_unsuitable;
    tetgenio out;
    {
      ActiveRefinementGuard guard(refine ? &context : nullptr);
      try {
        tetrahedralize(&behaviour, &in, &out);
      } catch (int code) {  // TetGen's terminatetetgen() throws the exit code in library mode
        throw Error(ErrorCategory::Geometry, tetgen_failure(code) + " while tetrahedralising the boundary", s.where);
      }
    }
    if (context.error) std::rethrow_exception(context.error);
    require(out.numberofcorners == 4 && out.numberoftetrahedra > 0, "TetGen returns linear tetrahedra");
    TetgenResult r;
    r.points.assign(out.pointlist, out.pointlist + 3 * std::size_t(out.numberofpoints));
    r.tets.assign(out.tetrahedronlist, out.tetrahedronlist + 4 * std::size_t(out.numberoftetrahedra));
    r.faces.assign(out.trifacelist, out.trifacelist + 3 * std::size_t(out.numberoftrifaces));
    r.face_markers.assign(out.trifacemarkerlist, out.trifacemarkerlist + std::size_t(out.numberoftrifaces));
    return serialise(r);
  };
  // TetGen 1.5.0's quality refinement can also loop forever (repairbadtets() on some
  // near-degenerate surfaces: a 64-gon column in a remeshed room), so it runs under a time
  // limit: the case's, or 300 s plus 1 ms per expected tet (a quality mesh's mean tet is about
  // a third of the volume bound; TetGen makes 1e5 tets in ~2 s here, so this is generous).
  const double time_limit = s.tetgen_time_limit > 0 ? s.tetgen_time_limit
                                                     : 300.0 + 1e-3 * 3.0 * std::max(boundary.exact_volume, 0.0) / s.max_tet_volume;
  const TetgenResult out = deserialise(call_isolated(
      run_tetgen, ErrorCategory::Geometry,
      "TetGen (tetrahedralising the boundary of " + (s.where.file.empty() ? std::string("the case") : s.where.file) + ", " +
          std::to_string(num_triangles) + " triangles, switches " + switches +
          "; TetGen 1.5.0 can fail on near-degenerate facets: a coarser curved surface, another mesh.surface_edge or "
          "mesh.radius_edge_ratio may mesh)",
      time_limit));

  // Step 3: faces on the PLC, and connected tet components through the other faces.
  const int num_tets = int(out.tets.size() / 4);
  const int* tet_vertices = out.tets.data();
  // PLC face -> its boundary triangle, or for a merged slanted surface that surface's
  // representative triangle (the plane, material, region and surface are the surface's).
  std::unordered_map<FaceKey, std::int32_t, FaceKeyHash> triangle_of_face;
  triangle_of_face.reserve(out.face_markers.size());
  for (std::size_t f = 0; f < out.face_markers.size(); ++f) {
    const int* v = out.faces.data() + 3 * f;
    const long marker = out.face_markers[f];
    if (marker >= 1 && marker <= num_surfaces)
      triangle_of_face[key_of(v[0], v[1], v[2])] = representative[std::size_t(marker - 1)];
    else if (marker > num_surfaces && std::size_t(marker - num_surfaces - 1) < num_triangles)
      triangle_of_face[key_of(v[0], v[1], v[2])] = std::int32_t(marker - num_surfaces - 1);
  }
  std::vector<std::int32_t> parent(num_tets);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::unordered_map<FaceKey, std::int32_t, FaceKeyHash> first_tet;
  first_tet.reserve(std::size_t(num_tets) * 2);
  for (int t = 0; t < num_tets; ++t)
    for (int i = 0; i < 4; ++i) {
      const FaceKey k = tet_face_key(tet_vertices + 4 * t, i);
      if (triangle_of_face.count(k)) continue;
      const auto [it, created] = first_tet.try_emplace(k, t);
      if (!created) parent[find(t)] = find(it->second);
    }

  // Step 4: keep the components on the fluid side of the boundary. The boundary triangles
  // point out of the fluid, so a tet resting on one with its fourth vertex behind the
  // triangle's plane is fluid; one in front of it fills a cavity (the inside of an
  // obstruction that floats in the room, which TetGen meshes as a region of its own).
  const REAL* tp = out.points.data();
  auto tet_point = [&](int v) { return glm::dvec3(tp[3 * v], tp[3 * v + 1], tp[3 * v + 2]); };
  std::vector<int> fluid_votes(num_tets, 0), solid_votes(num_tets, 0);
  for (int t = 0; t < num_tets; ++t)
    for (int i = 0; i < 4; ++i) {
      const auto it = triangle_of_face.find(tet_face_key(tet_vertices + 4 * t, i));
      if (it == triangle_of_face.end()) continue;
      const auto& tri = boundary.triangles[it->second];
      const glm::dvec3 a = boundary.points[tri[0]];
      const glm::dvec3 n = glm::cross(boundary.points[tri[1]] - a, boundary.points[tri[2]] - a);
      (glm::dot(n, tet_point(tet_vertices[4 * t + i]) - a) < 0 ? fluid_votes : solid_votes)[find(t)]++;
    }
  std::vector<bool> keep(num_tets, false);
  for (int t = 0; t < num_tets; ++t) {
    const int root = find(t);
    // Seen when TetGen 1.5.0 loses a facet in its recovery (a 64-gon column with fan-
    // triangulated caps at surface_edge 2 m: one component of all 295,995 tets, 95,515 faces
    // voting fluid and 61 solid), or for a boundary that is not consistently oriented.
    if (fluid_votes[root] > 0 && solid_votes[root] > 0)
      throw Error(ErrorCategory::Geometry,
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

  // Step 5: the TetMesh of the kept tets, positively oriented, with connectivity.
  TetMesh mesh;
  std::vector<std::int32_t> new_index(out.points.size() / 3, -1);
  for (int t = 0; t < num_tets; ++t) {
    if (!keep[t]) continue;
    std::array<std::int32_t, 4> q{};
    for (int k = 0; k < 4; ++k) {
      const int v = tet_vertices[4 * t + k];
      if (new_index[v] < 0) {
        new_index[v] = std::int32_t(mesh.points.size());
        mesh.points.push_back(tet_point(v));
      }
      q[k] = new_index[v];
    }
    mesh.tets.push_back(q);
  }
  build_connectivity(mesh);  // also turns negatively oriented tets

  // Step 6: each boundary face to the boundary triangle it lies in, and one provisional
  // patch per surface so the mesh is complete; build_patches() subdivides them.
  std::unordered_map<FaceKey, std::int32_t, FaceKeyHash> triangle_of_kept_face;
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
    const glm::dvec3 tri_normal = glm::cross(boundary.points[t[1]] - boundary.points[t[0]], boundary.points[t[2]] - boundary.points[t[0]]);
    const glm::dvec3 area_vector = 0.5 * glm::cross(mesh.points[f[1]] - mesh.points[f[0]], mesh.points[f[2]] - mesh.points[f[0]]);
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

  // Step 7: the tets must fill the exact fluid volume.
  double volume = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) volume += mesh.tet_volume(t);
  if (!(std::abs(volume - boundary.exact_volume) <= kVolumeTolerance * boundary.exact_volume))
    throw Error(ErrorCategory::Geometry, "the tetrahedra fill " + std::to_string(volume) + " m^3 instead of the fluid's " +
                                             std::to_string(boundary.exact_volume) + " m^3");
  return mesh;
}

}  // namespace vst::mesh
