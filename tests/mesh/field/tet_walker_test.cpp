// The tet walker on tiny hand-built meshes and on random box-minus-boxes domains: exact
// chords, point location, determinism, the walk forms and their edge cases, throughput.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/field/tet_walker.h"
#include "tests/mesh/field/structured_mesh.h"
#include "tests/mesh/field/walk_checks.h"

namespace vst::mesh {
namespace {

using testing::Random;
using testing::StructuredDomain;
using testing::StructuredDomainOptions;

double total_length(const WalkResult& r) {
  double sum = 0;
  for (const auto& s : r.segments) sum += s.t1 - s.t0;
  return sum;
}

// A random domain: random size, cell counts, widths, obstructions, optional node jitter.
StructuredDomain random_domain(std::uint64_t seed, bool jitter) {
  Random rng(seed * 7919);
  StructuredDomainOptions o;
  o.cells = {rng.integer(3, 9), rng.integer(3, 9), rng.integer(3, 9)};
  o.corner = {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
  o.size = {rng.uniform(0.5, 5), rng.uniform(0.5, 5), rng.uniform(0.5, 5)};
  o.width_variation = rng.uniform(0, 0.5);
  o.obstructions = rng.integer(0, 6);
  o.node_jitter = jitter ? 0.15 : 0;
  o.seed = seed;
  return testing::make_structured_domain(o);
}

glm::dvec3 random_fluid_point(const StructuredDomain& d, Random& rng) {
  for (;;) {
    const glm::dvec3 p = rng.point_in(d.enclosure);
    if (d.in_fluid(p)) return p;
  }
}

TEST(TetWalkerHandBuilt, SingleTetRaysLeaveThroughTheFaceTheyHit) {
  const TetMesh m = testing::make_single_tet();
  const TetWalker w(m);
  const glm::dvec3 c(0.1, 0.2, 0.3);
  // +x reaches the slanted face x + y + z = 1 at x = 0.5; -x reaches x = 0 at distance 0.1.
  const WalkResult plus = w.walk(c, {1, 0, 0});
  ASSERT_TRUE(plus.ok);
  ASSERT_EQ(plus.segments.size(), 1u);
  EXPECT_EQ(plus.segments[0].tet, 0);
  EXPECT_NEAR(plus.t_exit, 0.4, 1e-15);
  const auto& slanted = m.boundary_faces[std::size_t(plus.exit_face)];
  for (auto v : slanted) EXPECT_NE(v, 0) << "the slanted face is the one opposite the origin vertex";
  const WalkResult minus = w.walk(c, {-1, 0, 0});
  EXPECT_NEAR(minus.t_exit, 0.1, 1e-15);
  EXPECT_NE(minus.exit_face, plus.exit_face);
  for (auto v : m.boundary_faces[std::size_t(minus.exit_face)]) EXPECT_NE(v, 1) << "x = 0 is opposite vertex 1";
  // Through a vertex and along an edge: from the centroid to vertex 3, and from vertex 0 along the x edge.
  const WalkResult to_vertex = w.walk(c, glm::normalize(glm::dvec3(0, 0, 1) - c));
  ASSERT_TRUE(to_vertex.ok);
  EXPECT_NEAR(to_vertex.t_exit, glm::length(glm::dvec3(0, 0, 1) - c), 1e-15);
  const WalkResult along_edge = w.walk({0, 0, 0}, {1, 0, 0});
  ASSERT_TRUE(along_edge.ok);
  EXPECT_EQ(along_edge.end, WalkEnd::Boundary);
  EXPECT_NEAR(along_edge.t_exit, 1.0, 1e-15);
  EXPECT_EQ(w.locate(c), 0);
  EXPECT_EQ(w.locate({0, 0, 0}), 0);
  EXPECT_EQ(w.locate({0.5, 0.5, 0.5}), -1);
  EXPECT_EQ(w.locate({-1e-6, 0.1, 0.1}), -1);
  EXPECT_EQ(w.recoveries(), 0u);
}

TEST(TetWalkerHandBuilt, TwoTetsShareTheirFaceExactly) {
  const TetMesh m = testing::make_two_tets();
  const TetWalker w(m);
  const glm::dvec3 c0 = m.tet_centroid(0), c1 = m.tet_centroid(1);
  const glm::dvec3 dir = glm::normalize(c1 - c0);
  const WalkResult r = w.walk(c0, dir);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.segments.size(), 2u);
  EXPECT_EQ(r.segments[0].tet, 0);
  EXPECT_EQ(r.segments[1].tet, 1);
  EXPECT_EQ(r.segments[0].t1, r.segments[1].t0);
  // c0 = (1/4)^3, c1 = (1/2)^3: the line x = y = z meets the shared face at 1/3 and leaves
  // tet 1 at its apex (1,1,1).
  EXPECT_NEAR(r.segments[0].t1, std::sqrt(3.0) * (1.0 / 3 - 0.25), 1e-15);
  EXPECT_NEAR(r.t_exit, std::sqrt(3.0) * 0.75, 1e-15);
  EXPECT_EQ(m.boundary_face_tet[std::size_t(r.exit_face)], 1);
  // A point on the shared face belongs to exactly one tet; both sides locate.
  const glm::dvec3 on_face(0.5, 0.25, 0.25);
  EXPECT_NE(w.contains(0, on_face), w.contains(1, on_face));
  EXPECT_GE(w.locate(on_face), 0);
  // Through the shared face's vertex (1,0,0) from tet 0: the ray leaves the domain there.
  const glm::dvec3 v1(1, 0, 0);
  const WalkResult through_vertex = w.walk(c0, glm::normalize(v1 - c0));
  ASSERT_TRUE(through_vertex.ok);
  EXPECT_NEAR(through_vertex.t_exit, glm::length(v1 - c0), 1e-15);
  EXPECT_EQ(w.recoveries(), 0u);
}

TEST(TetWalkerRandomDomains, SegmentLengthsSumToTheExactChord) {
  testing::WalkStats stats;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const StructuredDomain d = random_domain(seed, seed % 2 == 0);
    const TetWalker w(d.mesh);
    Random rng(seed);
    for (int i = 0; i < 400; ++i) {
      const glm::dvec3 o = random_fluid_point(d, rng), dir = rng.direction();
      testing::check_walk(d, w.walk(o, dir), o, dir, stats, "seed " + std::to_string(seed) + " ray " + std::to_string(i));
    }
    EXPECT_EQ(w.recoveries(), 0u);
  }
  std::printf("[ random rays ] %s\n", stats.summary().c_str());
}

TEST(TetWalkerRandomDomains, BoundaryStartsWalkInwardToTheNextWall) {
  testing::WalkStats stats;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const StructuredDomain d = random_domain(seed, true);
    const TetWalker w(d.mesh);
    Random rng(seed + 100);
    for (int i = 0; i < 300; ++i) {
      const auto b = std::int32_t(rng.integer(0, int(d.mesh.boundary_faces.size()) - 1));
      const auto& f = d.mesh.boundary_faces[std::size_t(b)];
      double u = rng.uniform(), v = rng.uniform();
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const glm::dvec3 p = d.mesh.points[f[0]] + u * (d.mesh.points[f[1]] - d.mesh.points[f[0]]) +
          v * (d.mesh.points[f[2]] - d.mesh.points[f[0]]);
      const testing::WallPlane plane = d.patch_planes[std::size_t(d.mesh.boundary_face_patch[std::size_t(b)])];
      glm::dvec3 dir = rng.direction();
      if (dir[plane.axis] * plane.fluid_side < 0) dir[plane.axis] = -dir[plane.axis];
      testing::check_walk(d, w.walk_from_boundary(b, p, dir), p, dir, stats, "boundary start " + std::to_string(i));
      // Pointing out of the fluid is not a walk.
      dir[plane.axis] = -dir[plane.axis];
      EXPECT_EQ(w.walk_from_boundary(b, p, dir).end, WalkEnd::Outside);
    }
  }
  std::printf("[ boundary starts ] %s\n", stats.summary().c_str());
}

