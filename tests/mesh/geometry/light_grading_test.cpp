// Wall grading near point-like lights (mesh/geometry/light_grading.h): the size rule, the
// nearest point on a triangle, the boundary's longest-edge bisection (closed, exact, angles
// kept) and the graded patches.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>

#include "mesh/geometry/light_grading.h"
#include "mesh/geometry/tetrahedralise.h"
#include "tests/mesh/geometry/geometry_test_cases.h"

namespace vst::mesh {
namespace {

LightGrading one_light(glm::dvec3 position, double g, double floor_size,
                       std::function<double(const glm::dvec3&)> relative = nullptr) {
  LightGrading lg;
  lg.lights.push_back({"lamp", position, std::move(relative)});
  lg.grading = g;
  lg.floor_size = floor_size;
  return lg;
}

double min_angle(const BoundarySurface& s) {
  double smallest = M_PI;
  for (const auto& t : s.triangles)
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3 a = s.points[t[i]], b = s.points[t[(i + 1) % 3]], c = s.points[t[(i + 2) % 3]];
      smallest = std::min(smallest, std::acos(std::clamp(glm::dot(glm::normalize(b - a), glm::normalize(c - a)), -1.0, 1.0)));
    }
  return smallest;
}

TEST(LightGrading, AllowedSizeIsTheSolidAngleRule) {
  // A floor (outward normal -z) under an isotropic light 0.1 m above it: s = g d / sqrt(cos).
  const LightGrading lg = one_light({0, 0, 0.1}, 0.35, 0.01);
  const glm::dvec3 down(0, 0, -1);
  auto at = [](glm::dvec3 p) { return [p](const glm::dvec3&) { return p; }; };
  EXPECT_NEAR(lg.allowed_size(at({0, 0, 0}), down), 0.35 * 0.1, 1e-15);
  const double d = std::sqrt(0.01 + 0.09), cos_theta = 0.1 / d;
  EXPECT_NEAR(lg.allowed_size(at({0.3, 0, 0}), down), 0.35 * d / std::sqrt(cos_theta), 1e-15);
  // The same wall seen from behind (normal +z: the light is inside the solid) is not refined.
  EXPECT_EQ(lg.allowed_size(at({0, 0, 0}), -down), std::numeric_limits<double>::infinity());
  // A luminaire that emits nothing towards the wall (a downlight seen from its ceiling).
  const LightGrading dark = one_light({0, 0, 0.1}, 0.35, 0.01, [](const glm::dvec3& w) { return w.z < 0 ? 0.0 : 3.0; });
  EXPECT_EQ(dark.allowed_size(at({0, 0, 0}), down), std::numeric_limits<double>::infinity());
  // ... and one that emits three times its mean intensity towards it: sqrt(3) smaller.
  const LightGrading bright = one_light({0, 0, 0.1}, 0.35, 0.01, [](const glm::dvec3& w) { return w.z < 0 ? 3.0 : 0.0; });
  EXPECT_NEAR(bright.allowed_size(at({0, 0, 0}), down), 0.35 * 0.1 / std::sqrt(3.0), 1e-15);
  // The floor stops the split; grading 0 switches it off.
  EXPECT_FALSE(lg.must_split(0.01, at({0, 0, 0}), down));
  EXPECT_TRUE(lg.must_split(0.04, at({0, 0, 0}), down));
  EXPECT_FALSE(one_light({0, 0, 0.1}, 0, 0.01).must_split(1.0, at({0, 0, 0}), down));
}

TEST(LightGrading, ClosestPointOnTriangleMatchesDenseSampling) {
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0.2, 0.8, 0.1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  for (int k = 0; k < 200; ++k) {
    const glm::dvec3 p(u(rng), u(rng), u(rng));
    const double d = glm::length(closest_point_on_triangle(p, a, b, c) - p);
    double best = std::numeric_limits<double>::infinity();
    const int n = 300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const glm::dvec3 q = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        best = std::min(best, glm::length(q - p));
      }
    EXPECT_LE(d, best + 1e-12) << "point " << k;
    EXPECT_GE(d, best - 5e-3) << "point " << k;  // the sampling's own resolution
  }
}

