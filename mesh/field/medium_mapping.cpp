// Conservative mapping of a cell-centred grid field onto tetrahedra by exact overlap volumes.
//
// Geometry: a tet is a convex polyhedron; its intersection with an axis-aligned cell is found
// by splitting it with axis-aligned planes. Each face polygon is clipped Sutherland–Hodgman
// style (Sutherland & Hodgman 1974, "Reentrant polygon clipping"); the points where faces meet
// the plane are collected and sorted by angle into the new cap face, which is convex because
// the polyhedron is. Volumes follow from the divergence theorem,
//   V = (1/3) ∮ (x - r)·n dA = (1/6) Σ_faces Σ_fan det(p0 - r, p_i - r, p_{i+1} - r),
// for any reference point r. A face containing r contributes zero, so choosing r on the last
// cutting plane makes that cap's contribution exactly zero (all its points share r's coordinate
// along the plane normal, so every term of the determinant has a zero factor): the last cap
// never has to be built. The same split serves both the single-box overlap and the mapping.
//
// Mapping: a tet is swept through the grid slab by slab along x (each split yields the piece
// in the current slab and the remainder, so every part is clipped once), each x-piece along y,
// each y-piece along z. Slabs below the first node and above the last are kept too, so the
// pieces of a tet partition it completely (inside cells, solid cells, outside the grid) and
// their sum checks the clipping against the tet's determinant volume.
#include "mesh/field/medium_mapping.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/parallel.h"

namespace vst::mesh {
namespace {

// A convex polyhedron as a list of planar faces; face f's vertices are
// points[begin(f) .. face_end[f]), counter-clockwise seen from outside.
struct Polyhedron {
  std::vector<glm::dvec3> points;
  std::vector<std::uint32_t> face_end;
  void clear() {
    points.clear();
    face_end.clear();
  }
  bool empty() const { return face_end.empty(); }
  std::size_t begin(std::size_t f) const { return f ? face_end[f - 1] : 0; }
  // Closes the face started at `first`; polygons clipped to fewer than 3 points are dropped.
  void close_face(std::size_t first) {
    if (points.size() - first >= 3) face_end.push_back(std::uint32_t(points.size()));
    else points.resize(first);
  }
};

double signed_volume6(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  return glm::dot(b - a, glm::cross(c - a, d - a));
}

// A positively oriented tet (a, b, c, d) has outward faces (b,c,d), (a,c,b), (a,b,d), (a,d,c).
// Negatively oriented input is accepted by swapping c and d.
void make_tet(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d, Polyhedron& p) {
  if (signed_volume6(a, b, c, d) < 0) std::swap(c, d);
  p.points = {b, c, d, a, c, b, a, b, d, a, d, c};
  p.face_end = {3, 6, 9, 12};
}

double volume(const Polyhedron& p, const glm::dvec3& r) {
  double six_v = 0;
  for (std::size_t f = 0; f < p.face_end.size(); ++f) {
    const std::size_t b = p.begin(f), e = p.face_end[f];
    const glm::dvec3 p0 = p.points[b] - r;
    for (std::size_t i = b + 1; i + 1 < e; ++i) six_v += glm::dot(p0, glm::cross(p.points[i] - r, p.points[i + 1] - r));
  }
  return six_v / 6;
}

double volume(const Polyhedron& p) { return p.empty() ? 0.0 : volume(p, p.points[0]); }

struct SplitScratch {
  std::vector<double> dist;
  std::vector<glm::dvec3> cut;
  std::vector<std::pair<double, glm::dvec3>> by_angle;
};

struct SplitResult {
  bool cut = false;        // both sides non-empty
  glm::dvec3 on_plane{0};  // a point on the plane (valid if cut)
};

// Splits `in` by the plane x[axis] = value into `below` (x[axis] <= value) and `above`
// (>= value); either output may be null. The cap of a side is built only if requested: an
// uncapped side is open at the plane and its volume must be taken with r on the plane.
SplitResult split(const Polyhedron& in, int axis, double value, Polyhedron* below, bool cap_below, Polyhedron* above,
                  bool cap_above, SplitScratch& s) {
  if (below) below->clear();
  if (above) above->clear();
  SplitResult result;
  s.dist.resize(in.points.size());
  double dmin = INFINITY, dmax = -INFINITY;
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    s.dist[i] = in.points[i][axis] - value;
    dmin = std::min(dmin, s.dist[i]);
    dmax = std::max(dmax, s.dist[i]);
  }
  // Entirely on one side (touching the plane included): no cut, and a face lying in the plane
  // stays with the side it bounds instead of producing a zero-thickness sliver on the other.
  if (dmax <= 0) {
    if (below) *below = in;
    return result;
  }
  if (dmin >= 0) {
    if (above) *above = in;
    return result;
  }
  s.cut.clear();
  for (std::size_t f = 0; f < in.face_end.size(); ++f) {
    const std::size_t b = in.begin(f), e = in.face_end[f];
    const std::size_t first_below = below ? below->points.size() : 0;
    const std::size_t first_above = above ? above->points.size() : 0;
    for (std::size_t i = b; i < e; ++i) {
      const std::size_t j = i + 1 < e ? i + 1 : b;
      const double di = s.dist[i], dj = s.dist[j];
      if (di <= 0 && below) below->points.push_back(in.points[i]);
      if (di >= 0 && above) above->points.push_back(in.points[i]);
      if (di == 0) s.cut.push_back(in.points[i]);
      if ((di < 0 && dj > 0) || (di > 0 && dj < 0)) {
        // Always interpolate from the negative end to the positive end: the two faces sharing
        // this edge traverse it in opposite directions but compute the identical point, so the
        // cap's duplicates are exact and the split surfaces match bit for bit.
        const std::size_t n = di < 0 ? i : j, q = di < 0 ? j : i;
        const double t = s.dist[n] / (s.dist[n] - s.dist[q]);
        glm::dvec3 x = in.points[n] + t * (in.points[q] - in.points[n]);
        x[axis] = value;  // exactly on the plane, so later pieces align with the cell faces
        if (below) below->points.push_back(x);
        if (above) above->points.push_back(x);
        s.cut.push_back(x);
      }
    }
    if (below) below->close_face(first_below);
    if (above) above->close_face(first_above);
  }
  result.cut = true;
  result.on_plane = s.cut.front();
  if (!((below && cap_below) || (above && cap_above))) return result;

