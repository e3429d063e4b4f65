// The watertight tet walker. Method and robustness argument: see tet_walker.h. This file has
// four parts: (1) exact edge sides in ray space, (2) construction and point location,
// (3) the walk kernel (start, step, recovery), (4) the public walk forms.
#include "mesh/field/tet_walker.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::mesh {
namespace {

// ---------------------------------------------------------------------------------------
// (1) Tables and exact edge sides in ray space
// ---------------------------------------------------------------------------------------

// Face i of a tet is opposite vertex i; these orders give normals pointing OUT of a positively
// oriented tet {a,b,c,d} (dot(b-a, cross(c-a, d-a)) > 0). The walker keeps its own table so it
// depends only on the positive orientation of the tets, not on TetMesh::tet_face's order.
constexpr int kOutward[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// For the entry face j and another face k (which contains vertex j): face k's outward order
// rotated to start at j, (j, b, c). The walk needs only b and c.
struct FaceFromVertex {
  int b, c;
};
constexpr auto kFaceFrom = [] {
  std::array<std::array<FaceFromVertex, 4>, 4> table{};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k) {
      if (k == j) continue;
      const int* f = kOutward[k];
      const int r = f[0] == j ? 0 : f[1] == j ? 1 : 2;
      table[j][k] = {f[(r + 1) % 3], f[(r + 2) % 3]};
    }
  return table;
}();

constexpr int kOthers[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

// For the entry face j and the set of vertices i != j whose edge j -> i is on the + side
// (bit i of the mask; every side nonzero): the exit face, the k whose (j, b, c) has b in the
// set and c not; -1 if the three sides agree (no exit: only on a broken mesh).
constexpr auto kExitByMask = [] {
  std::array<std::array<std::int8_t, 16>, 4> table{};
  for (int j = 0; j < 4; ++j)
    for (int mask = 0; mask < 16; ++mask) {
      table[j][mask] = -1;
      for (int k = 0; k < 4; ++k)
        if (k != j && (mask >> kFaceFrom[j][k].b & 1) && !(mask >> kFaceFrom[j][k].c & 1)) table[j][mask] = std::int8_t(k);
    }
  return table;
}();

constexpr double kUnitRoundoff = 0x1p-53;

// Side of the ray relative to the edge p->q: the permuted inner product of their Plücker
// coordinates, which in ray space is det(p, q) = p.x q.y - p.y q.x times a positive factor
// (Platis & Theoharis 2003; Woop et al. 2013). `sign` is exact: a floating-point filter
// (error of the plain evaluation < 3u(|p.x q.y| + |p.y q.x|)), then Kahan's FMA algorithm,
// whose relative error is below 2u (Jeannerod, Louvet & Muller 2013) and which returns 0
// exactly when the determinant is 0. An exact zero (the ray meets the edge's line) is broken
// by simulation of simplicity: the ray is shifted to (eps, eps^2) in ray space, where
// det(p - s, q - s) = det(p, q) - eps (q.y - p.y) + eps^2 (q.x - p.x). Only an edge that
// projects to a point keeps sign 0; the faces around it have no area in ray space.
struct EdgeSide {
  double value;  // the determinant, sign-exact (value 0 with sign +-1 after the tie-break)
  int sign;
};

// The rare case, out of line: Kahan's determinant and the symbolic tie-break.
[[gnu::noinline]] EdgeSide edge_side_exact(const TetWalk::RaySpaceVertex& p, const TetWalk::RaySpaceVertex& q) {
  const double w = p.y * q.x;
  const double e = std::fma(-p.y, q.x, w);  // w - p.y q.x, exactly
  const double f = std::fma(p.x, q.y, -w);
  const double exact = f + e;
  if (exact > 0) return {exact, 1};
  if (exact < 0) return {exact, -1};
  if (q.y != p.y) return {0.0, q.y < p.y ? 1 : -1};
  if (q.x != p.x) return {0.0, q.x > p.x ? 1 : -1};
  return {0.0, 0};
}

inline EdgeSide edge_side(const TetWalk::RaySpaceVertex& p, const TetWalk::RaySpaceVertex& q) {
  const double a = p.x * q.y, b = p.y * q.x;
  const double d = a - b;
  const double bound = 3 * kUnitRoundoff * (std::abs(a) + std::abs(b));
  if (std::abs(d) > bound) return {d, d > 0 ? 1 : -1};
  return edge_side_exact(p, q);
}

// The same, evaluated for the lower vertex index first so that every tet sharing the edge
// gets the same bits (negation is exact). Written with selects: which vertex is lower is
// unpredictable along a walk.
inline EdgeSide oriented_side(const TetWalk::RaySpaceVertex& p, const TetWalk::RaySpaceVertex& q) {
  const bool swapped = q.id < p.id;
  const EdgeSide s = edge_side(swapped ? q : p, swapped ? p : q);
  return {swapped ? -s.value : s.value, swapped ? -s.sign : s.sign};
}

// Distance along the ray of the point where it crosses triangle (a, b, c), from the
// barycentric weights w_a = det(b, c), w_b = det(c, a), w_c = det(a, b) (all >= 0).
double crossing_distance(double wa, double wb, double wc, double ta, double tb, double tc) {
  const double sum = wa + wb + wc;
  if (!(sum > 0)) return std::min({ta, tb, tc});  // unreachable for a face with three + sides
  return (wa * ta + wb * tb + wc * tc) / sum;
}

// Orientation of p against face (a, b, c): det(a - p, b - p, c - p), positive when p is on the
// side the right-hand normal of (a, b, c) points away from.
double orient(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& p) {
  const glm::dvec3 ap = a - p, bp = b - p, cp = c - p;
  return glm::dot(ap, glm::cross(bp, cp));
}

// Per face: the orientation of p computed for the face's vertices in ascending index order
// (so both tets sharing the face get the same bits), and the sign that turns it into "inside
// this tet is positive".
struct FaceOrientation {
  double canonical;
  int parity;
};

FaceOrientation face_orientation(const TetMesh& m, const std::array<std::int32_t, 4>& v, int face, const glm::dvec3& p) {
  int f[3] = {v[kOutward[face][0]], v[kOutward[face][1]], v[kOutward[face][2]]};
  const int inversions = (f[0] > f[1]) + (f[0] > f[2]) + (f[1] > f[2]);
  std::sort(f, f + 3);
  return {orient(m.points[f[0]], m.points[f[1]], m.points[f[2]], p), inversions % 2 == 0 ? 1 : -1};
}

}  // namespace

// ---------------------------------------------------------------------------------------
// (2) Construction and point location
// ---------------------------------------------------------------------------------------

TetWalker::TetWalker(const TetMesh& mesh) : mesh_(mesh) {
  const std::size_t n = mesh.tets.size();
  if (mesh.neighbors.size() != n)
    throw Error(ErrorCategory::Internal, "tet walker: mesh has no connectivity (call build_connectivity)");
  if (n >= (std::size_t(1) << 29)) throw Error(ErrorCategory::Internal, "tet walker: more than 2^29 tets");
  records_.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    records_[t].v = mesh.tets[t];
    for (int i = 0; i < 4; ++i) {
      const std::int32_t nb = mesh.neighbors[t][i];
      if (nb < 0) {
        records_[t].across[i] = nb;
        continue;
      }
      int back = -1;
      for (int j = 0; j < 4; ++j)
        if (mesh.neighbors[nb][j] == std::int32_t(t)) back = j;
      if (back < 0)
        throw Error(ErrorCategory::Internal, "tet walker: neighbour of tet " + std::to_string(t) + " does not point back");
      records_[t].across[i] = 4 * nb + back;
    }
  }
  if (n == 0) return;

