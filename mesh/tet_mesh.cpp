#include "mesh/tet_mesh.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <string>
#include <unordered_map>

#include "core/error.h"

namespace vst::mesh {

// Face i is opposite vertex i; the orderings below give outward normals for a positively
// oriented tet {a,b,c,d} (dot(b-a, cross(c-a, d-a)) > 0).
static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

std::array<std::int32_t, 3> TetMesh::tet_face(std::size_t t, int i) const {
  const auto& v = tets[t];
  return {v[kFace[i][0]], v[kFace[i][1]], v[kFace[i][2]]};
}

static double signed_volume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  return glm::dot(b - a, glm::cross(c - a, d - a)) / 6.0;
}

double TetMesh::tet_volume(std::size_t t) const {
  const auto& v = tets[t];
  return signed_volume(points[v[0]], points[v[1]], points[v[2]], points[v[3]]);
}

glm::dvec3 TetMesh::tet_centroid(std::size_t t) const {
  const auto& v = tets[t];
  return 0.25 * (points[v[0]] + points[v[1]] + points[v[2]] + points[v[3]]);
}

double TetMesh::boundary_face_area(std::size_t b) const {
  const auto& f = boundary_faces[b];
  return 0.5 * glm::length(glm::cross(points[f[1]] - points[f[0]], points[f[2]] - points[f[0]]));
}

glm::dvec3 TetMesh::boundary_face_normal(std::size_t b) const {
  const auto& f = boundary_faces[b];
  return glm::normalize(glm::cross(points[f[1]] - points[f[0]], points[f[2]] - points[f[0]]));
}

std::array<double, 2> dihedral_range_deg(const TetMesh& m, std::size_t t) {
  // The dihedral angle along edge (i,j) is pi minus the angle between the outward normals of
  // the two faces that share it: the faces opposite the two other vertices k and l.
  glm::dvec3 n[4];
  for (int i = 0; i < 4; ++i) {
    const auto f = m.tet_face(t, i);
    n[i] = glm::normalize(glm::cross(m.points[f[1]] - m.points[f[0]], m.points[f[2]] - m.points[f[0]]));
  }
  double lo = 180, hi = 0;
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l) {
      const double c = std::clamp(-glm::dot(n[k], n[l]), -1.0, 1.0);
      const double a = std::acos(c) * 180.0 / std::numbers::pi;
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
  return {lo, hi};
}

void fill_mesh_statistics(const TetMesh& m, MeshStatistics& s) {
  s.num_points = m.points.size();
  s.num_tets = m.tets.size();
  s.num_boundary_faces = m.boundary_faces.size();
  s.num_patches = m.patches.size();
  s.tet_volume_sum = 0;
  s.min_tet_volume = m.tets.empty() ? 0 : 1e300;
  s.max_tet_volume = 0;
  s.min_dihedral_deg = m.tets.empty() ? 0 : 180;
  s.max_dihedral_deg = 0;
  s.max_radius_edge_ratio = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const double v = m.tet_volume(t);
    s.tet_volume_sum += v;
    s.min_tet_volume = std::min(s.min_tet_volume, v);
    s.max_tet_volume = std::max(s.max_tet_volume, v);
    const auto d = dihedral_range_deg(m, t);
    s.min_dihedral_deg = std::min(s.min_dihedral_deg, d[0]);
    s.max_dihedral_deg = std::max(s.max_dihedral_deg, d[1]);
    // Circumradius / shortest edge: the radius-edge ratio TetGen's -q bounds.
    const auto& q = m.tets[t];
    const glm::dvec3 a = m.points[q[0]], b = m.points[q[1]] - a, c = m.points[q[2]] - a, d3 = m.points[q[3]] - a;
    const glm::dvec3 num =
        glm::dot(b, b) * glm::cross(c, d3) + glm::dot(c, c) * glm::cross(d3, b) + glm::dot(d3, d3) * glm::cross(b, c);
    const double den = 2.0 * glm::dot(b, glm::cross(c, d3));
    const double R = glm::length(num) / std::abs(den);
    double emin = 1e300;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) emin = std::min(emin, glm::length(m.points[q[i]] - m.points[q[j]]));
    s.max_radius_edge_ratio = std::max(s.max_radius_edge_ratio, R / emin);
  }
  s.boundary_area_sum = 0;
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) s.boundary_area_sum += m.boundary_face_area(b);
  if (s.fluid_volume_exact > 0)
    s.volume_rel_error = std::abs(s.tet_volume_sum - s.fluid_volume_exact) / s.fluid_volume_exact;
  if (s.boundary_area_exact > 0)
    s.area_rel_error = std::abs(s.boundary_area_sum - s.boundary_area_exact) / s.boundary_area_exact;
}

