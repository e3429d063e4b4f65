// build_boundary(): exact booleans of boxes, provenance of materials, region imprinting,
// remeshing that keeps the geometry. Expected volumes and areas are computed by hand.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/mesh/geometry/geometry_test_cases.h"

namespace vst::mesh {
namespace {

using test::box;
using test::corridor;
using test::expect_relative_near;
using test::region;
using test::room;

// Every triangle of a surface lies in the surface's plane (remeshing kept planes planar).
void expect_surfaces_planar(const BoundarySurface& b) {
  std::map<int, std::pair<glm::dvec3, double>> plane;  // surface -> unit normal, offset
  for (std::size_t i = 0; i < b.triangles.size(); ++i) {
    const auto& f = b.triangles[i];
    const glm::dvec3 n = glm::normalize(glm::cross(b.points[f[1]] - b.points[f[0]], b.points[f[2]] - b.points[f[0]]));
    auto [it, created] = plane.try_emplace(b.triangle_surface[i], n, glm::dot(n, b.points[f[0]]));
    EXPECT_GT(glm::dot(n, it->second.first), 1 - 1e-9) << "surface " << b.triangle_surface[i] << " bends";
    for (auto v : f) EXPECT_NEAR(glm::dot(it->second.first, b.points[v]), it->second.second, 1e-12);
  }
}

void expect_sound(const BoundarySurface& b, double volume, double area) {
  ASSERT_FALSE(b.triangles.empty());
  ASSERT_EQ(b.triangle_material.size(), b.triangles.size());
  ASSERT_EQ(b.triangle_region.size(), b.triangles.size());
  ASSERT_EQ(b.triangle_surface.size(), b.triangles.size());
  expect_relative_near(b.exact_volume, volume, 1e-12, "exact volume");
  expect_relative_near(b.exact_area, area, 1e-12, "exact area");
  test::expect_closed_and_oriented(b.triangles);
  // Outward and unchanged by remeshing: divergence volume equals the exact volume, the area
  // vectors of a closed surface cancel, and the area is that of the exact surface.
  expect_relative_near(test::divergence_volume(b.points, b.triangles), volume, 1e-12, "remeshed volume");
  EXPECT_LE(glm::length(test::area_vector_sum(b.points, b.triangles)), 1e-12 * area);
  expect_relative_near(test::total_area(b.points, b.triangles), area, 1e-12, "remeshed area");
  expect_surfaces_planar(b);
}

TEST(Boundary, OneBox) {
  Case c = room({0, 0, 0}, {2, 3, 4});
  const BoundarySurface b = build_boundary(c);
  expect_sound(b, 24.0, 2 * (6 + 8 + 12));
  EXPECT_EQ(1 + *std::max_element(b.triangle_surface.begin(), b.triangle_surface.end()), 6);
  // Remeshed to about surface_edge = patch_size / 2 = 0.25 m.
  double longest = 0, sum = 0;
  int edges = 0;
  for (const auto& f : b.triangles)
    for (int i = 0; i < 3; ++i) {
      const double l = glm::length(b.points[f[i]] - b.points[f[(i + 1) % 3]]);
      longest = std::max(longest, l);
      sum += l;
      ++edges;
    }
  // CGAL splits edges above 4/3 of the target; relaxation afterwards stretches a few a little.
  std::printf("one box: %zu triangles, mean edge %.3f m, longest %.3f m (target 0.25)\n", b.triangles.size(), sum / edges,
              longest);
  EXPECT_LE(longest, 1.5 * 0.25);
  EXPECT_NEAR(sum / edges, 0.25, 0.05);
}

TEST(Boundary, CorridorWithFlushAndSpanningObstructions) {
  // Area: enclosure 2(5*1.2 + 5*2.4 + 1.2*2.4) = 41.76; the beam spanning the width under the
  // ceiling adds 2*1.2*0.3 - 2*0.2*0.3 = 0.6; the cabinet flush with wall and floor adds its
  // front, sides and top minus the covered floor and wall: 1.36 - 0.56 = 0.8; the
  // luminaire touching the ceiling adds its four sides 0.12. Total 43.28 m^2.
  const Case c = corridor(0.5, 0.05, /*exit_sign=*/false);
  const BoundarySurface b = build_boundary(c);
  expect_sound(b, test::kCorridorVolume, test::kCorridorArea);
  // Provenance: each obstruction's exposed faces carry its material.
  EXPECT_NEAR(test::material_area(b, c, "steel"), 0.24 + 0.72, 1e-12);
  EXPECT_NEAR(test::material_area(b, c, "wood"), 1.36, 1e-12);
  EXPECT_NEAR(test::material_area(b, c, "lamp"), 0.08 + 0.12, 1e-12);
  EXPECT_NEAR(test::material_area(b, c, "wall"), 41.76 - 0.24 - 0.12 - 0.56 - 0.08, 1e-12);
  for (auto r : b.triangle_region) EXPECT_EQ(r, -1);
}

TEST(Boundary, UnionOfTouchingEnclosures) {
  // Two rooms sharing the plane x = 2: the shared wall disappears. L-shaped second room.
  Case c = room({0, 0, 0}, {2, 2, 2});
  c.enclosures.push_back(box("ANNEX", {2, 0, 0}, {3, 1, 2}, "wood"));
  const BoundarySurface b = build_boundary(c);
  // Area: 24 + 2*(1*1 + 1*2 + 1*2) - 2 * (1*2) = 30.
  expect_sound(b, 8 + 2, 30);
  EXPECT_NEAR(test::material_area(b, c, "wood"), 10 - 2, 1e-12);
}

TEST(Boundary, OverlappingObstructionsWithCoplanarTops) {
  // A = [0.5,1.2]^3 (0.343 m^3), B = [1.0,1.5]x[0.8,1.4]x[0.5,1.2] (0.21 m^3), A∩B = 0.056 m^3.
  // Union surface: footprint 0.71 twice plus perimeter 3.8 times height 0.7 = 4.08 m^2.
  Case c = room({0, 0, 0}, {2, 2, 2});
  c.obstructions.push_back(box("A", {0.5, 0.5, 0.5}, {1.2, 1.2, 1.2}, "steel"));
  c.obstructions.push_back(box("B", {1.0, 0.8, 0.5}, {1.5, 1.4, 1.2}, "wood"));
  const BoundarySurface b = build_boundary(c);
  expect_sound(b, 8 - (0.343 + 0.21 - 0.056), 24 + 4.08);
  EXPECT_NEAR(test::material_area(b, c, "steel") + test::material_area(b, c, "wood"), 4.08, 1e-12);
}

TEST(Boundary, FloatingObstructionGivesASecondShell) {
  Case c = room({0, 0, 0}, {2, 2, 2});
  c.obstructions.push_back(box("CUBE", {0.8, 0.8, 0.8}, {1.2, 1.2, 1.2}, "steel"));
  const BoundarySurface b = build_boundary(c);
  expect_sound(b, 8 - 0.064, 24 + 0.96);
  EXPECT_NEAR(test::material_area(b, c, "steel"), 0.96, 1e-12);
}

TEST(Boundary, ExitSignIsImprintedWithItsExactOutline) {
  const Case c = corridor();
  const BoundarySurface b = build_boundary(c);
  expect_sound(b, test::kCorridorVolume, test::kCorridorArea);
  double sign_area = 0;
  for (std::size_t i = 0; i < b.triangles.size(); ++i) {
    if (b.triangle_region[i] != 0) continue;
    EXPECT_EQ(b.triangle_material[i], c.material_index("exit"));
    const auto& f = b.triangles[i];
    for (auto v : f) {
      EXPECT_EQ(b.points[v].x, 5.0);
      EXPECT_GE(b.points[v].y, 0.4);
      EXPECT_LE(b.points[v].y, 0.9);
      EXPECT_GE(b.points[v].z, 2.1);
      EXPECT_LE(b.points[v].z, 2.3);
    }
    sign_area += 0.5 * glm::length(glm::cross(b.points[f[1]] - b.points[f[0]], b.points[f[2]] - b.points[f[0]]));
  }
  EXPECT_NEAR(sign_area, 0.5 * 0.2, 1e-14);
  EXPECT_NEAR(test::material_area(b, c, "exit"), 0.1, 1e-14);
}

TEST(Boundary, RegionOnAnObstructionFace) {
  // A doorway-like region on the cabinet's front (y = 0.4, normal -y out of the fluid).
  Case c = corridor(0.5, 0.05, false);
  c.surfaces.push_back(region("DOOR", {3.7, 0.4, 0.2}, {3.9, 0.4, 0.8}, "exit"));
  const BoundarySurface b = build_boundary(c);
  EXPECT_NEAR(test::material_area(b, c, "exit"), 0.2 * 0.6, 1e-14);
  EXPECT_NEAR(test::material_area(b, c, "wood"), 1.36 - 0.12, 1e-12);
}

TEST(Boundary, DoorwayTouchingTheFloorAndAWholeWallOpening) {
  // A doorway on the x = 0 wall from the floor up, and the far end wall open as a whole.
  Case c = corridor(0.5, 0.05, false);
  c.surfaces.push_back(region("DOOR", {0, 0.1, 0}, {0, 1.1, 2.0}, "exit"));
  c.surfaces.push_back(region("OPEN_END", {5, 0, 0}, {5, 1.2, 2.4}, "lamp"));
  const BoundarySurface b = build_boundary(c);
  expect_sound(b, test::kCorridorVolume, test::kCorridorArea);
  EXPECT_NEAR(test::material_area(b, c, "exit"), 2.0, 1e-13);
  EXPECT_NEAR(test::material_area(b, c, "lamp"), 0.2 + 1.2 * 2.4, 1e-13);  // luminaire + end wall
  for (std::size_t i = 0; i < b.triangles.size(); ++i)
    if (b.triangle_region[i] == 1) {
      for (auto v : b.triangles[i]) EXPECT_EQ(b.points[v].x, 5.0);
    }
}

TEST(Boundary, OverlappingEnclosures) {
  // [0,2]^3 and [1,3]x[0,1]x[0,1] overlap in [1,2]x[0,1]x[0,1]: volume 8 + 2 - 1 = 9;
  // area: 24 minus the 1 m^2 of the x = 2 wall the annex opens, plus the annex's five faces
  // beyond x = 2 (its end and four sides, 1 m^2 each) = 28.
  Case c = room({0, 0, 0}, {2, 2, 2});
  c.enclosures.push_back(box("ANNEX", {1, 0, 0}, {3, 1, 1}, "wood"));
  const BoundarySurface b = build_boundary(c);
  expect_sound(b, 9, 24 - 1 + 5);
}

TEST(Boundary, RegionOffTheBoundaryIsRejected) {
  Case c = corridor(0.5, 0.05, false);
  c.surfaces.push_back(region("FLOATING_SIGN", {2.5, 0.2, 1.0}, {2.5, 0.6, 1.2}, "exit"));
  const auto [category, message] = test::error_of([&] { build_boundary(c); });
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("FLOATING_SIGN"), std::string::npos) << message;
  EXPECT_NE(message.find("case.toml:20"), std::string::npos) << message;
}

TEST(Boundary, RegionPartlyOffTheBoundaryIsRejected) {
  // Centre on the wall, but it reaches into the cabinet's footprint on the y = 0 wall.
  Case c = corridor(0.5, 0.05, false);
  c.surfaces.push_back(region("POSTER", {3.0, 0, 0.5}, {3.8, 0, 1.5}, "exit"));
  const auto [category, message] = test::error_of([&] { build_boundary(c); });
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("POSTER"), std::string::npos) << message;
  EXPECT_NE(message.find("entirely"), std::string::npos) << message;
}