  // Bucket grid over the bounding box, one bucket per 4 tets: a tet's box overlaps about 10
  // buckets then (about 40 bytes per tet), ~40 tets per bucket to test. Bucket index along an axis
  // is one monotone function of the coordinate, for tet boxes and query points alike, so a
  // point always falls in a bucket that lists every tet whose box contains it.
  lo_ = glm::dvec3(std::numeric_limits<double>::max());
  hi_ = -lo_;
  for (const auto& q : mesh.tets)
    for (auto id : q) {
      lo_ = glm::min(lo_, mesh.points[id]);
      hi_ = glm::max(hi_, mesh.points[id]);
    }
  length_scale_ = std::max(glm::length(hi_ - lo_), std::numeric_limits<double>::min());
  const glm::dvec3 extent = glm::max(hi_ - lo_, glm::dvec3(1e-3 * length_scale_));
  const double h = std::cbrt(4.0 * extent.x * extent.y * extent.z / double(n));
  for (int a = 0; a < 3; ++a) dims_[a] = int(std::clamp(std::ceil(extent[a] / h), 1.0, 2048.0));
  cell_ = extent / glm::dvec3(dims_);
  const std::size_t num_buckets = std::size_t(dims_.x) * dims_.y * dims_.z;
  auto axis_index = [&](int a, double x) { return std::clamp(int(std::floor((x - lo_[a]) / cell_[a])), 0, dims_[a] - 1); };
  auto for_each_bucket = [&](std::size_t t, auto&& fn) {
    glm::dvec3 blo = mesh.points[mesh.tets[t][0]], bhi = blo;
    for (int i = 1; i < 4; ++i) {
      blo = glm::min(blo, mesh.points[mesh.tets[t][i]]);
      bhi = glm::max(bhi, mesh.points[mesh.tets[t][i]]);
    }
    const glm::ivec3 i0{axis_index(0, blo.x), axis_index(1, blo.y), axis_index(2, blo.z)};
    const glm::ivec3 i1{axis_index(0, bhi.x), axis_index(1, bhi.y), axis_index(2, bhi.z)};
    for (int k = i0.z; k <= i1.z; ++k)
      for (int j = i0.y; j <= i1.y; ++j)
        for (int i = i0.x; i <= i1.x; ++i) fn((std::size_t(k) * dims_.y + j) * dims_.x + i);
  };
  std::vector<std::int64_t> count(num_buckets + 1, 0);
  for (std::size_t t = 0; t < n; ++t) for_each_bucket(t, [&](std::size_t b) { ++count[b + 1]; });
  for (std::size_t b = 0; b < num_buckets; ++b) count[b + 1] += count[b];
  bucket_start_ = count;
  bucket_tets_.resize(std::size_t(count[num_buckets]));
  for (std::size_t t = 0; t < n; ++t)
    for_each_bucket(t, [&](std::size_t b) { bucket_tets_[std::size_t(count[b]++)] = std::int32_t(t); });
}