  // Cap: the distinct cut points, in angular order about their centroid in the plane's
  // (u, v) axes. u × v = +axis, so increasing angle is counter-clockwise seen from +axis,
  // which is outward for the side below.
  std::sort(s.cut.begin(), s.cut.end(), [](const glm::dvec3& p, const glm::dvec3& q) {
    return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.z < q.z)));
  });
  s.cut.erase(std::unique(s.cut.begin(), s.cut.end()), s.cut.end());
  if (s.cut.size() < 3) return result;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  glm::dvec3 c(0);
  for (const auto& p : s.cut) c += p;
  c /= double(s.cut.size());
  s.by_angle.clear();
  for (const auto& p : s.cut) s.by_angle.emplace_back(std::atan2(p[v] - c[v], p[u] - c[u]), p);
  std::sort(s.by_angle.begin(), s.by_angle.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (below && cap_below) {
    const std::size_t first = below->points.size();
    for (const auto& [angle, p] : s.by_angle) below->points.push_back(p);
    below->close_face(first);
  }
  if (above && cap_above) {
    const std::size_t first = above->points.size();
    for (auto it = s.by_angle.rbegin(); it != s.by_angle.rend(); ++it) above->points.push_back(it->second);
    above->close_face(first);
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// Sweeping one tet through the grid.

struct TetPieces {
  std::vector<std::pair<std::size_t, double>> cells;  // (flat cell index, overlap volume m^3)
  double volume = 0;                                  // determinant volume, m^3
  double outside = 0;                                 // part outside the grid
  double solid = 0;                                   // part in solid cells
  double clipped_sum = 0;                             // sum of all pieces, for the round-off check
};

class TetSweeper {
public:
  explicit TetSweeper(const GridField& g) : g_(g), nodes_{&g.x, &g.y, &g.z} {}

  void sweep(const std::array<glm::dvec3, 4>& v, TetPieces& out) {
    out.cells.clear();
    out.outside = out.solid = out.clipped_sum = 0;
    out.volume = std::abs(signed_volume6(v[0], v[1], v[2], v[3])) / 6;
    make_tet(v[0], v[1], v[2], v[3], tet_);
    sweep_axis(0, tet_, 0, out);
  }

private:
  struct Level {
    Polyhedron rest, remainder, piece;
  };

  void add_piece(double vol, bool outside, std::size_t cell, TetPieces& out) {
    // A sliver cut within round-off of a vertex can come out at -1e-30 m^3; a volume is never
    // negative, and clamping moves the total by no more than that round-off.
    vol = std::max(vol, 0.0);
    out.clipped_sum += vol;
    if (outside) out.outside += vol;
    else if (!g_.solid.empty() && g_.solid[cell]) out.solid += vol;
    else if (vol > 0) out.cells.emplace_back(cell, vol);
  }

  // Slab k of an axis with nodes x_0..x_n is [x_k, x_{k+1}]; slab -1 and slab n are the
  // half-spaces outside the grid.
  void sweep_axis(int axis, const Polyhedron& poly, std::size_t cell_so_far, TetPieces& out) {
    const std::vector<double>& x = *nodes_[axis];
    const int n = int(x.size()) - 1;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : poly.points) {
      lo = std::min(lo, p[axis]);
      hi = std::max(hi, p[axis]);
    }
    // First slab: the one whose lower node is <= lo (upper_bound); last slab: the one whose
    // lower node is < hi (lower_bound), so a piece ending exactly on a node does not visit the
    // empty slab beyond it.
    const int first = int(std::upper_bound(x.begin(), x.end(), lo) - x.begin()) - 1;
    const int last = std::max(first, int(std::lower_bound(x.begin(), x.end(), hi) - x.begin()) - 1);
    const bool final_axis = axis == 2;
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? std::size_t(g_.nx()) : std::size_t(g_.nx()) * g_.ny();
    Level& L = levels_[axis];
    const Polyhedron* current = &poly;
    for (int k = first; k <= last && !current->empty(); ++k) {
      const bool outside = k < 0 || k >= n;
      const std::size_t cell = outside ? 0 : cell_so_far + std::size_t(k) * stride;
      if (k == last) {  // the remainder lies in this slab
        process(axis, *current, nullptr, outside, cell, out);
        break;
      }
      // On the final axis the piece below is only measured, never clipped again: leave it open
      // and measure it from a point on the plane (see the file comment).
      const SplitResult r = split(*current, axis, x[std::size_t(k) + 1], &L.piece, !final_axis, &L.rest, true, scratch_);
      if (!L.piece.empty()) process(axis, L.piece, final_axis && r.cut ? &r.on_plane : nullptr, outside, cell, out);
      std::swap(L.remainder, L.rest);
      current = &L.remainder;
    }
  }

  // A piece in slab `cell` of `axis`: measured if it is outside or a cell piece, else swept
  // along the next axis. `open_at`: a point on the plane where the piece was left uncapped.
  void process(int axis, const Polyhedron& piece, const glm::dvec3* open_at, bool outside, std::size_t cell,
               TetPieces& out) {
    if (outside || axis == 2) add_piece(open_at ? volume(piece, *open_at) : volume(piece), outside, cell, out);
    else sweep_axis(axis + 1, piece, cell, out);
  }

  const GridField& g_;
  const std::vector<double>* nodes_[3];
  Polyhedron tet_;
  Level levels_[3];
  SplitScratch scratch_;
};

}  // namespace

