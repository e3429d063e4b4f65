// The walker's worst cases: rays exactly through mesh nodes and edges, along grid lines, in
// grid planes and along the Kuhn diagonals (where many Plücker products are exactly zero and
// the tie-break decides), starts on boundary vertices, and a broken mesh that needs recovery.
// None may leak through a wall or loop; each must end at the right wall with the exact chord.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include <glm/geometric.hpp>

#include "mesh/field/tet_walker.h"
#include "tests/mesh/field/structured_mesh.h"
#include "tests/mesh/field/walk_checks.h"

namespace vst::mesh {
namespace {

using testing::Random;
using testing::StructuredDomain;
using testing::StructuredDomainOptions;
using testing::WalkStats;

StructuredDomain grid_domain(std::uint64_t seed, bool uniform, bool jitter) {
  StructuredDomainOptions o;
  Random rng(seed * 31);
  const int n = rng.integer(4, 8);
  o.cells = uniform ? glm::ivec3(n) : glm::ivec3(rng.integer(4, 8), rng.integer(4, 8), rng.integer(4, 8));
  // Equal axes in a uniform grid make the node coordinates identical on every axis, so the
  // diagonal directions pass exactly through nodes.
  o.corner = glm::dvec3(uniform ? -1.0 : rng.uniform(-2, 2));
  o.size = uniform ? glm::dvec3(2.0) : glm::dvec3(rng.uniform(1, 4), rng.uniform(1, 4), rng.uniform(1, 4));
  o.width_variation = uniform ? 0 : 0.4;
  o.obstructions = rng.integer(1, 4);
  o.node_jitter = jitter ? 0.15 : 0;
  o.seed = seed;
  return testing::make_structured_domain(o);
}

glm::dvec3 node_position(const StructuredDomain& d, int i, int j, int k) {
  return {d.nodes[0][i], d.nodes[1][j], d.nodes[2][k]};
}

// A node all of whose eight cells are fluid: a ray may start there in any direction.
bool strictly_interior(const StructuredDomain& d, int i, int j, int k) {
  const glm::ivec3 n = d.node_dims();
  if (i <= 0 || j <= 0 || k <= 0 || i >= n.x - 1 || j >= n.y - 1 || k >= n.z - 1) return false;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const glm::dvec3 centre =
        0.5 * (node_position(d, i - 1 + di, j - 1 + dj, k - 1 + dk) + node_position(d, i + di, j + dj, k + dk));
    if (!d.in_fluid(centre)) return false;
  }
  return true;
}

glm::dvec3 random_fluid_point(const StructuredDomain& d, Random& rng) {
  for (;;) {
    const glm::dvec3 p = rng.point_in(d.enclosure);
    if (d.in_fluid(p)) return p;
  }
}

TEST(TetWalkerDegenerate, RaysAimedExactlyAtNodesAndEdgeMidpoints) {
  WalkStats stats;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const StructuredDomain d = grid_domain(seed, seed % 3 == 0, seed % 2 == 0);
    const TetWalker w(d.mesh);
    Random rng(seed + 1000);
    const TetMesh& m = d.mesh;
    for (std::size_t p = 0; p < m.points.size(); ++p) {
      const glm::dvec3 o = random_fluid_point(d, rng), dir = glm::normalize(m.points[p] - o);
      testing::check_walk(d, w.walk(o, dir), o, dir, stats, "to node " + std::to_string(p));
    }
    for (int i = 0; i < 600; ++i) {
      const auto& tet = m.tets[std::size_t(rng.integer(0, int(m.tets.size()) - 1))];
      const int a = rng.integer(0, 3), b = (a + rng.integer(1, 3)) % 4;
      const glm::dvec3 target = 0.5 * (m.points[tet[a]] + m.points[tet[b]]);
      const glm::dvec3 o = random_fluid_point(d, rng), dir = glm::normalize(target - o);
      testing::check_walk(d, w.walk(o, dir), o, dir, stats, "to edge midpoint " + std::to_string(i));
    }
    EXPECT_EQ(w.recoveries(), 0u);
  }
  std::printf("[ node and edge targets ] %s\n", stats.summary().c_str());
}