double TetWalker::mean_tets_per_bucket() const {
  const std::size_t buckets = bucket_start_.empty() ? 0 : bucket_start_.size() - 1;
  return buckets ? double(bucket_tets_.size()) / double(buckets) : 0.0;
}

std::int64_t TetWalker::bucket_of(const glm::dvec3& p) const {
  if (records_.empty()) return -1;
  const double slack = 1e-9 * length_scale_;
  glm::ivec3 i;
  for (int a = 0; a < 3; ++a) {
    if (!(p[a] >= lo_[a] - slack && p[a] <= hi_[a] + slack)) return -1;  // also rejects NaN
    i[a] = std::clamp(int(std::floor((p[a] - lo_[a]) / cell_[a])), 0, dims_[a] - 1);
  }
  return (std::int64_t(i.z) * dims_.y + i.y) * dims_.x + i.x;
}

bool TetWalker::contains(std::int32_t tet, const glm::dvec3& p) const {
  const TetRecord& r = records_[tet];
  for (int i = 0; i < 4; ++i) {
    const FaceOrientation f = face_orientation(mesh_, r.v, i, p);
    const double inside = f.parity * f.canonical;
    if (inside > 0) continue;
    if (f.canonical == 0 && (f.parity > 0 || r.across[i] < 0)) continue;
    return false;
  }
  return true;
}

