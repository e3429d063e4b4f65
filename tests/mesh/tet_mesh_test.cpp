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