TEST(TetWalkerDegenerate, AxisRaysAlongGridLinesFromNodesAndEdgeMidpoints) {
  WalkStats stats;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const StructuredDomain d = grid_domain(seed, seed % 2 == 0, false);
    const TetWalker w(d.mesh);
    const glm::ivec3 n = d.node_dims();
    for (int k = 1; k < n.z - 1; ++k)
      for (int j = 1; j < n.y - 1; ++j)
        for (int i = 1; i < n.x - 1; ++i) {
          if (!strictly_interior(d, i, j, k)) continue;
          const glm::dvec3 node = node_position(d, i, j, k);
          for (int axis = 0; axis < 3; ++axis)
            for (double sign : {1.0, -1.0}) {
              glm::dvec3 dir(0);
              dir[axis] = sign;
              testing::check_walk(d, w.walk(node, dir), node, dir, stats, "grid line from a node");
              // From the midpoint of the grid edge towards the next node (both ends interior).
              glm::ivec3 next{i, j, k};
              next[axis] += int(sign);
              if (!strictly_interior(d, next.x, next.y, next.z)) continue;
              const glm::dvec3 mid = 0.5 * (node + node_position(d, next.x, next.y, next.z));
              testing::check_walk(d, w.walk(mid, dir), mid, dir, stats, "grid line from an edge midpoint");
            }
        }
    EXPECT_EQ(w.recoveries(), 0u);
  }
  EXPECT_GT(stats.rays, 1000u);
  std::printf("[ grid lines ] %s\n", stats.summary().c_str());
}

TEST(TetWalkerDegenerate, RaysInGridPlanesAndAlongKuhnDiagonals) {
  WalkStats stats;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const StructuredDomain d = grid_domain(seed, true, false);
    const TetWalker w(d.mesh);
    Random rng(seed + 77);
    const glm::ivec3 n = d.node_dims();
    for (int k = 1; k < n.z - 1; ++k)
      for (int j = 1; j < n.y - 1; ++j)
        for (int i = 1; i < n.x - 1; ++i) {
          if (!strictly_interior(d, i, j, k)) continue;
          const glm::dvec3 o = node_position(d, i, j, k);
          // Cell diagonals (the Kuhn split's long edges run along (1,1,1)) and face diagonals,
          // every sign: through nodes and along or across tet edges, exactly.
          for (int s = 0; s < 27; ++s) {
            const glm::dvec3 v(s % 3 - 1, (s / 3) % 3 - 1, s / 9 - 1);
            const int nonzero = (v.x != 0) + (v.y != 0) + (v.z != 0);
            if (nonzero < 2) continue;
            const glm::dvec3 dir = glm::normalize(v);
            testing::check_walk(d, w.walk(o, dir), o, dir, stats, "diagonal from a node");
          }
          // A random direction inside each grid plane through the node.
          for (int axis = 0; axis < 3; ++axis) {
            glm::dvec3 dir = rng.direction();
            dir[axis] = 0;
            dir = glm::normalize(dir);
            testing::check_walk(d, w.walk(o, dir), o, dir, stats, "in a grid plane");
          }
        }
    EXPECT_EQ(w.recoveries(), 0u);
  }
  EXPECT_GT(stats.rays, 1000u);
  std::printf("[ grid planes and diagonals ] %s\n", stats.summary().c_str());
}

// Walks that start on a boundary vertex or boundary edge, where the start point lies on many
// tets and the symbolic tie-break must pick the one the ray really enters.
TEST(TetWalkerDegenerate, BoundaryStartsOnVerticesAndEdges) {
  WalkStats stats;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const StructuredDomain d = grid_domain(seed, seed % 2 == 0, seed % 3 == 0);
    const TetMesh& m = d.mesh;
    const TetWalker w(m);
    Random rng(seed + 5);
    // Vertices on a flat part of the wall: all their boundary faces lie in one patch.
    std::vector<std::set<std::int32_t>> patches_at(m.points.size());
    for (std::size_t b = 0; b < m.boundary_faces.size(); ++b)
      for (auto v : m.boundary_faces[b]) patches_at[std::size_t(v)].insert(m.boundary_face_patch[b]);
    for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
      const auto& f = m.boundary_faces[b];
      const int corner = rng.integer(0, 2);
      const std::int32_t v = f[std::size_t(corner)], next = f[std::size_t((corner + 1) % 3)];
      if (patches_at[std::size_t(v)].size() != 1 || patches_at[std::size_t(next)].size() != 1) continue;
      const testing::WallPlane plane = d.patch_planes[std::size_t(m.boundary_face_patch[b])];
      for (const glm::dvec3& p : {m.points[v], 0.5 * (m.points[v] + m.points[next])}) {
        glm::dvec3 dir = rng.direction();
        if (dir[plane.axis] * plane.fluid_side < 0) dir[plane.axis] = -dir[plane.axis];
        testing::check_walk(d, w.walk_from_boundary(std::int32_t(b), p, dir), p, dir, stats, "boundary vertex start");
      }
    }
    EXPECT_EQ(w.recoveries(), 0u);
  }
  EXPECT_GT(stats.rays, 500u);
  std::printf("[ boundary vertex and edge starts ] %s\n", stats.summary().c_str());
}