TEST(TetWalkerLocate, FindsAContainingTetOrReportsOutside) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const StructuredDomain d = random_domain(seed, seed % 2 == 1);
    const TetWalker w(d.mesh);
    Random rng(seed + 7);
    for (int i = 0; i < 2000; ++i) {
      const glm::dvec3 p = random_fluid_point(d, rng);
      const std::int32_t t = w.locate(p);
      ASSERT_GE(t, 0) << "fluid point not located";
      EXPECT_GE(testing::min_barycentric(d.mesh, t, p), -1e-12);
    }
    // Every mesh node is located, in a tet it is a vertex of (barycentrics within tolerance).
    for (const glm::dvec3& p : d.mesh.points) {
      const std::int32_t t = w.locate(p);
      ASSERT_GE(t, 0);
      EXPECT_GE(testing::min_barycentric(d.mesh, t, p), -1e-12);
    }
    // Outside the enclosure, or well inside an obstruction: -1.
    const glm::dvec3 size = d.enclosure.hi - d.enclosure.lo;
    for (int i = 0; i < 500; ++i) {
      glm::dvec3 p = rng.point_in(d.enclosure);
      const int a = rng.integer(0, 2);
      p[a] = rng.uniform() < 0.5 ? d.enclosure.lo[a] - 1e-6 * size[a] - rng.uniform() * size[a]
                                 : d.enclosure.hi[a] + 1e-6 * size[a] + rng.uniform() * size[a];
      EXPECT_EQ(w.locate(p), -1);
    }
    for (const testing::Box& b : d.obstructions) {
      const glm::dvec3 margin = 1e-6 * (b.hi - b.lo);
      for (int i = 0; i < 50; ++i) {
        const glm::dvec3 p = rng.point_in({b.lo + margin, b.hi - margin});
        EXPECT_EQ(w.locate(p), -1);
      }
    }
  }
}