TEST(Boundary, MalformedRegionsAreRejected) {
  Case thick = corridor(0.5, 0.05, false);
  thick.surfaces.push_back(region("THICK", {4.9, 0.4, 2.1}, {5, 0.9, 2.3}, "exit"));
  EXPECT_NE(test::error_of([&] { build_boundary(thick); }).second.find("THICK"), std::string::npos);
  Case overlap = corridor();
  overlap.surfaces.push_back(region("EXIT_2", {5, 0.8, 2.0}, {5, 1.0, 2.2}, "exit"));
  const auto message = test::error_of([&] { build_boundary(overlap); }).second;
  EXPECT_NE(message.find("EXIT_2"), std::string::npos) << message;
  EXPECT_NE(message.find("overlaps"), std::string::npos) << message;
}

TEST(Boundary, UndefinedMaterialIsACaseFileError) {
  Case c = room({0, 0, 0}, {1, 1, 1});
  c.obstructions.push_back(box("CRATE", {0.2, 0.2, 0}, {0.5, 0.5, 0.3}, "marble"));
  const auto [category, message] = test::error_of([&] { build_boundary(c); });
  EXPECT_EQ(category, ErrorCategory::CaseFile);
  EXPECT_NE(message.find("CRATE"), std::string::npos) << message;
  EXPECT_NE(message.find("marble"), std::string::npos) << message;
}

