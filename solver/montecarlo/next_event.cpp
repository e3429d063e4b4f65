// Next-event estimation of PathTracer (path_tracer.h): light sampling at a vertex with the
// balance heuristic against phase / cosine sampling, and the equiangular in-scatter of
// point-like lights along a whole flight ray (Kulla & Fajardo 2012).
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "solver/montecarlo/path_state.h"

namespace vst::montecarlo {

void PathTracer::next_event(const Vertex& v, const State& st, bool skip_points, Rng& rng, BandSpectrum& L,
                            PathStats& stats) const {
  std::array<double, optics::kMaxBands> f{}, pdf{};
  const double ru_mean = band_mean(st.ru);
  const direct::ScenePoint from{v.x, v.tet, v.face};
  for (std::size_t l = 0; l < lights_.size(); ++l) {
    const direct::SceneLight& light = lights_[l];
    if (skip_points && light.kind == direct::SceneLight::Kind::Point) continue;
    const lights::LightSample s = light.source->sample_incident(v.x, rng.uniform2());
    if (!(s.pdf > 0) || !(s.distance > 0)) continue;
    if (!eval(v, s.wi, f.data(), pdf.data())) continue;
    bool any = false;
    for (int b = 0; b < bands_; ++b) any = any || (st.beta[b] * f[b] * s.value[b] > 0);
    if (!any) continue;
    ++stats.shadow_rays;
    const BandSpectrum T = transmittance_.along(from, s.wi, s.distance);
    // Balance heuristic denominators (file comment): delta lights have no competing technique;
    // an area light in the mesh competes with phase / cosine sampling followed by a free
    // flight that reaches it (escape probability T_k); other lights are not in the geometry.
    double denom = ru_mean;
    if (!s.delta) {
      denom = s.pdf * ru_mean;
      if (light.kind == direct::SceneLight::Kind::Area && light.region >= 0) {
        double u = 0;
        for (int k = 0; k < bands_; ++k) u += st.ru[k] * pdf[k] * T[k];
        denom += u / bands_;
      }
    }
    if (!(denom > 0)) continue;
    for (int b = 0; b < bands_; ++b) L[b] += st.beta[b] * f[b] * s.value[b] * T[b] / denom;
  }
}

void PathTracer::ray_event(const State& st, const glm::dvec3& o, const glm::dvec3& d,
                           const std::vector<direct::PathSegment>& segments, Rng& rng, BandSpectrum& L,
                           PathStats& stats) const {
  if (segments.empty()) return;
  const double a = segments.front().t0, b = segments.back().t1;
  if (!(b > a)) return;
  const double ru_mean = band_mean(st.ru);
  for (const direct::SceneLight& light : lights_) {
    if (light.kind != direct::SceneLight::Kind::Point) continue;
    const glm::dvec3 c = light.point->position();
    const direct::Equiangular eq(o, d, c, a, b, phase_table_ ? &*phase_table_ : nullptr);
    const double s = std::clamp(eq.sample(rng.uniform()), a, b), pdf = eq.pdf(s);
    if (!(pdf > 0)) continue;
    // The segment holding s, and the optical depth o -> s per band (exact, piecewise).
    std::array<double, optics::kMaxBands> tau{};
    std::int32_t tet = segments.back().tet;
    for (const direct::PathSegment& seg : segments) {
      const double* ext = medium_.extinction_row(seg.tet);
      const double l = std::min(seg.t1, s) - seg.t0;
      if (l > 0)
        for (int k = 0; k < bands_; ++k) tau[std::size_t(k)] += ext[k] * l;
      if (s <= seg.t1) {
        tet = seg.tet;
        break;
      }
    }
    const glm::dvec3 x = o + s * d, v = c - x;
    const double r = glm::length(v);
    if (!(r > 0)) continue;
    const glm::dvec3 wi = v / r;
    const double mu = std::clamp(glm::dot(wi, d), -1.0, 1.0);
    const BandSpectrum I = light.point->intensity(-wi);
    bool any = false;
    std::array<double, optics::kMaxBands> f{};
    for (int k = 0; k < bands_; ++k) {
      f[std::size_t(k)] =
          st.beta[k] * std::exp(-tau[std::size_t(k)]) * medium_.sigma_s(tet, k) * medium_.phase(k).eval(mu) * I[k] / (r * r);
      any = any || f[std::size_t(k)] > 0;
    }
    if (!any) continue;
    ++stats.shadow_rays;
    const BandSpectrum T = transmittance_.along(direct::ScenePoint{x, tet, -1}, wi, r);
    for (int k = 0; k < bands_; ++k) L[k] += f[std::size_t(k)] * T[k] / (pdf * ru_mean);
  }
}

}  // namespace vst::montecarlo