namespace {
struct FaceKey {
  std::int32_t a, b, c;  // sorted
  bool operator==(const FaceKey&) const = default;
};
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::uint64_t h = std::uint64_t(k.a) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(k.b) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= std::uint64_t(k.c) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return std::size_t(h);
  }
};
FaceKey make_key(std::array<std::int32_t, 3> f) {
  std::sort(f.begin(), f.end());
  return {f[0], f[1], f[2]};
}
}  // namespace

void build_connectivity(TetMesh& m) {
  for (auto& q : m.tets) {
    for (auto v : q)
      if (v < 0 || std::size_t(v) >= m.points.size())
        throw Error(ErrorCategory::Geometry, "tet vertex index " + std::to_string(v) + " out of range");
    if (signed_volume(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]) < 0) std::swap(q[2], q[3]);
  }
  m.neighbors.assign(m.tets.size(), {-1, -1, -1, -1});
  std::unordered_map<FaceKey, std::int64_t, FaceKeyHash> open;  // face -> 4*tet + local face
  open.reserve(m.tets.size() * 2);
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    for (int i = 0; i < 4; ++i) {
      const FaceKey k = make_key(m.tet_face(t, i));
      auto [it, inserted] = open.try_emplace(k, std::int64_t(4 * t + i));
      if (inserted) continue;
      const std::int64_t other = it->second;
      if (other < 0)
        throw Error(ErrorCategory::Geometry, "a face is shared by more than two tetrahedra (tet " + std::to_string(t) + ")");
      m.neighbors[t][i] = std::int32_t(other / 4);
      m.neighbors[other / 4][other % 4] = std::int32_t(t);
      it->second = -1;
    }
  }
  m.boundary_faces.clear();
  m.boundary_face_tet.clear();
  // Deterministic order: by tet, then local face.
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int i = 0; i < 4; ++i)
      if (m.neighbors[t][i] == -1) {
        const auto b = std::int32_t(m.boundary_faces.size());
        m.boundary_faces.push_back(m.tet_face(t, i));
        m.boundary_face_tet.push_back(std::int32_t(t));
        m.neighbors[t][i] = -1 - b;
      }
  m.boundary_face_patch.assign(m.boundary_faces.size(), -1);
}

void validate_topology(const TetMesh& m) {
  auto fail = [](const std::string& what) { throw Error(ErrorCategory::Internal, "mesh invariant broken: " + what); };
  if (m.neighbors.size() != m.tets.size()) fail("neighbors size");
  if (m.boundary_face_tet.size() != m.boundary_faces.size() || m.boundary_face_patch.size() != m.boundary_faces.size())
    fail("boundary array sizes");
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    if (!(m.tet_volume(t) > 0)) fail("tet " + std::to_string(t) + " is not positively oriented");
    for (int i = 0; i < 4; ++i) {
      const std::int32_t n = m.neighbors[t][i];
      const FaceKey k = make_key(m.tet_face(t, i));
      if (n >= 0) {
        bool back = false;
        for (int j = 0; j < 4; ++j)
          if (m.neighbors[n][j] == std::int32_t(t)) back = back || make_key(m.tet_face(n, j)) == k;
        if (!back) fail("neighbour of tet " + std::to_string(t) + " face " + std::to_string(i) + " does not point back");
      } else {
        const std::int32_t b = -1 - n;
        if (std::size_t(b) >= m.boundary_faces.size()) fail("boundary face index out of range");
        if (m.boundary_face_tet[b] != std::int32_t(t) || !(make_key(m.boundary_faces[b]) == k))
          fail("boundary face " + std::to_string(b) + " does not match tet " + std::to_string(t));
        const std::int32_t p = m.boundary_face_patch[b];
        if (p < 0 || std::size_t(p) >= m.patches.size()) fail("boundary face " + std::to_string(b) + " has no patch");
      }
    }
  }
}