TEST(Boundary, ImpossibleGeometryIsRejectedNamingTheBox) {
  Case empty = room({0, 0, 0}, {1, 1, 1});
  empty.obstructions.push_back(box("FILL", {-1, -1, -1}, {2, 2, 2}, "steel"));
  auto [category, message] = test::error_of([&] { build_boundary(empty); });
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("FILL"), std::string::npos) << message;

  Case flat = room({0, 0, 0}, {1, 1, 1});
  flat.obstructions.push_back(box("SHEET", {0.2, 0.2, 0.5}, {0.8, 0.8, 0.5}, "steel"));
  std::tie(category, message) = test::error_of([&] { build_boundary(flat); });
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("SHEET"), std::string::npos) << message;

  // Two obstructions touching only along an edge leave a non-manifold fluid boundary.
  Case edge = room({0, 0, 0}, {2, 2, 2});
  edge.obstructions.push_back(box("LEFT", {0.5, 0.5, 0.5}, {1.0, 1.0, 1.5}, "steel"));
  edge.obstructions.push_back(box("RIGHT", {1.0, 1.0, 0.5}, {1.5, 1.5, 1.5}, "steel"));
  std::tie(category, message) = test::error_of([&] { build_boundary(edge); });
  EXPECT_EQ(category, ErrorCategory::Geometry);
  EXPECT_NE(message.find("RIGHT"), std::string::npos) << message;

  Case none = room({0, 0, 0}, {1, 1, 1});
  none.enclosures.clear();
  EXPECT_EQ(test::error_of([&] { build_boundary(none); }).first, ErrorCategory::Geometry);
}

}  // namespace
}  // namespace vst::mesh