double tet_box_overlap_volume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                              const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 tlo = glm::min(glm::min(a, b), glm::min(c, d)), thi = glm::max(glm::max(a, b), glm::max(c, d));
  for (int k = 0; k < 3; ++k)
    if (!(hi[k] > lo[k]) || thi[k] <= lo[k] || tlo[k] >= hi[k]) return 0.0;  // empty box or disjoint
  if (glm::all(glm::greaterThanEqual(tlo, lo)) && glm::all(glm::lessThanEqual(thi, hi)))
    return std::abs(signed_volume6(a, b, c, d)) / 6;  // inside: no clipping, no round-off

  // Only the planes that pass through the tet's bounding box cut it.
  struct Plane {
    int axis;
    double value;
    bool keep_above;
  };
  Plane planes[6];
  int count = 0;
  for (int k = 0; k < 3; ++k)
    if (lo[k] > tlo[k]) planes[count++] = {k, lo[k], true};
  for (int k = 0; k < 3; ++k)
    if (hi[k] < thi[k]) planes[count++] = {k, hi[k], false};

  Polyhedron buffers[2];
  SplitScratch scratch;
  make_tet(a, b, c, d, buffers[0]);
  int cur = 0;
  SplitResult last;
  for (int i = 0; i < count; ++i) {
    Polyhedron& next = buffers[1 - cur];
    const bool cap = i + 1 < count;  // the last cut's cap is never needed (r on its plane)
    const Plane& p = planes[i];
    last = p.keep_above ? split(buffers[cur], p.axis, p.value, nullptr, false, &next, cap, scratch)
                        : split(buffers[cur], p.axis, p.value, &next, cap, nullptr, false, scratch);
    cur = 1 - cur;
    if (buffers[cur].empty()) return 0.0;
  }
  const double v = last.cut ? volume(buffers[cur], last.on_plane) : volume(buffers[cur]);
  return std::max(v, 0.0);  // see add_piece: negative only by round-off in a sliver
}

