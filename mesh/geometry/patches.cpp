// build_patches(): the boundary faces of each planar surface grouped into patches (surface
// zones) of about patch_size.
//
// A surface is binned on a 2-D grid in its own plane with round(extent / patch_size) cells
// per direction, so cells are as close to square patch_size cells as the surface's extent
// allows. A face goes to the cell holding its centroid. Faces of one cell that are not
// connected (a cell straddling an obstruction's footprint) become separate patches, and
// slivers — pieces under a quarter of the cell area, cut off by the surface's outline — are
// merged into the neighbour of the same surface they share the longest border with.
// Surfaces are never mixed, so regions (signs, openings, luminaire faces) and every material
// keep patches of their own. Near point-like lights a grid cell is split into quadrants, again
// and again, while light_grading.h's rule asks for it (the quadrant holding a face's centroid
// is its cell); the sliver test then uses the face's own (sub)cell area.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/geometry/light_grading.h"
#include "mesh/geometry/tetrahedralise.h"

namespace vst::mesh {
namespace {

// Pieces below this fraction of a grid cell's area are merged into a neighbour.
constexpr double kSliverFraction = 0.25;
// Quadrant levels below a grid cell: 2^-12 of a 0.5 m patch is 0.1 mm, far below any floor.
constexpr int kMaxGradingLevels = 12;

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

struct BoundaryFaceGraph {
  std::vector<std::array<std::int32_t, 3>> neighbour;  // face across edge (v[i], v[i+1])
  std::vector<std::array<double, 3>> edge_length;
};

BoundaryFaceGraph face_graph(const TetMesh& m) {
  const std::size_t n = m.boundary_faces.size();
  std::unordered_map<std::uint64_t, std::array<std::int32_t, 2>> faces_of_edge;
  faces_of_edge.reserve(3 * n);
  for (std::size_t b = 0; b < n; ++b)
    for (int i = 0; i < 3; ++i) {
      auto [it, created] = faces_of_edge.try_emplace(edge_key(m.boundary_faces[b][i], m.boundary_faces[b][(i + 1) % 3]),
                                                     std::array<std::int32_t, 2>{std::int32_t(b), -1});
      if (!created) {
        if (it->second[1] >= 0) throw Error(ErrorCategory::Internal, "a boundary edge has more than two boundary faces");
        it->second[1] = std::int32_t(b);
      }
    }
  BoundaryFaceGraph g{std::vector<std::array<std::int32_t, 3>>(n), std::vector<std::array<double, 3>>(n)};
  for (std::size_t b = 0; b < n; ++b)
    for (int i = 0; i < 3; ++i) {
      const auto a = m.boundary_faces[b][i], c = m.boundary_faces[b][(i + 1) % 3];
      const auto& pair = faces_of_edge.at(edge_key(a, c));
      g.neighbour[b][i] = pair[0] == std::int32_t(b) ? pair[1] : pair[0];
      if (g.neighbour[b][i] < 0) throw Error(ErrorCategory::Internal, "the boundary of the tetrahedra is not closed");
      g.edge_length[b][i] = glm::length(m.points[c] - m.points[a]);
    }
  return g;
}

struct FaceInfo {
  double area = 0;
  glm::dvec3 area_vector{0}, centroid{0};
};

// Patches of one surface: grid cells split into connected pieces, slivers merged.
std::vector<std::vector<std::int32_t>> cut_surface(const TetMesh& m, const std::vector<std::int32_t>& faces,
                                                   const std::vector<FaceInfo>& info, const BoundaryFaceGraph& graph,
                                                   const std::vector<std::int32_t>& surface_of, double patch_size,
                                                   const LightGrading& grading) {
  // Step 1: the grid in the surface's plane.
  glm::dvec3 n(0);
  for (auto b : faces) n += info[b].area_vector;
  n = glm::normalize(n);
  int least = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) < std::abs(n[least])) least = a;
  glm::dvec3 axis(0);
  axis[least] = 1;
  const glm::dvec3 u = glm::normalize(glm::cross(n, axis)), v = glm::cross(n, u);
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (auto b : faces)
    for (auto p : m.boundary_faces[b]) {
      const double c[2] = {glm::dot(m.points[p], u), glm::dot(m.points[p], v)};
      for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
    }
  int cells[2];
  double size[2];
  for (int k = 0; k < 2; ++k) {
    cells[k] = std::max(1, int(std::lround((hi[k] - lo[k]) / patch_size)));
    size[k] = (hi[k] - lo[k]) / cells[k];
  }
  const std::int32_t surface = surface_of[faces[0]];
  const double offset = glm::dot(m.points[m.boundary_faces[faces[0]][0]], n);
  // A face's cell: the grid cell holding its centroid, then the quadrant holding it as long as
  // the grading rule splits (deterministic: the rule sees only the cell's rectangle).
  std::map<std::array<std::int64_t, 4>, double> area_of_cell;  // key: grid cell, level, quadrant u, v
  std::unordered_map<std::int32_t, std::array<std::int64_t, 4>> key_of;
  for (auto b : faces) {
    const double c[2] = {glm::dot(info[b].centroid, u), glm::dot(info[b].centroid, v)};
    int i[2];
    for (int k = 0; k < 2; ++k) i[k] = std::clamp(int(std::floor((c[k] - lo[k]) / size[k])), 0, cells[k] - 1);
    double a0[2] = {lo[0] + i[0] * size[0], lo[1] + i[1] * size[1]}, w[2] = {size[0], size[1]};
    std::array<std::int64_t, 4> key{i[0] + std::int64_t(cells[0]) * i[1], 0, 0, 0};
    auto nearest = [&](const glm::dvec3& l) {
      const double cu = std::clamp(glm::dot(l, u), a0[0], a0[0] + w[0]), cv = std::clamp(glm::dot(l, v), a0[1], a0[1] + w[1]);
      return cu * u + cv * v + offset * n;
    };
    while (key[1] < kMaxGradingLevels && grading.must_split(std::max(w[0], w[1]), nearest, n)) {
      ++key[1];
      for (int k = 0; k < 2; ++k) {
        w[k] *= 0.5;
        const bool upper = c[k] >= a0[k] + w[k];
        if (upper) a0[k] += w[k];
        key[2 + k] = 2 * key[2 + k] + (upper ? 1 : 0);
      }
    }
    area_of_cell[key] = w[0] * w[1];
    key_of[b] = key;
  }
  // Cells numbered in key order: without grading, the grid's own order.
  std::map<std::array<std::int64_t, 4>, std::int32_t> cell_id;
  std::vector<double> cell_area;
  for (const auto& [key, area] : area_of_cell) {
    cell_id[key] = std::int32_t(cell_area.size());
    cell_area.push_back(area);
  }
  std::unordered_map<std::int32_t, std::int32_t> cell_of;
  for (auto b : faces) cell_of[b] = cell_id.at(key_of.at(b));