std::int32_t TetWalker::locate(const glm::dvec3& p) const {
  const std::int64_t b = bucket_of(p);
  if (b < 0) return -1;
  const auto first = bucket_tets_.begin() + bucket_start_[b], last = bucket_tets_.begin() + bucket_start_[b + 1];
  for (auto it = first; it != last; ++it)
    if (contains(*it, p)) return *it;
  // No tet claims p under the exact tie rule: p is on an edge or vertex where rounding left a
  // gap, or just outside the domain. Take the tet with the largest smallest barycentric
  // coordinate, if that is within tolerance.
  constexpr double kBarycentricTolerance = 1e-12;
  std::int32_t best = -1;
  double best_min = -kBarycentricTolerance;
  for (auto it = first; it != last; ++it) {
    double w[4], sum = 0;
    for (int i = 0; i < 4; ++i) {
      const FaceOrientation f = face_orientation(mesh_, records_[*it].v, i, p);
      w[i] = f.parity * f.canonical;
      sum += w[i];
    }
    if (!(sum > 0)) continue;
    const double smallest = *std::min_element(w, w + 4) / sum;
    if (smallest >= best_min) {
      best_min = smallest;
      best = *it;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------
// (3) The walk kernel
// ---------------------------------------------------------------------------------------

void TetWalker::prepare_ray(TetWalk& w, const glm::dvec3& origin, const glm::dvec3& dir, double t_max) const {
  const double len = glm::length(dir);
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.z))
    throw Error(ErrorCategory::Internal, "tet walker: non-finite ray origin");
  if (!(len > 0) || !std::isfinite(len))
    throw Error(ErrorCategory::Internal, "tet walker: zero or non-finite ray direction");
  if (std::isnan(t_max)) throw Error(ErrorCategory::Internal, "tet walker: t_max is NaN");
  w = TetWalk{};
  w.walker_ = this;
  w.origin_ = origin;
  w.dir_ = dir / len;
  // Ray space (Woop et al. 2013): z is the dominant axis of the direction; x, y follow
  // cyclically, swapped when the ray runs towards -z so that det(p, q) keeps its orientation.
  const glm::dvec3 ad = glm::abs(w.dir_);
  w.kz_ = ad.x >= ad.y ? (ad.x >= ad.z ? 0 : 2) : (ad.y >= ad.z ? 1 : 2);
  w.kx_ = (w.kz_ + 1) % 3;
  w.ky_ = (w.kx_ + 1) % 3;
  if (w.dir_[w.kz_] < 0) std::swap(w.kx_, w.ky_);
  w.shear_x_ = w.dir_[w.kx_] / w.dir_[w.kz_];
  w.shear_y_ = w.dir_[w.ky_] / w.dir_[w.kz_];
  w.inv_dz_ = 1.0 / w.dir_[w.kz_];
  w.t_max_ = t_max;
  w.steps_left_ = 4 * std::uint64_t(records_.size()) + 100;
}

// The one place a vertex enters ray space: kept out of line so that every evaluation, in
// every tet, is the same instruction sequence and gives the same bits.
[[gnu::noinline]] void TetWalker::to_ray_space(const TetWalk& w, std::int32_t id, TetWalk::RaySpaceVertex& out) const {
  const glm::dvec3 rel = mesh_.points[id] - w.origin_;
  const double z = rel[w.kz_];
  out.id = id;
  out.x = rel[w.kx_] - w.shear_x_ * z;
  out.y = rel[w.ky_] - w.shear_y_ * z;
  out.t = z * w.inv_dz_;
}

namespace {
// Where the ray crosses one tet: the face it leaves by (all three edge sides +), the face it
// enters by (all -), and their distances. Used where no entry face is known (start, recovery).
struct TetCrossing {
  int exit_local = -1;
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = 0;
};

TetCrossing cross_tet(const std::array<TetWalk::RaySpaceVertex, 4>& v) {
  EdgeSide s[4][4];
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      s[a][b] = oriented_side(v[a], v[b]);
      s[b][a] = {-s[a][b].value, -s[a][b].sign};
    }
  TetCrossing c;
  for (int k = 0; k < 4; ++k) {
    const int a = kOutward[k][0], b = kOutward[k][1], d = kOutward[k][2];
    const EdgeSide ab = s[a][b], bd = s[b][d], da = s[d][a];
    if (ab.sign > 0 && bd.sign > 0 && da.sign > 0 && c.exit_local < 0) {
      c.exit_local = k;
      c.t_out = crossing_distance(bd.value, da.value, ab.value, v[a].t, v[b].t, v[d].t);
    } else if (ab.sign < 0 && bd.sign < 0 && da.sign < 0) {
      c.t_in = crossing_distance(-bd.value, -da.value, -ab.value, v[a].t, v[b].t, v[d].t);
    }
  }
  return c;
}
}  // namespace