TEST(TetWalkerLocate, APointOnASharedFaceBelongsToExactlyOneTet) {
  StructuredDomainOptions o;
  o.cells = {4, 4, 4};
  o.node_jitter = 0.15;
  o.width_variation = 0.3;
  const StructuredDomain d = testing::make_structured_domain(o);
  const TetWalker w(d.mesh);
  Random rng(3);
  int faces = 0;
  for (std::size_t t = 0; t < d.mesh.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const std::int32_t n = d.mesh.neighbors[t][i];
      if (n < std::int32_t(t)) continue;  // each interior face once
      const auto f = d.mesh.tet_face(t, i);
      double u = rng.uniform(0.05, 0.9), v = rng.uniform(0.05, 0.9);
      if (u + v > 0.95) u = 0.95 - u, v = 0.95 - v;
      const glm::dvec3 p = d.mesh.points[f[0]] + u * (d.mesh.points[f[1]] - d.mesh.points[f[0]]) +
          v * (d.mesh.points[f[2]] - d.mesh.points[f[0]]);
      int claims = 0;
      for (std::size_t s = 0; s < d.mesh.tets.size(); ++s) claims += w.contains(std::int32_t(s), p);
      EXPECT_EQ(claims, 1) << "face " << i << " of tet " << t;
      ++faces;
    }
  EXPECT_GT(faces, 600);
}

