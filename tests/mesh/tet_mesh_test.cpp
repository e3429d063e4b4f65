// TetMesh conventions on hand-built meshes: one tet, two tets, a cube of six.
#include "mesh/tet_mesh.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/error.h"

using namespace vst::mesh;

namespace {
TetMesh one_tet() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 3}};
  build_connectivity(m);
  m.patches.resize(1);
  for (auto& p : m.boundary_face_patch) p = 0;
  return m;
}

// Unit cube split into six tets around the main diagonal 0-6 (Kuhn).
TetMesh cube6() {
  TetMesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) m.points.push_back({double(i), double(j), double(k)});
  // vertex id = i + 2j + 4k; path 0 -> 7 along each permutation of axes.
  const int perms[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  for (const auto& p : perms) m.tets.push_back({0, p[0], p[0] + p[1], 7});
  build_connectivity(m);
  m.patches.resize(1);
  for (auto& p : m.boundary_face_patch) p = 0;
  return m;
}
}  // namespace

TEST(TetMesh, OneTetHasFourOutwardBoundaryFaces) {
  TetMesh m = one_tet();
  ASSERT_EQ(m.boundary_faces.size(), 4u);
  EXPECT_NEAR(m.tet_volume(0), 1.0 / 6.0, 1e-15);
  glm::dvec3 sum(0);
  for (std::size_t b = 0; b < 4; ++b) {
    const glm::dvec3 n = m.boundary_face_normal(b);
    const auto f = m.boundary_faces[b];
    const glm::dvec3 c = (m.points[f[0]] + m.points[f[1]] + m.points[f[2]]) / 3.0;
    EXPECT_GT(glm::dot(n, c - m.tet_centroid(0)), 0) << "face " << b << " points inward";
    sum += m.boundary_face_area(b) * n;
  }
  EXPECT_NEAR(glm::length(sum), 0, 1e-15);  // closed surface: area vectors cancel
  validate_topology(m);
}

TEST(TetMesh, NegativelyOrientedInputIsReoriented) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 2, 1, 3}};
  build_connectivity(m);
  EXPECT_GT(m.tet_volume(0), 0);
}

TEST(TetMesh, CubeOfSixIsConsistent) {
  TetMesh m = cube6();
  double v = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) v += m.tet_volume(t);
  EXPECT_NEAR(v, 1.0, 1e-15);
  EXPECT_EQ(m.boundary_faces.size(), 12u);  // two triangles per cube face
  std::size_t interior = 0;
  for (const auto& n : m.neighbors)
    for (int i = 0; i < 4; ++i) interior += n[i] >= 0;
  EXPECT_EQ(interior, 6u * 4u - 12u);  // every interior face counted from both sides
  validate_topology(m);
  MeshStatistics s;
  s.fluid_volume_exact = 1.0;
  s.boundary_area_exact = 6.0;
  fill_mesh_statistics(m, s);
  EXPECT_LT(s.volume_rel_error, 1e-15);
  EXPECT_LT(s.area_rel_error, 1e-15);
  EXPECT_NEAR(s.min_dihedral_deg, 45.0, 1e-9);  // Kuhn tets: dihedral angles 45, 60, 90
  EXPECT_NEAR(s.max_dihedral_deg, 90.0, 1e-9);
}

TEST(TetMesh, TwoTetsShareOneFace) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  build_connectivity(m);
  m.patches.resize(1);
  for (auto& p : m.boundary_face_patch) p = 0;
  EXPECT_EQ(m.boundary_faces.size(), 6u);
  EXPECT_EQ(m.neighbors[0][3], 1);
  validate_topology(m);
}

TEST(TetMesh, BrokenNeighbourIsDetected) {
  TetMesh m = cube6();
  m.neighbors[0][0] = m.neighbors[0][0] >= 0 ? -1 : 1;
  EXPECT_THROW(validate_topology(m), vst::Error);
}

TEST(TetMesh, FaceSharedByThreeTetsIsRejected) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0.2, 0.2, 2}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
  EXPECT_THROW(build_connectivity(m), vst::Error);
}