// Finds a tet the ray crosses at distance t_target, among those listed in the bucket of the
// ray point there. Exact containment of t_target in [t_in, t_out] is preferred; a tolerance
// of 1e-9 of the length scale covers rounding of points on tet boundaries. Among the
// candidates, the one reaching furthest wins (skips zero-length pieces; deterministic).
bool TetWalker::find_tet_on_ray(TetWalk& w, double t_target) const {
  const std::int64_t b = bucket_of(w.origin_ + t_target * w.dir_);
  if (b < 0) return false;
  const double tol = 1e-9 * (length_scale_ + std::abs(t_target));
  std::int32_t best = -1;
  bool best_exact = false;
  TetCrossing best_crossing;
  std::array<TetWalk::RaySpaceVertex, 4> v, best_v;
  for (auto k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
    const std::int32_t t = bucket_tets_[std::size_t(k)];
    for (int i = 0; i < 4; ++i) to_ray_space(w, records_[t].v[i], v[i]);
    const TetCrossing c = cross_tet(v);
    if (c.exit_local < 0) continue;
    const bool exact = c.t_in <= t_target && c.t_out >= t_target;
    const bool near = c.t_in <= t_target + tol && c.t_out >= t_target - tol;
    if (!near) continue;
    if (best < 0 || (exact && !best_exact) || (exact == best_exact && c.t_out > best_crossing.t_out)) {
      best = t;
      best_exact = exact;
      best_crossing = c;
      best_v = v;
    }
  }
  if (best < 0) return false;
  w.tet_ = best;
  w.verts_ = best_v;
  w.exit_local_ = best_crossing.exit_local;
  w.t_out_ = best_crossing.t_out;
  return true;
}

// First tet of a walk: the given (or located) tet if the ray crosses it at t = 0, otherwise
// a neighbour of the start point that it does cross (a start point on a face, edge or vertex
// may see the symbolically shifted ray pass beside the located tet).
bool TetWalker::enter_first(TetWalk& w, std::int32_t tet) const {
  if (tet >= 0) {
    std::array<TetWalk::RaySpaceVertex, 4> v;
    for (int i = 0; i < 4; ++i) to_ray_space(w, records_[tet].v[i], v[i]);
    const TetCrossing c = cross_tet(v);
    if (c.exit_local >= 0 && c.t_in <= 0 && c.t_out >= 0) {
      w.tet_ = tet;
      w.verts_ = v;
      w.exit_local_ = c.exit_local;
      w.t_out_ = c.t_out;
      return true;
    }
  }
  return find_tet_on_ray(w, 0.0);
}