// ---------------------------------------------------------------------------------------------

std::vector<std::vector<double>> map_field_to_tets(const TetMesh& mesh, const GridField& field, MappingReport* report) {
  field.validate();
  const std::size_t num_tets = mesh.tets.size(), num_frames = field.frames.size();
  for (const auto& t : mesh.tets)
    for (std::int32_t v : t) require(v >= 0 && std::size_t(v) < mesh.points.size(), "tet point indices are in range");
  for (const auto& p : mesh.points)
    require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "mesh points are finite");

  std::vector<std::vector<double>> averages(num_frames, std::vector<double>(num_tets, 0.0));
  MappingReport rep;
  std::vector<double> covered(field.num_cells(), 0.0);  // W_c = sum over tets of |T ∩ c|
  std::vector<double> tet_integral(num_frames, 0.0);    // sum_t avg_t |T|, per frame

  // Tets go in blocks so that the pieces (about ten per tet) need bounded memory. Within a
  // block every tet is computed by itself, whatever thread takes it; the sums over tets and
  // cells run serially in index order afterwards, so results do not depend on thread count.
  constexpr std::size_t kBlock = 1 << 15;
  std::vector<TetPieces> pieces(std::min(kBlock, num_tets));
  for (std::size_t start = 0; start < num_tets; start += kBlock) {
    const std::ptrdiff_t count = std::ptrdiff_t(std::min(kBlock, num_tets - start));
    // One sweeper (clipping scratch) per thread; a throw (bad_alloc) reaches the caller.
    parallel_for_scratch(
        0, count, Schedule::dynamic(64), [&] { return TetSweeper(field); },
        [&](TetSweeper& sweeper, std::int64_t i) {
          const auto& t = mesh.tets[start + std::size_t(i)];
          sweeper.sweep({mesh.points[std::size_t(t[0])], mesh.points[std::size_t(t[1])], mesh.points[std::size_t(t[2])],
                         mesh.points[std::size_t(t[3])]},
                        pieces[std::size_t(i)]);
          const TetPieces& p = pieces[std::size_t(i)];
          for (std::size_t f = 0; f < num_frames; ++f) {
            double integral = 0;
            for (const auto& [cell, vol] : p.cells) integral += field.frames[f][cell] * vol;
            // Divide by the determinant volume (what every later stage multiplies back by), so
            // avg × |T| reproduces the overlap integral; a flat tet carries nothing.
            averages[f][start + std::size_t(i)] = p.volume > 0 ? integral / p.volume : 0.0;
          }
        });
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      const TetPieces& p = pieces[std::size_t(i)];
      const std::size_t t = start + std::size_t(i);
      for (const auto& [cell, vol] : p.cells) covered[cell] += vol;
      for (std::size_t f = 0; f < num_frames; ++f) tet_integral[f] += averages[f][t] * p.volume;
      if (!(p.volume > 0)) {
        ++rep.degenerate_tets;
        continue;
      }
      // 1e-12: a tet touching the grid's boundary from inside has no outside piece at all, so
      // anything above round-off is a real part outside.
      const double outside = p.outside / p.volume, solid = p.solid / p.volume;
      if (outside > 1e-12) ++rep.tets_partly_outside;
      if (solid > 1e-12) ++rep.tets_touching_solid;
      rep.max_uncovered_fraction = std::max(rep.max_uncovered_fraction, outside);
      rep.max_solid_fraction = std::max(rep.max_solid_fraction, solid);
      rep.clip_volume_rel_error = std::max(rep.clip_volume_rel_error, std::abs(p.clipped_sum - p.volume) / p.volume);
    }
  }
  for (std::size_t f = 0; f < num_frames; ++f) {
    double grid_integral = 0;  // sum_c f_c W_c, in cell order
    for (std::size_t c = 0; c < covered.size(); ++c) grid_integral += field.frames[f][c] * covered[c];
    const double diff = std::abs(tet_integral[f] - grid_integral);
    rep.integral_rel_error = std::max(rep.integral_rel_error, grid_integral > 0 ? diff / grid_integral : diff);
  }
  if (report) *report = rep;
  return averages;
}