TEST(TetWalkerDeterminism, SameInputSameSegmentsBitForBit) {
  const StructuredDomain d = random_domain(5, true);
  const TetWalker a(d.mesh), b(d.mesh);
  Random rng(11);
  for (int i = 0; i < 300; ++i) {
    const glm::dvec3 o = random_fluid_point(d, rng), dir = rng.direction();
    const WalkResult r1 = a.walk(o, dir), r2 = a.walk(o, dir), r3 = b.walk(o, dir);
    ASSERT_EQ(r1.segments.size(), r2.segments.size());
    ASSERT_EQ(r1.segments.size(), r3.segments.size());
    for (std::size_t s = 0; s < r1.segments.size(); ++s) {
      EXPECT_EQ(r1.segments[s].tet, r3.segments[s].tet);
      EXPECT_EQ(r1.segments[s].t0, r2.segments[s].t0);
      EXPECT_EQ(r1.segments[s].t1, r3.segments[s].t1);
    }
    EXPECT_EQ(r1.exit_face, r3.exit_face);
    EXPECT_EQ(r1.t_exit, r3.t_exit);
  }
  // One walker shared by four threads gives what one thread gives.
  std::vector<glm::dvec3> origins(400), dirs(400);
  for (std::size_t i = 0; i < origins.size(); ++i) origins[i] = random_fluid_point(d, rng), dirs[i] = rng.direction();
  std::vector<double> sequential(origins.size()), parallel(origins.size());
  for (std::size_t i = 0; i < origins.size(); ++i) sequential[i] = a.walk(origins[i], dirs[i]).t_exit;
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (std::size_t i = k; i < origins.size(); i += 4) parallel[i] = a.walk(origins[i], dirs[i]).t_exit;
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(sequential, parallel);
}

TEST(TetWalkerForms, MaxDistanceVisitorsCursorAndBadInput) {
  const StructuredDomain d = random_domain(3, true);
  const TetWalker w(d.mesh);
  Random rng(5);
  const glm::dvec3 o = random_fluid_point(d, rng), dir = rng.direction();
  const WalkResult full = w.walk(o, dir);
  ASSERT_TRUE(full.ok);
  ASSERT_GE(full.segments.size(), 3u);

  const double t_max = 0.4 * full.t_exit;
  const WalkResult part = w.walk(o, dir, t_max);
  EXPECT_EQ(part.end, WalkEnd::MaxDistance);
  EXPECT_EQ(part.exit_face, -1);
  EXPECT_EQ(part.t_exit, t_max);
  EXPECT_EQ(part.segments.back().t1, t_max);
  EXPECT_NEAR(total_length(part), t_max, 1e-14 * t_max);
  EXPECT_TRUE(w.walk(o, dir, 0.0).segments.empty());
  EXPECT_EQ(w.walk(o, dir, 0.0).end, WalkEnd::MaxDistance);

  // Template visitor, std::function visitor and cursor all give the segments of walk().
  std::size_t count = 0;
  const WalkResult visited = w.walk(o, dir, std::numeric_limits<double>::infinity(), -1, [&](const RaySegment& s) {
    EXPECT_EQ(s.t1, full.segments[count].t1);
    ++count;
    return true;
  });
  EXPECT_EQ(count, full.segments.size());
  EXPECT_TRUE(visited.segments.empty());
  EXPECT_EQ(visited.exit_face, full.exit_face);
  const std::function<bool(const RaySegment&)> stop_after_two = [n = 0](const RaySegment&) mutable { return ++n < 2; };
  const WalkResult stopped = w.walk(o, dir, std::numeric_limits<double>::infinity(), -1, stop_after_two);
  EXPECT_EQ(stopped.end, WalkEnd::Visitor);
  EXPECT_TRUE(stopped.ok);
  EXPECT_EQ(stopped.t_exit, full.segments[1].t1);
  TetWalk cursor = w.start(o, dir);
  RaySegment s;
  std::size_t i = 0;
  while (cursor.next(s)) EXPECT_EQ(s.tet, full.segments[i++].tet);
  EXPECT_EQ(i, full.segments.size());
  EXPECT_EQ(cursor.result().end, WalkEnd::Boundary);

  // A start tet that holds the origin gives the same walk; a wrong one is corrected.
  const std::int32_t t = w.locate(o);
  EXPECT_EQ(w.walk(o, dir, std::numeric_limits<double>::infinity(), t).segments.size(), full.segments.size());
  const std::int32_t wrong = t == 0 ? 1 : 0;
  EXPECT_EQ(w.walk(o, dir, std::numeric_limits<double>::infinity(), wrong).t_exit, full.t_exit);

  // Outside the domain: ok = false. A zero or non-finite direction is a caller bug.
  const WalkResult outside = w.walk(d.enclosure.hi + glm::dvec3(1), dir);
  EXPECT_FALSE(outside.ok);
  EXPECT_EQ(outside.end, WalkEnd::Outside);
  EXPECT_TRUE(outside.segments.empty());
  EXPECT_THROW(w.walk(o, glm::dvec3(0)), vst::Error);
  EXPECT_THROW(w.walk(o, glm::dvec3(std::nan(""), 0, 1)), vst::Error);
  EXPECT_THROW(w.walk(glm::dvec3(std::numeric_limits<double>::infinity()), dir), vst::Error);
  EXPECT_THROW(w.walk(o, dir, std::nan("")), vst::Error);
}