namespace {
// n^3 unit cells of six Kuhn tets, points and tets in a shuffled order (fixed seed), one patch
// per cube side (patch = 2 axis + (normal > 0)).
TetMesh shuffled_grid(int n) {
  TetMesh m;
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.points.push_back({double(i), double(j), double(k)});
  const int perms[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto corner = [&](int bits) { return id(i + (bits & 1), j + (bits >> 1 & 1), k + (bits >> 2 & 1)); };
        for (const auto& p : perms) m.tets.push_back({corner(0), corner(p[0]), corner(p[0] + p[1]), corner(7)});
      }
  // Deterministic shuffles (a linear congruential sequence, Fisher-Yates).
  std::uint64_t state = 12345;
  auto next = [&](std::size_t bound) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return std::size_t((state >> 33) % bound);
  };
  std::vector<std::int32_t> perm(m.points.size());
  for (std::size_t v = 0; v < perm.size(); ++v) perm[v] = std::int32_t(v);
  for (std::size_t v = perm.size(); v > 1; --v) std::swap(perm[v - 1], perm[next(v)]);
  std::vector<glm::dvec3> points(m.points.size());
  for (std::size_t v = 0; v < perm.size(); ++v) points[std::size_t(perm[v])] = m.points[v];
  m.points = points;
  for (auto& q : m.tets)
    for (auto& v : q) v = perm[std::size_t(v)];
  for (std::size_t t = m.tets.size(); t > 1; --t) std::swap(m.tets[t - 1], m.tets[next(t)]);
  build_connectivity(m);
  m.patches.resize(6);
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const glm::dvec3 nrm = m.boundary_face_normal(b);
    const int axis = std::abs(nrm.x) > 0.5 ? 0 : std::abs(nrm.y) > 0.5 ? 1 : 2;
    m.boundary_face_patch[b] = 2 * axis + (nrm[axis] > 0 ? 1 : 0);
  }
  return m;
}

// Mean |t - neighbour| over interior faces: how far apart in memory neighbours sit.
double mean_neighbour_gap(const TetMesh& m) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t)
    for (int i = 0; i < 4; ++i)
      if (m.neighbors[t][std::size_t(i)] >= 0) {
        sum += std::abs(double(m.neighbors[t][std::size_t(i)]) - double(t));
        ++count;
      }
  return sum / double(count);
}
}  // namespace

TEST(TetMesh, OrderForLocalityKeepsTheMeshAndBringsNeighboursTogether) {
  TetMesh m = shuffled_grid(8);  // 3072 tets
  const TetMesh before = m;
  const std::vector<std::int32_t> moved = order_for_locality(m);
  validate_topology(m);
  ASSERT_EQ(m.num_tets(), before.num_tets());
  ASSERT_EQ(m.points.size(), before.points.size());
  ASSERT_EQ(moved.size(), before.points.size());
  for (std::size_t v = 0; v < moved.size(); ++v) EXPECT_EQ(m.points[std::size_t(moved[v])], before.points[v]);
  // The same tets (as point sets), the same volume, the same boundary with the same patches.
  double volume = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) volume += m.tet_volume(t);
  EXPECT_NEAR(volume, 512.0, 1e-9);
  ASSERT_EQ(m.boundary_faces.size(), before.boundary_faces.size());
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const glm::dvec3 nrm = m.boundary_face_normal(b);
    const int axis = std::abs(nrm.x) > 0.5 ? 0 : std::abs(nrm.y) > 0.5 ? 1 : 2;
    EXPECT_EQ(m.boundary_face_patch[b], 2 * axis + (nrm[axis] > 0 ? 1 : 0)) << "boundary face " << b;
  }
  // Neighbours close in memory: the shuffled mesh has them ~n_tets/3 apart, the Morton order
  // a few cells (measured 1029 -> 69).
  const double gap_before = mean_neighbour_gap(before), gap_after = mean_neighbour_gap(m);
  std::printf("mean neighbour index gap: shuffled %.1f, ordered %.1f\n", gap_before, gap_after);
  EXPECT_LT(gap_after, 0.1 * gap_before);
  // Deterministic: ordering again changes nothing.
  TetMesh again = m;
  order_for_locality(again);
  EXPECT_EQ(again.tets, m.tets);
  EXPECT_EQ(again.points, m.points);
}