// ---------------------------------------------------------------------------------------------

FieldRangeQuery::FieldRangeQuery(const GridField& field) : field_(field) {
  field.validate();
  cell_min_ = field.frames.front();
  cell_max_ = field.frames.front();
  for (const auto& frame : field.frames)
    for (std::size_t c = 0; c < frame.size(); ++c) {
      cell_min_[c] = std::min(cell_min_[c], frame[c]);
      cell_max_[c] = std::max(cell_max_[c], frame[c]);
    }
}

namespace {
// Cells [first, last] of an axis whose extent meets [lo, hi]; a cell only touching the box at
// a face counts only when the box is flat there (a point or plane query), so that a tet whose
// bounding box ends on a cell face does not pick up its neighbour. false: the box misses.
bool cell_range(const std::vector<double>& x, double lo, double hi, int& first, int& last) {
  const int n = int(x.size()) - 1;
  if (hi < x.front() || lo > x.back()) return false;
  first = std::clamp(int(std::upper_bound(x.begin(), x.end(), lo) - x.begin()) - 1, 0, n - 1);
  last = std::clamp(int(std::lower_bound(x.begin(), x.end(), hi) - x.begin()) - 1, 0, n - 1);
  last = std::max(first, last);
  return true;
}
}  // namespace

std::array<double, 2> FieldRangeQuery::range(const glm::dvec3& lo, const glm::dvec3& hi) const {
  for (int k = 0; k < 3; ++k)
    require(std::isfinite(lo[k]) && std::isfinite(hi[k]) && lo[k] <= hi[k], "query box is finite and ordered");
  int i0, i1, j0, j1, k0, k1;
  if (!cell_range(field_.x, lo.x, hi.x, i0, i1) || !cell_range(field_.y, lo.y, hi.y, j0, j1) ||
      !cell_range(field_.z, lo.z, hi.z, k0, k1))
    return {0, 0};
  double mn = INFINITY, mx = -INFINITY;
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const std::size_t c = field_.index(i, j, k);
        if (!field_.solid.empty() && field_.solid[c]) continue;  // obstruction: no medium there
        mn = std::min(mn, cell_min_[c]);
        mx = std::max(mx, cell_max_[c]);
      }
  if (mn > mx) return {0, 0};  // only solid cells
  return {mn, mx};
}

double FieldRangeQuery::smallest_cell_edge() const {
  double h = INFINITY;
  for (const auto* axis : {&field_.x, &field_.y, &field_.z})
    for (std::size_t i = 1; i < axis->size(); ++i) h = std::min(h, (*axis)[i] - (*axis)[i - 1]);
  return h;
}

}  // namespace vst::mesh
