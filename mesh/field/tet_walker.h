#pragma once
// The watertight tet walker: the workhorse of every later stage. From a point and a direction
// it lists the tets a ray crosses, in order, with entry and exit distances, and the boundary
// face where the ray leaves the domain.
//
// Method (Platis & Theoharis 2003, "Fast ray-tetrahedron intersection using Plücker
// coordinates"): the side on which the ray passes each tet edge is the sign of the permuted
// inner product of the ray's and the edge's Plücker coordinates. The products are evaluated in
// ray space (origin at the ray origin, axes sheared so the ray is the z axis, as in Woop,
// Benthin & Wald 2013, "Watertight ray/triangle intersection"), where the product of the ray
// with edge p->q is the 2D determinant p.x*q.y - p.y*q.x, up to a positive factor.
//
// Robustness:
// - Each vertex is taken to ray space by one function, so it has one set of coordinates for
//   the whole walk; each edge's product is evaluated in one canonical orientation (lower vertex
//   index first, negated for the other), so two tets sharing an edge get the same value bit
//   for bit: no ray leaks through a shared edge or vertex.
// - Beyond that, the signs are exact for those ray-space coordinates (floating-point filter,
//   then Kahan's FMA determinant, whose relative error is below 2u), and an exactly zero
//   product (the ray through an edge or vertex) takes the sign of a symbolic shift of the ray
//   by (eps, eps^2) in ray space (simulation of simplicity). The signs are then those of one
//   real line in general position against one real planar configuration, so a tet entered
//   through a face has exactly one exit face: the walk cannot stall or branch, and needs no
//   tolerance.
// - A step bound (4 x tets + 100) ends every walk; a tet without an exit face (only a broken
//   mesh, e.g. an inverted tet, can cause one) is passed by re-locating slightly further along
//   the ray, and counted (recoveries()).
//
// Conventions: distances t are along the unit direction (dir is normalised), from the origin.
// Segments are contiguous (t1 of one is t0 of the next, bit for bit), monotone (t0 <= t1) and
// start at t = 0; a segment may have zero length where the ray crosses a tet only at an edge
// or vertex. A non-finite origin or direction, a zero direction or a NaN t_max is a caller bug
// and throws vst::Error(Internal); t_max <= 0 from a point inside gives an empty walk (ok,
// end = MaxDistance). Cost: one 32-byte record, one vertex and four 2D determinants per tet
// crossed; point location tests ~40 tets (a bucket) with orientation predicates.
// Thread safety: every const member may be called from many threads at once.
#include <array>
#include <atomic>
#include <concepts>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/tet_mesh.h"

namespace vst::mesh {

struct RaySegment {
  std::int32_t tet;
  double t0, t1;  // distances along the unit direction, m; t0 <= t1
};

enum class WalkEnd : std::uint8_t {
  Boundary,     // left the domain through boundary face exit_face at t_exit
  MaxDistance,  // reached t_max inside the domain (t_exit = t_max)
  Visitor,      // the visitor returned false (t_exit = t1 of that segment)
  Outside,      // the start point is outside the domain, or the ray cannot enter it there
  Failed        // step bound hit or a recovery failed: a broken mesh (never on a valid one)
};

struct WalkResult {
  std::vector<RaySegment> segments;  // empty for the visitor forms
  std::int32_t exit_face = -1;       // boundary face index where the ray leaves (-1: did not leave)
  double t_exit = 0;                 // m, where the walk ended (boundary hit, t_max or visitor stop)
  bool ok = false;                   // false for Outside and Failed
  WalkEnd end = WalkEnd::Outside;
  std::uint32_t recoveries = 0;  // re-locations this walk needed (0 on a valid mesh)
};

class TetWalker;

// The state of one walk, allocation-free and reusable: TetWalker::start() fills it and
// next() yields the segments one at a time. Use it where a visitor lambda does not fit (e.g.
// to interleave several rays).
class TetWalk {
public:
  // Writes the next segment and returns true, or returns false when the walk has ended.
  bool next(RaySegment& segment);
  // Ends the walk at the last segment returned (end = Visitor).
  void stop();
  // How the walk ended (or stands); segments are never filled in here.
  WalkResult result() const;
  bool ended() const { return phase_ == Phase::Ended; }

  // A mesh vertex in ray space.
  struct RaySpaceVertex {
    std::int32_t id;
    double x, y;  // sheared coordinates, the ray at x = y = 0
    double t;     // distance along the ray of the vertex's projection onto it
  };

private:
  friend class TetWalker;
  enum class Phase : std::uint8_t { First, Advance, Ended };

  const TetWalker* walker_ = nullptr;
  // The ray in ray space (Woop et al. 2013): axis permutation and shear.
  glm::dvec3 origin_{0}, dir_{0};
  int kx_ = 0, ky_ = 1, kz_ = 2;
  double shear_x_ = 0, shear_y_ = 0, inv_dz_ = 1;
  double t_max_ = 0;
  // Current tet, its vertices in ray space (local order), the exit face chosen in it.
  std::int32_t tet_ = -1;
  std::array<RaySpaceVertex, 4> verts_{};
  int exit_local_ = -1;
  double t0_ = 0, t_out_ = 0, t_last_ = 0;
  std::uint64_t steps_left_ = 0;
  std::uint32_t recoveries_ = 0;
  std::int32_t exit_face_ = -1;
  WalkEnd end_ = WalkEnd::Outside;
  Phase phase_ = Phase::Ended;
};

class TetWalker {
public:
  // Builds the walker's compact topology and its point-location grid. The mesh must outlive
  // the walker and stay unchanged.
  explicit TetWalker(const TetMesh& mesh);