// One step: from the current tet through its exit face into the neighbour, and the
// neighbour's exit face (Platis & Theoharis 2003, section 3: only the three edges from the
// new vertex need a side test; the entry face's edges are already known to be on the exit
// side for every other face). Returns false when the walk ends (boundary, bound, failure).
bool TetWalker::advance(TetWalk& w) const {
  const std::int32_t across = records_[w.tet_].across[w.exit_local_];
  if (across < 0) {
    w.exit_face_ = -1 - across;
    w.end_ = WalkEnd::Boundary;
    return false;
  }
  if (w.steps_left_-- == 0) {
    w.end_ = WalkEnd::Failed;
    return false;
  }
  const std::int32_t next = across >> 2;
  const int j = across & 3;
  const TetRecord& r = records_[next];

  // Step 1: the shared face's vertices keep their ray-space coordinates; only vertex j is new.
  // (Slot lookup by arithmetic, not branches: the slot is unpredictable. The old tet's
  // opposite vertex is never a vertex of the new tet.)
  std::array<TetWalk::RaySpaceVertex, 4> v;
  for (int i = 0; i < 4; ++i) {
    const std::int32_t id = r.v[i];
    const int slot = (w.verts_[1].id == id) + 2 * (w.verts_[2].id == id) + 3 * (w.verts_[3].id == id);
    v[i] = w.verts_[slot];
  }
  to_ray_space(w, r.v[j], v[j]);

  // Step 2: sides of the ray against the three edges j -> i.
  // (Over a table of the other three vertices: a branch on i == j would mispredict.)
  EdgeSide from_j[4];
  int positive = 0;
  bool any_zero = false;
  for (int n = 0; n < 3; ++n) {
    const int i = kOthers[j][n];
    from_j[i] = oriented_side(v[j], v[i]);
    positive |= (from_j[i].sign > 0) << i;
    any_zero |= from_j[i].sign == 0;
  }

  // Step 3: the exit face (j, b, c) has j->b on the + side and c->j on the + side, i.e. c->j
  // on the - side. An edge that projects to a point (sign 0) bounds no exit face.
  int exit_local = kExitByMask[j][positive];
  if (any_zero) {
    exit_local = -1;
    for (int k = 0; k < 4; ++k) {
      const FaceFromVertex f = kFaceFrom[j][k];
      if (k != j && from_j[f.b].sign > 0 && from_j[f.c].sign < 0) exit_local = k;
    }
  }
  // Step 4: the exit face's third edge b -> c belongs to the entry face, so on a valid mesh it
  // is on the + side; checking it costs nothing (its value is a barycentric weight) and
  // catches a broken mesh (an inverted tet), where the premise of step 3 fails.
  const double t_entry = w.t_last_;
  EdgeSide across_entry{0, 0};
  if (exit_local >= 0) across_entry = oriented_side(v[kFaceFrom[j][exit_local].b], v[kFaceFrom[j][exit_local].c]);
  if (across_entry.sign <= 0) {
    // Step 4b (a broken mesh only): re-locate just past where the ray leaves this tet's
    // vertices' hull (from the full test, whatever the tet's orientation), with growing steps,
    // and resume from the entry distance so that the segments stay contiguous.
    ++w.recoveries_;
    recoveries_.fetch_add(1, std::memory_order_relaxed);
    const TetCrossing hull = cross_tet(v);
    const double resume = hull.exit_local >= 0 ? std::max({t_entry, hull.t_in, hull.t_out}) : t_entry;
    double h = 1e-9 * (length_scale_ + std::abs(resume));
    for (int attempt = 0; attempt < 40; ++attempt, h *= 2)
      if (find_tet_on_ray(w, resume + h) && w.t_out_ > t_entry) {
        w.t0_ = t_entry;
        return true;
      }
    w.end_ = WalkEnd::Failed;
    return false;
  }

  // Step 5: distance from the barycentric weights of the exit face (j, b, c).
  const FaceFromVertex f = kFaceFrom[j][exit_local];
  const double w_j = across_entry.value;
  const double w_b = -from_j[f.c].value;
  const double w_c = from_j[f.b].value;
  // The next step reads the record across the exit face: start loading it now, so that the
  // visitor's work on this segment hides the memory latency (the walk is a pointer chase).
  const std::int32_t ahead = r.across[exit_local];
  if (ahead >= 0) __builtin_prefetch(&records_[std::size_t(ahead >> 2)]);
  w.tet_ = next;
  w.verts_ = v;
  w.exit_local_ = exit_local;
  w.t0_ = t_entry;
  w.t_out_ = crossing_distance(w_j, w_b, w_c, v[j].t, v[f.b].t, v[f.c].t);
  return true;
}

bool TetWalk::next(RaySegment& segment) {
  if (phase_ == Phase::Ended) return false;
  if (phase_ == Phase::Advance && !walker_->advance(*this)) {
    phase_ = Phase::Ended;
    return false;
  }
  const double t1 = std::max(t_out_, t0_);
  if (t1 >= t_max_) {
    segment = {tet_, t0_, t_max_};
    t_last_ = t_max_;
    end_ = WalkEnd::MaxDistance;
    phase_ = Phase::Ended;
    return true;
  }
  segment = {tet_, t0_, t1};
  t_last_ = t1;
  phase_ = Phase::Advance;
  return true;
}