TEST(LightGrading, BisectionKeepsTheBoundaryExactAndMeetsTheRule) {
  // The Cycles scene's geometry: a 5 x 1.2 x 2.4 m corridor, a lamp 0.1 m under the ceiling.
  Case c = test::room({0, 0, 0}, {5, 1.2, 2.4}, 0.5);
  BoundarySurface s = build_boundary(c);
  const BoundarySurface before = s;
  const LightGrading lg = one_light({2.0, 0.6, 2.3}, 0.35, 0.5 / 16);
  const std::size_t bisections = refine_boundary_near_lights(s, lg);
  std::printf("bisections %zu, triangles %zu -> %zu, min angle %.2f -> %.2f deg\n", bisections, before.triangles.size(),
              s.triangles.size(), min_angle(before) * 180 / M_PI, min_angle(s) * 180 / M_PI);
  EXPECT_GT(bisections, 100u);
  EXPECT_EQ(s.triangles.size(), before.triangles.size() + 2 * bisections);  // each bisection splits two faces
  ASSERT_EQ(s.triangle_surface.size(), s.triangles.size());
  ASSERT_EQ(s.triangle_material.size(), s.triangles.size());
  ASSERT_EQ(s.triangle_region.size(), s.triangles.size());
  test::expect_closed_and_oriented(s.triangles);
  test::expect_relative_near(test::divergence_volume(s.points, s.triangles), 5 * 1.2 * 2.4, 1e-12, "volume");
  test::expect_relative_near(test::total_area(s.points, s.triangles), test::total_area(before.points, before.triangles),
                             1e-12, "area");
  // Rivara: no angle below half the smallest before.
  EXPECT_GE(min_angle(s), 0.5 * min_angle(before) - 1e-12);
  // Every triangle meets the rule, and the ones at the ceiling's foot point are at the floor.
  double foot_edge = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& v = s.triangles[t];
    const glm::dvec3 a = s.points[v[0]], b = s.points[v[1]], cc = s.points[v[2]];
    const double edge = std::max({glm::length(b - a), glm::length(cc - b), glm::length(a - cc)});
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, cc - a));
    EXPECT_FALSE(lg.must_split(edge, [&](const glm::dvec3& l) { return closest_point_on_triangle(l, a, b, cc); }, n))
        << "triangle " << t << " edge " << edge;
    const glm::dvec3 mid = (a + b + cc) / 3.0;
    if (std::abs(mid.z - 2.4) < 1e-12 && glm::length(glm::dvec3(mid.x - 2.0, mid.y - 0.6, 0)) < 0.02)
      foot_edge = std::max(foot_edge, edge);
  }
  EXPECT_GT(foot_edge, 0);
  EXPECT_LE(foot_edge, 0.035 + 1e-12);
  // Far from the lamp the triangles are untouched: the floor at x > 4 keeps its edges.
  auto long_floor_edges = [](const BoundarySurface& b) {
    int n = 0;
    for (const auto& t : b.triangles) {
      const glm::dvec3 m = (b.points[t[0]] + b.points[t[1]] + b.points[t[2]]) / 3.0;
      if (m.z < 1e-12 && m.x > 4.2) ++n;
    }
    return n;
  };
  EXPECT_EQ(long_floor_edges(s), long_floor_edges(before));
  // Without grading nothing changes.
  BoundarySurface same = before;
  EXPECT_EQ(refine_boundary_near_lights(same, one_light({2.0, 0.6, 2.3}, 0, 0.03)), 0u);
  EXPECT_EQ(same.triangles, before.triangles);
}

TEST(LightGrading, PatchesShrinkTowardsTheLampAndStillPartitionTheWalls) {
  Case c = test::room({0, 0, 0}, {5, 1.2, 2.4}, 0.5);
  BoundarySurface s = build_boundary(c);
  const LightGrading lg = one_light({2.0, 0.6, 2.3}, 0.35, 0.5 / 16);
  refine_boundary_near_lights(s, lg);
  TetMesh plain = tetrahedralise(s, c.mesh);
  TetMesh graded = plain;
  build_patches(plain, s, c);
  build_patches(graded, s, c, lg);
  std::printf("patches: %zu plain, %zu graded\n", plain.patches.size(), graded.patches.size());
  EXPECT_GT(graded.patches.size(), plain.patches.size() + 50);
  double total = 0;
  for (const Patch& p : graded.patches) total += p.area;
  test::expect_relative_near(total, 2 * (5 * 1.2 + 5 * 2.4 + 1.2 * 2.4), 1e-9, "patch area sum");
  // The ceiling patch over the lamp holds the foot point's cell: about (g h)^2 = 0.035^2, far
  // below the 0.25 m^2 of a plain patch; every patch's extent meets the rule within one
  // triangle (patches follow the faces' centroids, so their outline is a staircase).
  double foot_area = 0;
  for (const Patch& p : graded.patches)
    if (std::abs(p.centroid.z - 2.4) < 1e-9 && glm::length(glm::dvec3(p.centroid.x - 2.0, p.centroid.y - 0.6, 0)) < 0.05)
      foot_area = std::max(foot_area, p.area);
  EXPECT_GT(foot_area, 0);
  EXPECT_LT(foot_area, 4 * 0.035 * 0.035);
  // Patches far from the lamp keep the plain size: the floor's patches at x > 4.5.
  int far_graded = 0, far_plain = 0;
  for (const Patch& p : graded.patches) far_graded += p.centroid.z < 1e-9 && p.centroid.x > 4.5;
  for (const Patch& p : plain.patches) far_plain += p.centroid.z < 1e-9 && p.centroid.x > 4.5;
  EXPECT_EQ(far_graded, far_plain);
}

}  // namespace
}  // namespace vst::mesh
