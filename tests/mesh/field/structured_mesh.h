#pragma once
// Test-only tet meshes that need no TetGen: a box minus boxes as a rectilinear grid of cells,
// each split into the 6 tets of the Kuhn (Freudenthal) subdivision (conforming across cells),
// with the cells inside obstruction boxes dropped. Optional random cell widths and jittered
// interior nodes make the mesh irregular while the domain stays exactly the box minus boxes,
// so ray chords are known analytically. Boundary faces get one patch per wall plane.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/tet_mesh.h"

namespace vst::mesh::testing {

struct Box {
  glm::dvec3 lo, hi;
};

struct StructuredDomainOptions {
  glm::ivec3 cells{8, 8, 8};
  glm::dvec3 corner{0};        // enclosure minimum corner, m
  glm::dvec3 size{1, 1, 1};    // enclosure extent, m
  double width_variation = 0;  // s: each cell width drawn in [1 - s, 1 + s] x the mean
  int obstructions = 0;        // random boxes of whole cells removed from the fluid
  std::vector<Box> boxes;      // and these boxes: the cells whose centres they hold are removed
  double node_jitter = 0;      // interior nodes moved by up to this fraction of adjacent widths
  std::uint64_t seed = 1;
};

// A wall plane: axis, coordinate, and the side the fluid lies on (+1: fluid at larger coordinate).
struct WallPlane {
  int axis;
  double coordinate;
  int fluid_side;
  bool operator==(const WallPlane&) const = default;
};

struct StructuredDomain {
  std::array<std::vector<double>, 3> nodes;  // grid node coordinates per axis (before jitter)
  Box enclosure;
  std::vector<Box> obstructions;            // on grid nodes, may overlap or touch walls
  std::vector<std::int32_t> point_of_node;  // (i, j, k) -> mesh point, -1 if unused
  std::vector<WallPlane> patch_planes;      // patch p lies in patch_planes[p]
  TetMesh mesh;

  glm::ivec3 node_dims() const { return {int(nodes[0].size()), int(nodes[1].size()), int(nodes[2].size())}; }
  std::int32_t node_point(int i, int j, int k) const;
  // True if p is in the closed fluid domain (inside the enclosure, not inside an obstruction).
  bool in_fluid(const glm::dvec3& p) const;
};

StructuredDomain make_structured_domain(const StructuredDomainOptions& options);

// Tiny hand-built meshes (connectivity built, one patch): the unit corner tet (0,0,0),
// (1,0,0), (0,1,0), (0,0,1); and that tet plus the tet on its face x + y + z = 1 with apex
// (1,1,1).
TetMesh make_single_tet();
TetMesh make_two_tets();

// Analytic first wall hit of a ray from a point of the closed fluid domain. Obstructions are
// taken closed (a ray touching one stops there) or open (touching does not count); the two
// differ only for rays grazing an obstruction's face, edge or corner. Touching is decided
// with a relative tolerance of 1e-12, so a ray aimed at a corner counts as touching it.
struct WallHit {
  double t = 0;
  std::vector<WallPlane> planes;  // the wall planes through the hit point that the ray leaves by
};
WallHit first_wall_hit(const StructuredDomain& d, const glm::dvec3& origin, const glm::dvec3& dir, bool closed);
// The parts: where the ray leaves the enclosure, and where it enters one box (if it does).
WallHit enclosure_exit(const Box& enclosure, const glm::dvec3& origin, const glm::dvec3& dir);
std::optional<WallHit> box_entry(const Box& box, const glm::dvec3& origin, const glm::dvec3& dir, bool closed);

// Deterministic uniform random numbers (splitmix64), identical on every platform.
class Random {
public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t bits();
  double uniform();  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi);  // [lo, hi]
  glm::dvec3 direction();       // uniform on the unit sphere
  glm::dvec3 point_in(const Box& b);

private:
  std::uint64_t state_;
};

}  // namespace vst::mesh::testing
