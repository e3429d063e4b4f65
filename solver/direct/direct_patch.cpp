// The direct flux of a rectangular area emitter into every boundary face: each emitter cell a
// cosine-law node, each face's share its projected solid angle from the node times the mean
// transmittance at its corners (emitter_cells.h). No random numbers, and in clear air the
// faces around an emitter receive its flux to the accuracy of their visibility: the solid
// angles of the faces that close the domain around a node tile its front hemisphere.
//
// | step | what                                                                  | walks           |
// |------|-----------------------------------------------------------------------|-----------------|
// | 1    | boundary vertices in front of the emitter's plane                      | -               |
// | 2    | T(cell -> vertex) per top-level cell and such vertex                   | cells x verts   |
// | 3    | per face and cell: LA_c PSA(face) mean(T at its corners). Where the    | per shadowed or |
// |      | corners disagree on seeing the node (a shadow edge crosses the face)   | near face only  |
// |      | the face is split once at its edge midpoints, and a piece still        |                 |
// |      | crossed is cut by the shadow plane (through the node and the two edge  |                 |
// |      | crossings, found by bisection) and its lit part integrated exactly.    |                 |
// |      | A cell wider than kPatchRatio x its distance to the face is refined,   |                 |
// |      | its children walking to the face's corners                             |                 |
// | 4    | the near faces' refined values are better placed than the node's, but  | -               |
// |      | mixed with node values elsewhere no longer sum to the cell's flux: the |                 |
// |      | difference is given to (or taken from) the cell's far faces in         |                 |
// |      | proportion to their node values, so refinement moves light, never      |                 |
// |      | adds or loses it                                                       |                 |
//
// A corner within 1e-3 rad of the emitter's plane (a wall meeting the sign's edge) takes the
// mean T of the face's other corners: a walk that grazes the plane may end on the neighbouring
// wall and call a lit corner dark, and its weight in the solid angle is nil anyway.
//
// Measured (tests/solver/direct/emitter_cells_test.cpp, the office floor's six EXIT faces):
// the wall beside a ceiling panel within 2e-3 of the analytic view factor of perpendicular
// rectangles; an empty room receives the flux to 1e-12, a room with a pillar's shadow to 1e-3;
// the office floor's signs 1.7e-4 (stratified Monte Carlo before: 1.2e-2).
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "core/parallel.h"
#include "solver/direct/direct_light.h"

namespace vst::direct {
namespace {

constexpr double kPatchRatio = 0.25;  // refine a cell wider than 0.25 x its distance to the face
constexpr int kMaxFaceCellDepth = 5;  // refinement levels against a face (points: 6)
constexpr int kMaxFaceSplits = 1;
constexpr double kGrazing = 1e-3;
constexpr int kBisections = 10;  // a shadow crossing to 1e-3 of the piece's edge  // rad: a corner this close to the emitter's plane

bool dark(const BandSpectrum& t) {
  for (int b = 0; b < t.size(); ++b)
    if (t[b] > 0) return false;
  return true;
}

// The flux of one node into one triangle (or a piece of it), recursively split where shadowed.
struct TriangleFlux {
  const Transmittance& transmittance;
  const EmitterCell& cell;
  glm::dvec3 centre, normal, start;
  std::int32_t start_tet;
  int bands;