// About 1e5 tets, random widths, jittered nodes, a few obstructions: rays per second with the
// allocation-free visitor form. Every 50th ray's chord is checked against the analytic one.
TEST(TetWalkerThroughput, RaysPerSecondOnAHundredThousandTets) {
  StructuredDomainOptions o;
  o.cells = {26, 26, 25};
  o.size = {10, 6, 3};
  o.width_variation = 0.3;
  o.node_jitter = 0.15;
  o.obstructions = 4;
  o.seed = 42;
  const StructuredDomain d = testing::make_structured_domain(o);
  const auto t_build0 = std::chrono::steady_clock::now();
  const TetWalker w(d.mesh);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build0).count();
  Random rng(9);
  const int rays = 100000;
  std::vector<glm::dvec3> origins(rays), dirs(rays);
  for (int i = 0; i < rays; ++i) origins[i] = random_fluid_point(d, rng), dirs[i] = rng.direction();
  std::vector<std::int32_t> starts(rays);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < rays; ++i) starts[i] = w.locate(origins[i]);
  const auto t1 = std::chrono::steady_clock::now();
  std::size_t segments = 0, failures = 0;
  double sum = 0;
  for (int i = 0; i < rays; ++i) {
    const WalkResult r =
        w.walk(origins[i], dirs[i], std::numeric_limits<double>::infinity(), starts[i], [&](const RaySegment& s) {
          ++segments;
          sum += s.t1 - s.t0;
          return true;
        });
    failures += r.end != WalkEnd::Boundary;
    if (i % 50 == 0) {
      const double chord = testing::first_wall_hit(d, origins[i], dirs[i], true).t;
      EXPECT_NEAR(r.t_exit, chord, 1e-12 * std::max(chord, 1.0));
    }
  }
  const auto t2 = std::chrono::steady_clock::now();
  const double locate_s = std::chrono::duration<double>(t1 - t0).count();
  const double walk_s = std::chrono::duration<double>(t2 - t1).count();
  EXPECT_EQ(failures, 0u);
  EXPECT_EQ(w.recoveries(), 0u);
  EXPECT_GT(sum, 0);
  std::printf(
      "[ throughput ] %zu tets, walker build %.3f s, %.1f tets/bucket; locate %.0f points/s; "
      "walk %.0f rays/s, %.3g tets/s (%.1f tets/ray), one thread\n",
      d.mesh.tets.size(), build_s, w.mean_tets_per_bucket(), rays / locate_s, rays / walk_s, double(segments) / walk_s,
      double(segments) / rays);
}

}  // namespace
}  // namespace vst::mesh