  // Step 2: connected pieces of each cell, ordered by cell then first face (deterministic).
  std::vector<std::int32_t> sorted = faces;
  std::sort(sorted.begin(), sorted.end(),
            [&](auto a, auto b) { return std::pair(cell_of[a], a) < std::pair(cell_of[b], b); });
  std::unordered_map<std::int32_t, std::int32_t> piece_of;
  std::vector<double> piece_area, piece_sliver_area;
  for (auto seed : sorted) {
    if (piece_of.count(seed)) continue;
    const auto piece = std::int32_t(piece_area.size());
    piece_area.push_back(0);
    piece_sliver_area.push_back(kSliverFraction * cell_area[std::size_t(cell_of[seed])]);
    std::vector<std::int32_t> stack{seed};
    piece_of[seed] = piece;
    while (!stack.empty()) {
      const auto b = stack.back();
      stack.pop_back();
      piece_area[piece] += info[b].area;
      for (auto nb : graph.neighbour[b])
        if (surface_of[nb] == surface && cell_of[nb] == cell_of[seed] && !piece_of.count(nb)) {
          piece_of[nb] = piece;
          stack.push_back(nb);
        }
    }
  }

  // Step 3: merge slivers, smallest first, into the neighbour with the longest shared border.
  std::vector<std::int32_t> parent(piece_area.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<bool> stuck(piece_area.size(), false);  // a sliver with no neighbour to join
  for (;;) {
    std::int32_t smallest = -1;
    for (std::size_t p = 0; p < piece_area.size(); ++p)
      if (find(std::int32_t(p)) == std::int32_t(p) && !stuck[p] && piece_area[p] < piece_sliver_area[p] &&
          (smallest < 0 || piece_area[p] < piece_area[smallest]))
        smallest = std::int32_t(p);
    if (smallest < 0) break;
    std::map<std::int32_t, double> border;
    for (auto b : faces) {
      if (find(piece_of[b]) != smallest) continue;
      for (int i = 0; i < 3; ++i) {
        const auto nb = graph.neighbour[b][i];
        if (surface_of[nb] == surface && find(piece_of[nb]) != smallest)
          border[find(piece_of[nb])] += graph.edge_length[b][i];
      }
    }
    if (border.empty()) {
      stuck[smallest] = true;
      continue;
    }
    const auto into =
        std::max_element(border.begin(), border.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    parent[smallest] = into;
    piece_area[into] += piece_area[smallest];
  }

  std::map<std::int32_t, std::vector<std::int32_t>> faces_of_root;
  for (auto b : sorted) faces_of_root[find(piece_of[b])].push_back(b);
  std::vector<std::vector<std::int32_t>> patches;
  for (auto& [root, fs] : faces_of_root) patches.push_back(std::move(fs));
  return patches;
}

}  // namespace

void build_patches(TetMesh& mesh, const BoundarySurface& boundary, const Case& c, const LightGrading& grading) {
  const double patch_size = c.mesh.patch_size;
  if (!(patch_size > 0)) throw Error(ErrorCategory::CaseFile, "mesh.patch_size must be positive", c.mesh.where);
  const std::size_t n = mesh.boundary_faces.size();
  require(mesh.boundary_face_patch.size() == n, "boundary faces have patch slots");
  const std::int32_t num_surfaces = boundary.triangle_surface.empty()
      ? 0
      : 1 + *std::max_element(boundary.triangle_surface.begin(), boundary.triangle_surface.end());

  // The surface of each face comes from the patch tetrahedralise() (or an earlier call of
  // this function) assigned, so calling it again re-cuts from the same surfaces.
  std::vector<std::int32_t> surface_of(n);
  std::vector<FaceInfo> info(n);
  std::vector<std::vector<std::int32_t>> faces_of_surface(static_cast<std::size_t>(num_surfaces));
  std::vector<const Patch*> template_of_surface(static_cast<std::size_t>(num_surfaces), nullptr);
  for (std::size_t b = 0; b < n; ++b) {
    const std::int32_t p = mesh.boundary_face_patch[b];
    if (p < 0 || std::size_t(p) >= mesh.patches.size())
      throw Error(ErrorCategory::Internal, "a boundary face has no surface");
    const Patch& patch = mesh.patches[p];
    if (patch.surface < 0 || patch.surface >= num_surfaces)
      throw Error(ErrorCategory::Internal, "a boundary face's surface is not one of the boundary's");
    if (patch.material < 0 || std::size_t(patch.material) >= c.materials.size())
      throw Error(ErrorCategory::Internal, "a boundary face has no material of the case");
    surface_of[b] = patch.surface;
    faces_of_surface[patch.surface].push_back(std::int32_t(b));
    template_of_surface[patch.surface] = &patch;
    const auto& f = mesh.boundary_faces[b];
    info[b].area_vector = 0.5 * glm::cross(mesh.points[f[1]] - mesh.points[f[0]], mesh.points[f[2]] - mesh.points[f[0]]);
    info[b].area = glm::length(info[b].area_vector);
    info[b].centroid = (mesh.points[f[0]] + mesh.points[f[1]] + mesh.points[f[2]]) / 3.0;
  }

  const BoundaryFaceGraph graph = face_graph(mesh);
  std::vector<Patch> patches;
  std::vector<std::int32_t> patch_of(n, -1);
  for (std::int32_t s = 0; s < num_surfaces; ++s) {
    if (faces_of_surface[s].empty()) continue;
    const Patch surface_patch = *template_of_surface[s];
    for (const auto& faces : cut_surface(mesh, faces_of_surface[s], info, graph, surface_of, patch_size, grading)) {
      Patch p;
      p.material = surface_patch.material;
      p.region = surface_patch.region;
      p.surface = s;
      glm::dvec3 moment(0);
      for (auto b : faces) {
        p.area += info[b].area;
        p.normal += info[b].area_vector;
        moment += info[b].area * info[b].centroid;
        patch_of[b] = std::int32_t(patches.size());
      }
      p.centroid = moment / p.area;
      p.normal = glm::normalize(p.normal);
      patches.push_back(p);
    }
  }
  mesh.patches = std::move(patches);
  mesh.boundary_face_patch = std::move(patch_of);
  validate_topology(mesh);
}

}  // namespace vst::mesh
