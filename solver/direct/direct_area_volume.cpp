// The tet-mean fluence and flux of a rectangular area emitter (the first-collision source of the
// zone and DOM solvers, direct_light.h (d)), O(cells x vertices) walks instead of one per
// (tet rule point, cell):
//
// | step | what                                                                      |
// |------|---------------------------------------------------------------------------|
// | 1    | per top-level cell, the path-mean extinction g = tau / r from the cell to   |
// |      | every vertex in front of the emitter (light_depth.h's g; +inf where a wall  |
// |      | blocks): one walk each                                                     |
// | 2    | per tet rule point x and cell: a cell wider than kPointRatio x |x - c| is   |
// |      | refined with exact walks (area_cell_exact, as at any point); otherwise, if |
// |      | the tet's four vertices all see the cell and their g agree to 0.05 / r,    |
// |      | T = exp(-g(x) r) with g barycentric from them (exact in a homogeneous      |
// |      | medium); if some do not (a shadow edge crosses the tet, a vertex lies      |
// |      | behind the emitter, a jump in extinction) one exact walk; if none do,      |
// |      | nothing                                                                   |
// The value per cell is LA_c cos_l / r^2 T (lx at normal incidence), summed with the rule's
// weights into G and q like the point lights' tet means. Limit: a tet none of whose vertices
// sees a cell, but whose inside does (a slit narrower than the tets), is missed, as in
// light_depth.h.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "core/parallel.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/sampling.h"

namespace vst::direct {

void DirectLight::area_tet_fluence(std::size_t l, TetDirect& out) const {
  const EmitterCells& cells = cells_[l];
  const glm::dvec3 n = cells.normal();
  const std::vector<EmitterCell>& top = cells.cells();
  const glm::dvec3 on_plane = top.front().centre();
  const std::size_t nb = std::size_t(num_bands()), nv = mesh_.points.size(), nt = mesh_.num_tets(), K = top.size();
  constexpr float kBlocked = std::numeric_limits<float>::infinity();
  constexpr float kBehind = -1.0f;  // a vertex behind the emitter's plane: not walked

  // Step 1: g per cell, vertex, band (float: T = e^{-g r} needs g to 1e-7, not 1e-16).
  std::vector<float> g(K * nv * nb, kBehind);
  std::vector<std::int32_t> start_tet(K);
  for (std::size_t c = 0; c < K; ++c) {
    const glm::dvec3 start = cells.walk_start(top[c]);
    start_tet[c] = walker_.locate(start);
    parallel_for(0, std::int64_t(nv), Schedule::dynamic(256), [&](std::int64_t vi) {
      const std::size_t v = std::size_t(vi);
      const glm::dvec3 p = mesh_.points[v];
      float* gv = &g[(c * nv + v) * nb];
      if (!(glm::dot(n, p - on_plane) > 0)) return;
      if (start_tet[c] < 0) {
        for (std::size_t b = 0; b < nb; ++b) gv[b] = kBlocked;
        return;
      }
      const double r = glm::length(p - start);
      if (!(r > 0)) return;
      const BandSpectrum T = transmittance_(ScenePoint{start, start_tet[c], -1}, p);
      for (std::size_t b = 0; b < nb; ++b) gv[b] = T[int(b)] > 0 ? float(-std::log(T[int(b)]) / r) : kBlocked;
    });
  }

  // Step 2: the tets.
  const auto base_rule = tet_rule(settings_.tet_points), thick_rule = tet_rule(14);
  parallel_for(0, std::int64_t(nt), Schedule::dynamic(16), [&](std::int64_t tl) {
    const std::size_t t = std::size_t(tl);
    const auto& tv = mesh_.tets[t];
    glm::dvec3 p[4];
    for (int i = 0; i < 4; ++i) p[i] = mesh_.points[std::size_t(tv[std::size_t(i)])];
    const glm::dvec3 centroid = 0.25 * (p[0] + p[1] + p[2] + p[3]);
    double radius = 0, tau = 0;
    for (const auto& v : p) radius = std::max(radius, glm::length(v - centroid));
    for (std::size_t b = 0; b < nb; ++b) tau = std::max(tau, medium_.extinction(std::int32_t(t), int(b)) * 2.0 * radius);
    const auto rule = tau > 0.5 ? thick_rule : base_rule;
    double G[optics::kMaxBands] = {}, q[3 * optics::kMaxBands] = {};
    for (const TetRulePoint& r : rule) {
      const ScenePoint x{r.bary[0] * p[0] + r.bary[1] * p[1] + r.bary[2] * p[2] + r.bary[3] * p[3], std::int32_t(t), -1};
      auto add = [&](const BandSpectrum& value, const glm::dvec3& wi) {
        for (std::size_t b = 0; b < nb; ++b) {
          G[b] += r.weight * value[int(b)];
          for (std::size_t a = 0; a < 3; ++a) q[a * nb + b] -= r.weight * value[int(b)] * wi[int(a)];
        }
      };
      for (std::size_t c = 0; c < K; ++c) {
        const glm::dvec3 v = top[c].centre() - x.position;
        const double dist = glm::length(v);
        if (top[c].diameter() > kPointRatio * dist) {
          area_cell_exact(l, top[c], x, glm::dvec3(0), true, add);
          continue;
        }
        const glm::dvec3 wi = v / dist;
        const double cos_l = -glm::dot(wi, n);
        if (!(cos_l > 0)) continue;
        int seen = 0, blocked = 0;
        for (int k = 0; k < 4; ++k) {
          const float g0 = g[(c * nv + std::size_t(tv[std::size_t(k)])) * nb];
          if (g0 == kBlocked) ++blocked;
          else if (g0 >= 0) ++seen;
        }
        if (blocked == 4) continue;
        // As for the point lights (direct_volume.cpp): interpolate only where the vertices' g
        // agree to kSmoothDepth / r, so that T is within 5 %; across a jump in extinction, walk.
        for (std::size_t b = 0; b < nb && seen == 4; ++b) {
          float lo = kBlocked, hi = 0;
          for (int k = 0; k < 4; ++k) {
            const float gv = g[(c * nv + std::size_t(tv[std::size_t(k)])) * nb + b];
            lo = std::min(lo, gv);
            hi = std::max(hi, gv);
          }
          if (double(hi - lo) * dist > kSmoothDepth) seen = -1;
        }
        BandSpectrum value = top[c].radiance_area * (cos_l / (dist * dist));
        if (seen == 4) {
          for (std::size_t b = 0; b < nb; ++b) {
            double gx = 0;
            for (int k = 0; k < 4; ++k) gx += r.bary[std::size_t(k)] * g[(c * nv + std::size_t(tv[std::size_t(k)])) * nb + b];
            value[int(b)] *= std::exp(-gx * dist);
          }
        } else {
          value *= transmittance_.along(x, wi, dist);
        }
        add(value, wi);
      }
    }
    for (std::size_t b = 0; b < nb; ++b) {
      out.fluence(t, int(b)) += G[b];
      for (std::size_t a = 0; a < 3; ++a) out.flux[(t * nb + b) * 3 + a] += q[a * nb + b];
    }
  });
}

}  // namespace vst::direct