  BandSpectrum walk(const glm::dvec3& p) const {
    if (start_tet < 0) return BandSpectrum(bands);
    return transmittance(ScenePoint{start, start_tet, -1}, p);
  }
  bool regular(const glm::dvec3& p) const {
    const glm::dvec3 v = p - centre;
    return glm::dot(normal, v) > kGrazing * glm::length(v);
  }
  // A piece still crossed by a shadow edge: the shadow's boundary on it is where the plane
  // through the node and the occluder's edge cuts it. Its two crossings of the piece's edges are
  // found by bisection (kBisections walks each), and the lit side of that plane is integrated
  // exactly: exact for a shadow cast by one straight edge. False where the corners do not give
  // two crossings (a corner not regular).
  bool shadow_plane(const glm::dvec3 (&p)[3], const BandSpectrum* const (&t)[3], double psa, double* out) const {
    glm::dvec3 x[2];
    int nx = 0, lit_corner = -1;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if (!t[k] || !t[j]) return false;
      if (!dark(*t[k])) lit_corner = k;
      if (dark(*t[k]) == dark(*t[j])) continue;
      const bool lit_at_k = !dark(*t[k]);
      double lo = 0, hi = 1;  // lo on k's side
      for (int it = 0; it < kBisections; ++it) {
        const double mid = 0.5 * (lo + hi);
        (dark(walk(p[k] + mid * (p[j] - p[k]))) != lit_at_k ? lo : hi) = mid;
      }
      if (nx < 2) x[nx] = p[k] + (0.5 * (lo + hi)) * (p[j] - p[k]);
      ++nx;
    }
    if (nx != 2) return false;
    glm::dvec3 m = glm::cross(x[0] - centre, x[1] - centre);
    if (!(glm::dot(m, m) > 0)) return false;
    if (glm::dot(m, p[lit_corner] - centre) < 0) m = -m;
    glm::dvec3 lit_part[8];
    const std::size_t nl = clip_polygon(p, centre, m, lit_part);
    const double lit_psa = std::min(psa, projected_solid_angle(centre, normal, std::span<const glm::dvec3>(lit_part, nl)));
    double mean[optics::kMaxBands] = {};
    int used = 0;
    for (int k = 0; k < 3; ++k)
      if (!dark(*t[k])) {
        ++used;
        for (int b = 0; b < bands; ++b) mean[b] += (*t[k])[b];
      }
    for (int b = 0; b < bands; ++b) {
      out[b] += cell.radiance_area[b] * lit_psa * mean[b] / double(used);
      out[bands + b] += cell.radiance_area[b] * lit_psa;
    }
    return true;
  }
  // A lit piece across which the optical depth from the node changes: the mean of T at the
  // corners would weight the far corner as much as the near one, though the solid angle gathers
  // where the piece is close (a wall beside the emitter in smoke: 3 % of the flux in a room at
  // kappa 0.8 /m). So g = tau / r (the path-mean extinction) is taken linear over the piece from
  // its corners, as light_depth.h interpolates it, and the piece cut into 4^L sub-triangles,
  // each its own solid angle times e^{-g r} at its centroid: no walk added. L from the spread of
  // tau over the corners (0 below 0.01: the corner mean is then within 1e-5).
  bool graded(const glm::dvec3 (&p)[3], const BandSpectrum* const (&t)[3], double* out) const {
    double g[3][optics::kMaxBands], spread = 0;
    for (int b = 0; b < bands; ++b) {
      double lo = 1e300, hi = 0;
      for (int k = 0; k < 3; ++k) {
        const double r = glm::length(p[k] - centre);
        const double tau = -std::log((*t[k])[b]);
        g[k][b] = r > 0 ? tau / r : 0.0;
        lo = std::min(lo, tau);
        hi = std::max(hi, tau);
      }
      spread = std::max(spread, hi - lo);
    }
    if (!(spread > 0.01)) return false;
    const int levels = spread < 0.1 ? 1 : spread < 1.0 ? 2 : 3;
    const int m = 1 << levels;  // sub-edges per edge
    // The m^2 sub-triangles of the barycentric grid i + j + k = m.
    auto point = [&](int i, int j) { return (double(i) * p[0] + double(j) * p[1] + double(m - i - j) * p[2]) / double(m); };
    auto piece = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double wa, double wb) {
      const glm::dvec3 tri[3] = {a, b, c};
      const double psa = projected_solid_angle(centre, normal, tri);
      if (!(psa > 0)) return;
      const glm::dvec3 x = (a + b + c) / 3.0;
      const double r = glm::length(x - centre), wc = 1.0 - wa - wb;
      for (int bd = 0; bd < bands; ++bd) {
        out[bd] += cell.radiance_area[bd] * psa * std::exp(-(wa * g[0][bd] + wb * g[1][bd] + wc * g[2][bd]) * r);
        out[bands + bd] += cell.radiance_area[bd] * psa;
      }
    };
    for (int i = 0; i < m; ++i)
      for (int j = 0; i + j < m; ++j) {
        // Upright piece (i, j), (i+1, j), (i, j+1); its centroid's weights of p0, p1.
        piece(point(i, j), point(i + 1, j), point(i, j + 1), (3.0 * i + 1) / (3.0 * m), (3.0 * j + 1) / (3.0 * m));
        if (i + j + 1 < m)
          piece(point(i + 1, j), point(i + 1, j + 1), point(i, j + 1), (3.0 * i + 2) / (3.0 * m), (3.0 * j + 2) / (3.0 * m));
      }
    return true;
  }
  // p: corners; t: their T (null where not regular).
  void add(const glm::dvec3 (&p)[3], const BandSpectrum* const (&t_in)[3], int depth, double* out) const {
    const double psa = projected_solid_angle(centre, normal, p);
    if (!(psa > 0)) return;
    // A corner that grazes the emitter's plane (no walk) takes the path-mean extinction g of the
    // lit regular corners at its own distance: T = e^{-g r}, exact in a homogeneous medium. (The
    // corner mean of the others would weight a wall's far corner for the near edge that lies in
    // the plane, where most of the light arrives.)
    BandSpectrum synth[3];
    const BandSpectrum* t[3] = {t_in[0], t_in[1], t_in[2]};
    {
      int regular_lit = 0, regular_dark = 0;
      double g[optics::kMaxBands] = {};
      for (int k = 0; k < 3; ++k)
        if (t[k]) {
          if (dark(*t[k])) {
            ++regular_dark;
            continue;
          }
          ++regular_lit;
          const double r = glm::length(p[k] - centre);
          for (int b = 0; b < bands; ++b) g[b] += r > 0 ? -std::log((*t[k])[b]) / r : 0.0;
        }
      if (regular_lit > 0 && regular_dark == 0)
        for (int k = 0; k < 3; ++k)
          if (!t[k]) {
            const double r = glm::length(p[k] - centre);
            synth[k] = BandSpectrum(bands);
            for (int b = 0; b < bands; ++b) synth[k][b] = std::exp(-g[b] / regular_lit * r);
            t[k] = &synth[k];
          }
    }
    int lit = 0, unlit = 0;
    for (int k = 0; k < 3; ++k)
      if (t[k]) (dark(*t[k]) ? unlit : lit)++;
    if (lit > 0 && unlit > 0 && depth < kMaxFaceSplits) {
      // A shadow edge crosses the face: split at the edge midpoints.
      const glm::dvec3 m[3] = {0.5 * (p[0] + p[1]), 0.5 * (p[1] + p[2]), 0.5 * (p[2] + p[0])};
      BandSpectrum tm[3];
      const BandSpectrum* pm[3];
      for (int k = 0; k < 3; ++k) {
        pm[k] = nullptr;
        if (regular(m[k])) {
          tm[k] = walk(m[k]);
          pm[k] = &tm[k];
        }
      }
      const glm::dvec3 a[3] = {p[0], m[0], m[2]}, b[3] = {m[0], p[1], m[1]}, c[3] = {m[2], m[1], p[2]},
                       d[3] = {m[0], m[1], m[2]};
      const BandSpectrum* const ta[3] = {t[0], pm[0], pm[2]};
      const BandSpectrum* const tb[3] = {pm[0], t[1], pm[1]};
      const BandSpectrum* const tc[3] = {pm[2], pm[1], t[2]};
      const BandSpectrum* const td[3] = {pm[0], pm[1], pm[2]};
      add(a, ta, depth + 1, out);
      add(b, tb, depth + 1, out);
      add(c, tc, depth + 1, out);
      add(d, td, depth + 1, out);
      return;
    }
    double mean[optics::kMaxBands] = {};
    int used = 0;
    if (lit > 0 && unlit > 0 && shadow_plane(p, t, psa, out)) return;
    if (lit == 3 && graded(p, t, out)) return;
    for (int k = 0; k < 3; ++k)
      if (t[k]) {
        ++used;
        for (int b = 0; b < bands; ++b) mean[b] += (*t[k])[b];
      }
    if (used == 0) {
      // Every corner grazes the plane: the piece's centroid decides (its solid angle is tiny).
      const BandSpectrum tc = walk((p[0] + p[1] + p[2]) / 3.0);
      for (int b = 0; b < bands; ++b) mean[b] = tc[b];
      used = 1;
    }
    // The geometric share: the solid angle times the fraction of the corners that see the node.
    double seen = 0;
    for (int k = 0; k < 3; ++k)
      if (t[k] && !dark(*t[k])) seen += 1;
    const double visible = used > 0 && lit + unlit > 0 ? seen / double(lit + unlit) : 1.0;
    for (int b = 0; b < bands; ++b) {
      out[b] += cell.radiance_area[b] * psa * mean[b] / double(used);
      out[bands + b] += cell.radiance_area[b] * psa * visible;
    }
  }
};

}  // namespace