void TetWalk::stop() {
  if (phase_ == Phase::Ended) return;
  end_ = WalkEnd::Visitor;
  phase_ = Phase::Ended;
}

WalkResult TetWalk::result() const {
  WalkResult r;
  r.exit_face = end_ == WalkEnd::Boundary ? exit_face_ : -1;
  r.t_exit = t_last_;
  r.end = end_;
  r.ok = end_ == WalkEnd::Boundary || end_ == WalkEnd::MaxDistance || end_ == WalkEnd::Visitor;
  r.recoveries = recoveries_;
  return r;
}

// ---------------------------------------------------------------------------------------
// (4) Public walk forms
// ---------------------------------------------------------------------------------------

TetWalk TetWalker::start(const glm::dvec3& origin, const glm::dvec3& dir, double t_max, std::int32_t start_tet) const {
  TetWalk w;
  prepare_ray(w, origin, dir, t_max);
  if (start_tet >= 0 && std::size_t(start_tet) >= records_.size())
    throw Error(ErrorCategory::Internal, "tet walker: start tet out of range");
  const std::int32_t first = start_tet >= 0 ? start_tet : locate(origin);
  if (first < 0 && start_tet < 0) return w;  // Outside
  if (t_max <= 0) {
    w.end_ = WalkEnd::MaxDistance;
    return w;
  }
  if (!enter_first(w, first)) return w;  // Outside: the ray cannot enter the domain here
  w.t0_ = 0;
  w.phase_ = TetWalk::Phase::First;
  return w;
}

TetWalk TetWalker::start_from_boundary(std::int32_t b, const glm::dvec3& point, const glm::dvec3& dir, double t_max) const {
  if (b < 0 || std::size_t(b) >= mesh_.boundary_faces.size())
    throw Error(ErrorCategory::Internal, "tet walker: boundary face out of range");
  const std::int32_t tet = mesh_.boundary_face_tet[b];
  int local = 0;
  while (local < 4 && records_[tet].across[local] != -1 - b) ++local;
  if (local == 4) throw Error(ErrorCategory::Internal, "tet walker: boundary face does not match its tet");
  const auto& v = records_[tet].v;
  const glm::dvec3 a = mesh_.points[v[kOutward[local][0]]], p1 = mesh_.points[v[kOutward[local][1]]],
                   p2 = mesh_.points[v[kOutward[local][2]]];
  const glm::dvec3 outward = glm::cross(p1 - a, p2 - a);
  if (!(glm::dot(outward, dir) < 0)) {
    TetWalk w;
    prepare_ray(w, point, dir, t_max);  // still validates the input
    return w;                           // Outside: dir does not point into the fluid
  }
  return start(point, dir, t_max, tet);
}

namespace {
// Runs a started walk to its end, listing every segment (the allocating forms of walk()).
WalkResult collect_segments(TetWalk& w) {
  std::vector<RaySegment> segments;
  RaySegment s;
  while (w.next(s)) segments.push_back(s);
  WalkResult r = w.result();
  r.segments = std::move(segments);
  return r;
}
}  // namespace

WalkResult TetWalker::walk(const glm::dvec3& origin, const glm::dvec3& dir, double t_max, std::int32_t start_tet) const {
  TetWalk w = start(origin, dir, t_max, start_tet);
  return collect_segments(w);
}

WalkResult TetWalker::walk(const glm::dvec3& origin, const glm::dvec3& dir, double t_max, std::int32_t start_tet,
                           const std::function<bool(const RaySegment&)>& visit) const {
  TetWalk w = start(origin, dir, t_max, start_tet);
  return drive(w, visit);
}

WalkResult TetWalker::walk_from_boundary(std::int32_t b, const glm::dvec3& point, const glm::dvec3& dir,
                                         double t_max) const {
  TetWalk w = start_from_boundary(b, point, dir, t_max);
  return collect_segments(w);
}

}  // namespace vst::mesh