namespace {
// The 21-bit integer spread so that its bits sit at every third position (Morton order).
std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}
}  // namespace

std::vector<std::int32_t> order_for_locality(TetMesh& m) {
  const std::size_t n = m.tets.size();
  if (n == 0) {
    std::vector<std::int32_t> same(m.points.size());
    for (std::size_t v = 0; v < same.size(); ++v) same[v] = std::int32_t(v);
    return same;
  }
  const bool connected = m.neighbors.size() == n;
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const auto& p : m.points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 scale = double((1 << 21) - 1) / glm::max(hi - lo, glm::dvec3(1e-300));
  std::vector<std::uint64_t> code(n);
  for (std::size_t t = 0; t < n; ++t) {
    const glm::dvec3 q = (m.tet_centroid(t) - lo) * scale;
    code[t] = spread_bits(std::uint64_t(q.x)) | spread_bits(std::uint64_t(q.y)) << 1 | spread_bits(std::uint64_t(q.z)) << 2;
  }
  std::vector<std::int32_t> order(n);  // new tet index -> old
  for (std::size_t t = 0; t < n; ++t) order[t] = std::int32_t(t);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return code[a] < code[b]; });

  // Points in order of first use by the sorted tets (unused points keep their relative order
  // at the end, so nothing is lost).
  std::vector<std::int32_t> new_point(m.points.size(), -1);
  std::vector<glm::dvec3> points;
  points.reserve(m.points.size());
  std::vector<std::array<std::int32_t, 4>> tets(n);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 4; ++k) {
      const std::int32_t v = m.tets[std::size_t(order[t])][std::size_t(k)];
      if (new_point[std::size_t(v)] < 0) {
        new_point[std::size_t(v)] = std::int32_t(points.size());
        points.push_back(m.points[std::size_t(v)]);
      }
      tets[t][std::size_t(k)] = new_point[std::size_t(v)];
    }
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (new_point[v] < 0) {
      new_point[v] = std::int32_t(points.size());
      points.push_back(m.points[v]);
    }

  // A boundary face is (owning tet, local face): both survive the renumbering.
  std::vector<std::pair<std::int64_t, std::int32_t>> face_patch;  // (4 * new tet + face, patch)
  if (connected) {
    std::vector<std::int32_t> new_tet(n);
    for (std::size_t t = 0; t < n; ++t) new_tet[std::size_t(order[t])] = std::int32_t(t);
    for (std::size_t t = 0; t < n; ++t)
      for (int i = 0; i < 4; ++i)
        if (m.neighbors[t][std::size_t(i)] < 0) {
          const std::int32_t b = -1 - m.neighbors[t][std::size_t(i)];
          const std::int32_t patch = std::size_t(b) < m.boundary_face_patch.size() ? m.boundary_face_patch[b] : -1;
          face_patch.emplace_back(4 * std::int64_t(new_tet[t]) + i, patch);
        }
  }
  m.points = std::move(points);
  m.tets = std::move(tets);
  if (!connected) return new_point;
  build_connectivity(m);
  for (const auto& [key, patch] : face_patch) {
    const std::int32_t nb = m.neighbors[std::size_t(key / 4)][std::size_t(key % 4)];
    require(nb < 0, "order_for_locality: a boundary face became interior");
    m.boundary_face_patch[std::size_t(-1 - nb)] = patch;
  }
  return new_point;
}

}  // namespace vst::mesh