void DirectLight::area_patch_flux(std::size_t l, std::vector<double>& face_flux) const {
  const EmitterCells& cells = cells_[l];
  const glm::dvec3 n = cells.normal();
  const std::vector<EmitterCell>& top = cells.cells();
  const glm::dvec3 on_plane = top.front().centre();
  const int nb = num_bands();
  const std::size_t nf = mesh_.boundary_faces.size();

  // Step 1: the boundary vertices in front of the emitter.
  std::vector<std::int32_t> slot(mesh_.points.size(), -1), verts;
  for (const auto& tri : mesh_.boundary_faces)
    for (const std::int32_t v : tri)
      if (slot[std::size_t(v)] < 0 && glm::dot(n, mesh_.points[std::size_t(v)] - on_plane) > 0) {
        slot[std::size_t(v)] = std::int32_t(verts.size());
        verts.push_back(v);
      }

  // Step 2: T from each top-level cell to each of them.
  const std::size_t nv = verts.size();
  std::vector<BandSpectrum> T(top.size() * nv, BandSpectrum(nb));
  std::vector<std::int32_t> start_tet(top.size());
  for (std::size_t c = 0; c < top.size(); ++c) {
    const glm::dvec3 start = cells.walk_start(top[c]);
    start_tet[c] = walker_.locate(start);
    if (start_tet[c] < 0) continue;  // the cell lies outside the fluid: it lights nothing
    parallel_for(0, std::int64_t(nv), Schedule::dynamic(64), [&](std::int64_t i) {
      T[c * nv + std::size_t(i)] =
          transmittance_(ScenePoint{start, start_tet[c], -1}, mesh_.points[std::size_t(verts[std::size_t(i)])]);
    });
  }

  // Step 3: every face, every cell: the node's value (cached corners) and, for a face near the
  // cell, the refined one.
  const std::size_t K = top.size(), nbs = std::size_t(nb);
  // Per face and cell, 2 x bands values: the flux with the medium's attenuation, then its
  // geometric share (LA x solid angle x visibility, no attenuation).
  std::vector<double> node_value(nf * K * 2 * nbs, 0.0), refined(nf * K * 2 * nbs, 0.0);
  std::vector<char> near(nf * K, 0);
  parallel_for(0, std::int64_t(nf), Schedule::dynamic(32), [&](std::int64_t fl) {
    const std::size_t f = std::size_t(fl);
    const auto& tri = mesh_.boundary_faces[f];
    const glm::dvec3 p[3] = {mesh_.points[std::size_t(tri[0])], mesh_.points[std::size_t(tri[1])],
                             mesh_.points[std::size_t(tri[2])]};
    if (slot[std::size_t(tri[0])] < 0 && slot[std::size_t(tri[1])] < 0 && slot[std::size_t(tri[2])] < 0) return;
    const glm::dvec3 inward = -mesh_.boundary_face_normal(f);
    // A face that turns its back on a cell receives nothing from it (the solid angle alone does
    // not know which side of the face the node is on).
    auto facing = [&](const EmitterCell& cell) { return glm::dot(inward, cell.centre() - p[0]) > 0; };
    for (std::size_t c = 0; c < K; ++c) {
      if (start_tet[c] < 0 || !facing(top[c])) continue;
      TriangleFlux tf{transmittance_, top[c], top[c].centre(), n, cells.walk_start(top[c]), start_tet[c], nb};
      const BandSpectrum* t[3];
      for (int k = 0; k < 3; ++k) {
        const std::int32_t s = slot[std::size_t(tri[std::size_t(k)])];
        t[k] = s >= 0 && tf.regular(p[k]) ? &T[c * nv + std::size_t(s)] : nullptr;
      }
      tf.add(p, t, 0, &node_value[(f * K + c) * 2 * nbs]);
      if (top[c].diameter() <= kPatchRatio * point_triangle_distance(top[c].centre(), p[0], p[1], p[2])) continue;
      // Near the emitter: refine the cell against this face, each leaf walking to the corners,
      // taken a hair inside the face so that a walk cannot end on the neighbour of a convex edge.
      near[f * K + c] = 1;
      const glm::dvec3 g = (p[0] + p[1] + p[2]) / 3.0;
      const glm::dvec3 q[3] = {p[0] + 1e-6 * (g - p[0]), p[1] + 1e-6 * (g - p[1]), p[2] + 1e-6 * (g - p[2])};
      std::vector<EmitterCell> stack{top[c]};
      while (!stack.empty()) {
        const EmitterCell cell = stack.back();
        stack.pop_back();
        if (!facing(cell)) continue;
        if (cell.depth < kMaxFaceCellDepth &&
            cell.diameter() > kPatchRatio * point_triangle_distance(cell.centre(), p[0], p[1], p[2])) {
          for (const EmitterCell& child : cells.split(cell)) stack.push_back(child);
          continue;
        }
        const glm::dvec3 start = cells.walk_start(cell);
        TriangleFlux leaf{transmittance_, cell, cell.centre(), n, start, walker_.locate(start), nb};
        BandSpectrum tq[3];
        const BandSpectrum* tl[3];
        for (int k = 0; k < 3; ++k) {
          tl[k] = nullptr;
          if (leaf.regular(q[k])) {
            tq[k] = leaf.walk(q[k]);
            tl[k] = &tq[k];
          }
        }
        leaf.add(p, tl, 0, &refined[(f * K + c) * 2 * nbs]);
      }
    }
  });

  // Step 4: keep each cell's flux. A node's solid angles over all the faces tile its front
  // hemisphere, so the geometric shares of its own values sum to its flux; the refined values of
  // the near faces are better placed but, mixed with node values elsewhere, no longer sum to it.
  // What the near faces gain or lose geometrically against the node is therefore taken from or
  // given to the cell's far faces in proportion to their geometric shares, each with its own
  // attenuation (serial sums in face order: any thread count gives the same).
  std::vector<double> scale(K * nbs, 1.0);
  for (std::size_t c = 0; c < K; ++c)
    for (std::size_t b = 0; b < nbs; ++b) {
      double far = 0, shift = 0;
      for (std::size_t f = 0; f < nf; ++f) {
        const std::size_t i = (f * K + c) * 2 * nbs + nbs + b;
        if (near[f * K + c]) shift += node_value[i] - refined[i];
        else far += node_value[i];
      }
      if (far > 0) scale[c * nbs + b] = std::max(0.0, 1.0 + shift / far);
    }
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t c = 0; c < K; ++c)
      for (std::size_t b = 0; b < nbs; ++b) {
        const std::size_t i = (f * K + c) * 2 * nbs + b;
        face_flux[f * nbs + b] += near[f * K + c] ? refined[i] : node_value[i] * scale[c * nbs + b];
      }
}

}  // namespace vst::direct