  // Tet containing p, or -1 if p is outside the fluid domain. A point on a face shared by two
  // tets goes to exactly one of them (contains()); points on edges or vertices, and points
  // within a relative barycentric tolerance of 1e-12 of the domain, go to the closest tet.
  std::int32_t locate(const glm::dvec3& p) const;

  // Inside test with the tie rule of locate(): each face's orientation predicate is evaluated
  // for its vertices in ascending index order (bit-identical in both tets that share it); an
  // exact zero counts for the tet on the positive side, and on a boundary face for its tet.
  bool contains(std::int32_t tet, const glm::dvec3& p) const;

  // Walks from `origin` along `dir` (normalised internally) up to distance t_max.
  // start_tet (if >= 0) should contain origin; otherwise (or if it does not) it is located.
  WalkResult walk(const glm::dvec3& origin, const glm::dvec3& dir, double t_max = std::numeric_limits<double>::infinity(),
                  std::int32_t start_tet = -1) const;

  // Allocation-free form: visit(segment) returns false to stop early. Returns like walk()
  // without the segment list. The template avoids std::function in the inner loop.
  template <class Visit>
  requires std::predicate<Visit&, const RaySegment&> WalkResult walk(const glm::dvec3& origin, const glm::dvec3& dir,
                                                                     double t_max, std::int32_t start_tet, Visit&& visit)
  const {
    TetWalk w = start(origin, dir, t_max, start_tet);
    return drive(w, visit);
  }
  WalkResult walk(const glm::dvec3& origin, const glm::dvec3& dir, double t_max, std::int32_t start_tet,
                  const std::function<bool(const RaySegment&)>& visit) const;

  // Starts a walk on boundary face b going inward (shadow rays and rays from patches). The
  // point should lie on face b; a dir that does not point into the fluid gives Outside.
  WalkResult walk_from_boundary(std::int32_t b, const glm::dvec3& point, const glm::dvec3& dir,
                                double t_max = std::numeric_limits<double>::infinity()) const;
  template <class Visit>
  requires std::predicate<Visit&, const RaySegment&> WalkResult walk_from_boundary(std::int32_t b, const glm::dvec3& point,
                                                                                   const glm::dvec3& dir, double t_max,
                                                                                   Visit&& visit)
  const {
    TetWalk w = start_from_boundary(b, point, dir, t_max);
    return drive(w, visit);
  }

  // The cursor forms behind walk() and walk_from_boundary().
  TetWalk start(const glm::dvec3& origin, const glm::dvec3& dir, double t_max = std::numeric_limits<double>::infinity(),
                std::int32_t start_tet = -1) const;
  TetWalk start_from_boundary(std::int32_t b, const glm::dvec3& point, const glm::dvec3& dir,
                              double t_max = std::numeric_limits<double>::infinity()) const;

  const TetMesh& mesh() const { return mesh_; }
  // Re-locations needed by all walks so far (a valid mesh needs none).
  std::uint64_t recoveries() const { return recoveries_.load(std::memory_order_relaxed); }
  // Mean number of tets listed per point-location bucket (a tuning figure for the log).
  double mean_tets_per_bucket() const;

private:
  friend class TetWalk;
  // One cache line holds two of these: the walk reads one per step.
  struct alignas(32) TetRecord {
    std::array<std::int32_t, 4> v;
    // Across face i: 4 * neighbour + (neighbour's local face back to this tet), or -1 - b for
    // boundary face b.
    std::array<std::int32_t, 4> across;
  };

  template <class Visit>
  static WalkResult drive(TetWalk& w, Visit& visit) {
    RaySegment s;
    while (w.next(s))
      if (!visit(s)) {
        w.stop();
        break;
      }
    return w.result();
  }

  void prepare_ray(TetWalk& w, const glm::dvec3& origin, const glm::dvec3& dir, double t_max) const;
  void to_ray_space(const TetWalk& w, std::int32_t id, TetWalk::RaySpaceVertex& out) const;
  bool enter_first(TetWalk& w, std::int32_t tet) const;
  bool find_tet_on_ray(TetWalk& w, double t_target) const;
  bool advance(TetWalk& w) const;
  std::int64_t bucket_of(const glm::dvec3& p) const;

  const TetMesh& mesh_;
  std::vector<TetRecord> records_;
  // Point location: uniform grid of buckets listing the tets whose bounding box overlaps.
  glm::dvec3 lo_{0}, hi_{0}, cell_{1};
  glm::ivec3 dims_{0};
  std::vector<std::int64_t> bucket_start_;
  std::vector<std::int32_t> bucket_tets_;
  double length_scale_ = 1;  // bounding-box diagonal, m
  mutable std::atomic<std::uint64_t> recoveries_{0};
};

}  // namespace vst::mesh
