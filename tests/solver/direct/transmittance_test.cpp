// Shadow rays: exact piecewise Beer-Lambert, blocking by obstructions, targets on walls.
#include "solver/direct/transmittance.h"

#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "tests/solver/direct/scenes.h"

using namespace vst;
using namespace vst::direct;
using direct::testing::box_mesh;

namespace {
const mesh::testing::Box kRoom{{0, 0, 0}, {4, 4, 3}};
const mesh::testing::Box kPillar{{1.5, 1.5, 0.0}, {2.5, 2.5, 1.5}};

bool in_pillar(const glm::dvec3& p) {
  return p.x > kPillar.lo.x && p.x < kPillar.hi.x && p.y > kPillar.lo.y && p.y < kPillar.hi.y && p.z < kPillar.hi.z;
}
// Overlap length (parameter units of p -> q) of the segment with the open pillar; < 0 if apart.
double pillar_overlap(const glm::dvec3& p, const glm::dvec3& q) {
  double t0 = 0, t1 = 1;
  for (int a = 0; a < 3; ++a) {
    const double d = q[a] - p[a];
    double ta = (kPillar.lo[a] - p[a]) / d, tb = (kPillar.hi[a] - p[a]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 - t0;
}
// Length of the part of segment p -> q with x < 2.
double length_below_x2(const glm::dvec3& p, const glm::dvec3& q) {
  const double d = glm::length(q - p);
  if ((p.x < 2) == (q.x < 2)) return p.x < 2 ? d : 0.0;
  const double f = (2 - p.x) / (q.x - p.x);
  return p.x < 2 ? f * d : (1 - f) * d;
}
}  // namespace

TEST(Transmittance, PiecewiseConstantBeerLambertIsExact) {
  const mesh::TetMesh m = box_mesh({8, 8, 6}, kRoom.lo, kRoom.hi - kRoom.lo, {}, 0.0);
  const mesh::TetWalker walker(m);
  // Two media split at the node plane x = 2.
  const double b1 = 0.4, b2 = 1.3;
  std::vector<double> k(m.num_tets()), s(m.num_tets());
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const double beta = m.tet_centroid(t).x < 2 ? b1 : b2;
    k[t] = 0.6 * beta;
    s[t] = 0.4 * beta;
  }
  const MediumOptics medium(1, k, s, {optics::PhaseFunction()});
  const Transmittance tr(walker, medium);
  mesh::testing::Random rng(2);
  for (int i = 0; i < 500; ++i) {
    const glm::dvec3 p = rng.point_in(kRoom), q = rng.point_in(kRoom);
    const double l1 = length_below_x2(p, q), l2 = glm::length(q - p) - l1;
    EXPECT_NEAR(tr(ScenePoint{p, -1, -1}, q)[0], std::exp(-(b1 * l1 + b2 * l2)), 1e-12);
  }
}

TEST(Transmittance, ObstructionBlocksExactlyAndWallTargetsAreReached) {
  const mesh::TetMesh m = box_mesh({8, 8, 6}, kRoom.lo, kRoom.hi - kRoom.lo, {kPillar});
  const mesh::TetWalker walker(m);
  const MediumOptics vacuum = MediumOptics::vacuum(1);
  const MediumOptics smoke = direct::testing::grey_medium(m.num_tets(), 0.5, 0.2);
  for (const MediumOptics* medium : {&vacuum, &smoke}) {
    const Transmittance tr(walker, *medium);
    const double beta = medium->extinction(0, 0);
    // Across the pillar: blocked.
    EXPECT_EQ(tr(ScenePoint{{1.0, 2.0, 0.7}, -1, -1}, {3.0, 2.1, 0.8})[0], 0.0);
    // Over it: free.
    const glm::dvec3 p(1.0, 2.0, 1.7), q(3.0, 2.1, 1.8);
    EXPECT_NEAR(tr(ScenePoint{p, -1, -1}, q)[0], std::exp(-beta * glm::length(q - p)), 1e-12);
    // To a point on the ceiling (a target on the boundary) and on the pillar's top face.
    for (const glm::dvec3 wall : {glm::dvec3(3.3, 0.7, 3.0), glm::dvec3(2.2, 1.8, 1.5), glm::dvec3(4.0, 2.5, 1.0)}) {
      const glm::dvec3 from(0.6, 3.1, 2.2);
      EXPECT_NEAR(tr(ScenePoint{from, -1, -1}, wall)[0], std::exp(-beta * glm::length(wall - from)), 1e-12);
      // Just behind the wall (1e-6 relative, far beyond the tolerance): blocked.
      const glm::dvec3 behind = from + (wall - from) * (1 + 1e-6);
      EXPECT_EQ(tr(ScenePoint{from, -1, -1}, behind)[0], 0.0);
    }
    // Random pairs: blocked exactly when the chord enters the pillar (slab test; grazing skipped).
    mesh::testing::Random rng(9);
    int blocked = 0;
    for (int i = 0; i < 300; ++i) {
      const glm::dvec3 a = rng.point_in(kRoom), b = rng.point_in(kRoom);
      if (in_pillar(a) || in_pillar(b)) continue;
      const double overlap = pillar_overlap(a, b);
      if (std::abs(overlap) < 1e-9) continue;
      const bool hits = overlap > 0;
      const double t = tr(ScenePoint{a, -1, -1}, b)[0];
      if (hits) {
        EXPECT_EQ(t, 0.0);
      } else {
        EXPECT_NEAR(t, std::exp(-beta * glm::length(b - a)), 1e-12);
      }
      blocked += hits;
    }
    EXPECT_GT(blocked, 20);
  }
}

TEST(Transmittance, OpaqueSmokeStopsTheWalk) {
  const mesh::TetMesh m = box_mesh({8, 8, 6}, kRoom.lo, kRoom.hi - kRoom.lo);
  const mesh::TetWalker walker(m);
  const MediumOptics thick = direct::testing::grey_medium(m.num_tets(), 1e4, 0.0);
  const Transmittance tr(walker, thick);
  EXPECT_EQ(tr(ScenePoint{{0.5, 0.5, 0.5}, -1, -1}, {3.5, 3.5, 2.5})[0], 0.0);
  EXPECT_NEAR(tr(ScenePoint{{0.5, 0.5, 0.5}, -1, -1}, {0.5, 0.5, 0.5001})[0], std::exp(-1.0), 1e-9);
}

TEST(Transmittance, ShadowRayThroughput) {
  // 20^3 cells (48000 tets), smoke: rays between random points; the figure goes to the log.
  const mesh::TetMesh m = box_mesh({20, 20, 20}, {0, 0, 0}, {4, 4, 4}, {}, 0.2);
  const mesh::TetWalker walker(m);
  const MediumOptics smoke = direct::testing::grey_medium(m.num_tets(), 0.2, 0.1);
  const Transmittance tr(walker, smoke);
  mesh::testing::Random rng(4);
  const int n = 100000;
  std::vector<std::pair<ScenePoint, glm::dvec3>> rays;
  for (int i = 0; i < n; ++i) {
    const glm::dvec3 p = rng.point_in({{0, 0, 0}, {4, 4, 4}}), q = rng.point_in({{0, 0, 0}, {4, 4, 4}});
    rays.push_back({ScenePoint{p, walker.locate(p), -1}, q});
  }
  double sum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& [p, q] : rays) sum += tr(p, q)[0];
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(sum, 0.0);
  // Tets per ray, counted separately (not timed).
  std::size_t steps = 0;
  for (const auto& [p, q] : rays) {
    const double d = glm::length(q - p.position);
    walker.walk(p.position, (q - p.position) / d, d, p.tet, [&](const mesh::RaySegment&) { return ++steps, true; });
  }
  const double per_ray = double(steps) / n;
  RecordProperty("shadow_rays_per_second", std::to_string(n / sec));
  std::printf("shadow rays: %.3g rays/s on one thread, %.1f tets per ray, %.3g tet steps/s (%zu tets)\n", n / sec, per_ray,
              n * per_ray / sec, m.num_tets());
}
