// build_patches(): every boundary face in exactly one patch, areas add up, patches of about
// patch_size, regions in patches of their own.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>

#include "mesh/geometry/tetrahedralise.h"
#include "tests/mesh/geometry/geometry_test_cases.h"

namespace vst::mesh {
namespace {

using test::box;
using test::room;

TetMesh patched(const Case& c, BoundarySurface* boundary_out = nullptr) {
  const BoundarySurface b = build_boundary(c);
  TetMesh m = tetrahedralise(b, c.mesh);
  build_patches(m, b, c);
  if (boundary_out) *boundary_out = b;
  return m;
}

void expect_partition(const TetMesh& m, double area) {
  EXPECT_NO_THROW(validate_topology(m));
  std::vector<double> face_area_sum(m.patches.size(), 0.0);
  std::vector<glm::dvec3> area_vector(m.patches.size(), glm::dvec3(0));
  for (std::size_t f = 0; f < m.boundary_faces.size(); ++f) {
    const auto p = m.boundary_face_patch[f];
    ASSERT_GE(p, 0);
    ASSERT_LT(std::size_t(p), m.patches.size());
    face_area_sum[p] += m.boundary_face_area(f);
    area_vector[p] += m.boundary_face_area(f) * m.boundary_face_normal(f);
  }
  double total = 0;
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const Patch& patch = m.patches[p];
    EXPECT_GT(face_area_sum[p], 0) << "patch " << p << " has no faces";
    EXPECT_NEAR(patch.area, face_area_sum[p], 1e-12 * area);
    EXPECT_NEAR(glm::length(patch.normal), 1.0, 1e-12);
    EXPECT_GT(glm::dot(patch.normal, glm::normalize(area_vector[p])), 1 - 1e-12) << "patch " << p << " is not planar";
    total += patch.area;
  }
  test::expect_relative_near(total, area, 1e-9, "patch area sum");
}

TEST(Patches, BoxWallsCutNearPatchSize) {
  // 4 x 3 x 2.5 m room, patch_size 0.5: every wall extent is a multiple of 0.5, so the grid
  // cells are exactly 0.5 x 0.5 m; patches follow the triangles, so their outlines are
  // staircases around the cell edges.
  const Case c = room({0, 0, 0}, {4, 3, 2.5}, 0.5);
  const TetMesh m = patched(c);
  const double area = 2 * (12 + 10 + 7.5);
  expect_partition(m, area);
  const double cell = 0.25;
  double lo = 1e300, hi = 0;
  for (const Patch& p : m.patches) lo = std::min(lo, p.area), hi = std::max(hi, p.area);
  std::printf("box patches: %zu (ideal %g), area / patch_size^2 in [%.2f, %.2f]\n", m.patches.size(), area / cell, lo / cell,
              hi / cell);
  EXPECT_NEAR(double(m.patches.size()), area / cell, 0.1 * area / cell);
  EXPECT_GT(lo, 0.6 * cell);
  EXPECT_LT(hi, 1.5 * cell);
}

TEST(Patches, CorridorRegionsAndMaterialsHaveTheirOwnPatches) {
  const Case c = test::corridor(0.5, 0.05);
  BoundarySurface b;
  const TetMesh m = patched(c, &b);
  expect_partition(m, test::kCorridorArea);
  double exit_area = 0;
  int exit_patches = 0;
  for (const Patch& p : m.patches) {
    if (p.region == 0) {
      ++exit_patches;
      exit_area += p.area;
      EXPECT_EQ(p.material, c.material_index("exit"));
      EXPECT_NEAR(p.normal.x, 1.0, 1e-12);  // out of the fluid, into the end wall
      EXPECT_NEAR(p.centroid.x, 5.0, 1e-12);
    } else {
      EXPECT_NE(p.material, c.material_index("exit"));
    }
  }
  EXPECT_GE(exit_patches, 1);
  EXPECT_NEAR(exit_area, 0.5 * 0.2, 1e-13);
  // A single 0.5 x 0.2 m sign at patch size 0.5 is one patch with its centre as centroid.
  ASSERT_EQ(exit_patches, 1);
  for (const Patch& p : m.patches)
    if (p.region == 0) {
      EXPECT_NEAR(p.centroid.y, 0.65, 1e-12);
      EXPECT_NEAR(p.centroid.z, 2.2, 1e-12);
    }
  // Each face's patch has the face's material: faces on the cabinet are wood.
  for (std::size_t f = 0; f < m.boundary_faces.size(); ++f) {
    const glm::dvec3 centre =
        (m.points[m.boundary_faces[f][0]] + m.points[m.boundary_faces[f][1]] + m.points[m.boundary_faces[f][2]]) / 3.0;
    const bool on_cabinet_top = std::abs(centre.z - 1.0) < 1e-12 && centre.x > 3.6 && centre.x < 4.0 && centre.y < 0.4;
    if (on_cabinet_top) { EXPECT_EQ(m.patches[m.boundary_face_patch[f]].material, c.material_index("wood")); }
  }
}

TEST(Patches, FinerPatchSizeSplitsTheSign) {
  Case c = test::corridor(0.25, 0.02);
  const TetMesh m = patched(c);
  expect_partition(m, test::kCorridorArea);
  int exit_patches = 0;
  double exit_area = 0;
  for (const Patch& p : m.patches)
    if (p.region == 0) ++exit_patches, exit_area += p.area;
  EXPECT_EQ(exit_patches, 2);  // round(0.5 / 0.25) x round(0.2 / 0.25) cells
  EXPECT_NEAR(exit_area, 0.1, 1e-13);
}

TEST(Patches, DisconnectedPiecesOfACellArePatchesOfTheirOwn) {
  // Room 1 x 3 m, patch size 1: the floor's cells are y in [0,1], [1,2], [2,3]. A low block
  // x 0.4-0.6, y 0-1.5 cuts the first cell's floor in two pieces that are connected only
  // through the next cells; each piece (0.4 m^2, above the sliver limit) is its own patch.
  Case c = room({0, 0, 0}, {1, 3, 1}, 1.0);
  c.obstructions.push_back(box("BLOCK", {0.4, 0, 0}, {0.6, 1.5, 0.5}, "steel"));
  const TetMesh m = patched(c);
  // Area: 2(3 + 1 + 3) + the block's top, front and sides minus what it covers of the floor
  // and the y = 0 wall: 14 + (0.3 + 0.1 + 1.5) - (0.3 + 0.1) = 15.5.
  expect_partition(m, 15.5);
  std::map<std::int32_t, std::set<int>> sides_of_patch;  // floor faces of the first cell
  for (std::size_t f = 0; f < m.boundary_faces.size(); ++f) {
    const auto& v = m.boundary_faces[f];
    const glm::dvec3 centre = (m.points[v[0]] + m.points[v[1]] + m.points[v[2]]) / 3.0;
    if (std::abs(centre.z) > 1e-12 || centre.y > 0.9) continue;
    sides_of_patch[m.boundary_face_patch[f]].insert(centre.x < 0.5 ? 0 : 1);
  }
  EXPECT_GE(sides_of_patch.size(), 2u);
  for (const auto& [patch, sides] : sides_of_patch) EXPECT_EQ(sides.size(), 1u) << "patch " << patch << " spans the block";
}

TEST(Patches, RebuildingIsIdempotent) {
  const Case c = test::corridor(0.5, 0.05);
  const BoundarySurface b = build_boundary(c);
  TetMesh m = tetrahedralise(b, c.mesh);
  build_patches(m, b, c);
  const auto first = m.boundary_face_patch;
  const std::size_t count = m.patches.size();
  build_patches(m, b, c);
  EXPECT_EQ(m.patches.size(), count);
  EXPECT_EQ(m.boundary_face_patch, first);
}

}  // namespace
}  // namespace vst::mesh