// Needle and flat tets: cell widths varying 200-fold and a 200:1 enclosure, so tets have
// aspect ratios beyond 1e4 and dihedral angles near 0 and 180 degrees.
TEST(TetWalkerDegenerate, ExtremeAspectRatioTets) {
  WalkStats stats;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    StructuredDomainOptions o;
    o.cells = {12, 5, 9};
    o.size = {10, 0.05, 3};
    o.width_variation = 0.99;
    o.obstructions = 3;
    o.node_jitter = seed % 2 ? 0.1 : 0;
    o.seed = seed;
    const StructuredDomain d = testing::make_structured_domain(o);
    MeshStatistics ms;
    fill_mesh_statistics(d.mesh, ms);
    EXPECT_LT(ms.min_dihedral_deg, 1.0);
    const TetWalker w(d.mesh);
    Random rng(seed + 40);
    for (int i = 0; i < 500; ++i) {
      const glm::dvec3 o1 = random_fluid_point(d, rng), dir1 = rng.direction();
      testing::check_walk(d, w.walk(o1, dir1), o1, dir1, stats, "random ray");
      const glm::dvec3& node = d.mesh.points[std::size_t(rng.integer(0, int(d.mesh.points.size()) - 1))];
      const glm::dvec3 o2 = random_fluid_point(d, rng), dir2 = glm::normalize(node - o2);
      testing::check_walk(d, w.walk(o2, dir2), o2, dir2, stats, "ray to a node");
    }
    EXPECT_EQ(w.recoveries(), 0u);
  }
  std::printf("[ extreme aspect ratios ] %s\n", stats.summary().c_str());
}

// A broken mesh: one tet inverted (its vertex order and face list mirrored, so the topology is
// still consistent). Walks into it find no exit face; they must recover by re-locating, count
// it, and still end at the right wall with the exact chord.
TEST(TetWalkerRecovery, InvertedTetIsPassedByRelocationAndCounted) {
  StructuredDomainOptions o;
  o.cells = {6, 6, 6};
  StructuredDomain d = testing::make_structured_domain(o);
  TetMesh& m = d.mesh;
  const TetWalker reference(m);
  const std::int32_t bad = reference.locate(glm::dvec3(0.51, 0.52, 0.47));
  ASSERT_GE(bad, 0);
  std::swap(m.tets[std::size_t(bad)][2], m.tets[std::size_t(bad)][3]);
  std::swap(m.neighbors[std::size_t(bad)][2], m.neighbors[std::size_t(bad)][3]);
  ASSERT_LT(m.tet_volume(std::size_t(bad)), 0);
  const TetWalker w(m);
  Random rng(1);
  const glm::dvec3 target = m.tet_centroid(std::size_t(bad));
  std::uint64_t recoveries = 0;
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 origin = rng.point_in({glm::dvec3(0.02), glm::dvec3(0.98)});
    if (glm::length(origin - target) < 0.3) continue;
    const glm::dvec3 dir = glm::normalize(target - origin);
    const WalkResult r = w.walk(origin, dir);
    ASSERT_TRUE(r.ok);
    ASSERT_EQ(r.end, WalkEnd::Boundary);
    EXPECT_GE(r.recoveries, 1u);
    recoveries += r.recoveries;
    for (std::size_t s = 1; s < r.segments.size(); ++s) ASSERT_EQ(r.segments[s].t0, r.segments[s - 1].t1);
    const double chord = testing::first_wall_hit(d, origin, dir, true).t;
    EXPECT_NEAR(r.t_exit, chord, 1e-12 * chord);
  }
  EXPECT_GT(recoveries, 0u);
  EXPECT_EQ(w.recoveries(), recoveries);
  EXPECT_EQ(reference.recoveries(), 0u);
}

}  // namespace
}  // namespace vst::mesh
