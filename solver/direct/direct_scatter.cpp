// Single scattering of direct light along view rays (direct_light.h, (b)): per segment
// (in_scatter), per whole ray (in_scatter_path) and along a walked ray (in_scatter_ray).
#include "solver/direct/direct_light.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "solver/direct/cone_clip.h"
#include "solver/direct/sampling.h"

namespace vst::direct {

// Single scattering of one area (or other non-point) light along range.origin + s
// range.direction, range.t0 <= s <= range.t1: k x k stratified samples (k^2 >= scatter_samples),
// each drawing from rng its light sample u2 and then its distance variable u. With equiangular
// sampling an area light first gives a point q uniform in its area (as seen from the range's
// midpoint), then the distance is equiangular towards q (Kulla & Fajardo 2012, sec. 4.3: pdf =
// pdf_s / A); otherwise the distance is uniform and the light samples its own direction from
// x(s). What in_scatter (one segment) and in_scatter_path (a whole ray) differ in comes in as
//   guide(eq, q, u, g): the equiangular variable for u, and its density g (to multiply the pdf)
//   locate(s):          the Piece holding s, index < 0 where nothing there can scatter
//   scatter(index, s, wi, value, weight): adds the event (value: illuminance at x(s) from wi)
template <class Guide, class Locate, class Scatter>
void DirectLight::area_in_scatter(const SceneLight& l, const ViewSegment& range, Rng& rng, const Guide& guide,
                                  const Locate& locate, const Scatter& scatter) const {
  const glm::dvec3 o = range.origin, d = range.direction;
  const double a = range.t0, b = range.t1;
  const bool equi = settings_.scatter_sampling == ScatterSampling::Equiangular;
  const int k = strata_side(settings_.scatter_samples), n = k * k;
  const glm::dvec3 mid = o + 0.5 * (a + b) * d;
  for (int j = 0; j < n; ++j) {
    const glm::dvec2 u2 = stratified_2d(j, k, rng);
    const double u = (double(j) + rng.uniform()) / double(n);
    if (l.kind == SceneLight::Kind::Area && equi) {
      const lights::LightSample at = l.area->sample_incident(mid, u2);
      if (!(at.distance > 0)) continue;
      const glm::dvec3 q = mid + at.wi * at.distance;
      const Equiangular eq(o, d, q, a, b, phase_table_ ? &*phase_table_ : nullptr);
      double g = 1;
      const double s = std::clamp(eq.sample(guide(eq, q, u, g)), a, b), pdf = eq.pdf(s) * g;
      const Piece piece = locate(s);
      if (piece.index < 0) continue;
      const glm::dvec3 x = o + s * d, v = q - x;
      const double r = glm::length(v);
      if (!(r > 0) || !(pdf > 0)) continue;
      const glm::dvec3 wi = v / r;
      const double cos_l = -glm::dot(wi, l.area->normal());
      if (!(cos_l > 0)) continue;
      BandSpectrum value = l.area->radiance(u2, -wi) * (cos_l * l.area->area() / (r * r));
      if (all_zero(value)) continue;
      value *= transmittance_.along(ScenePoint{x, piece.tet, -1}, wi, r);
      scatter(std::size_t(piece.index), s, wi, value, 1.0 / (pdf * double(n)));
    } else {
      const double s = a + u * (b - a), pdf_s = 1.0 / (b - a);
      const Piece piece = locate(s);
      if (piece.index < 0) continue;
      const glm::dvec3 x = o + s * d;
      const lights::LightSample ls = l.source->sample_incident(x, u2);
      if (!(ls.pdf > 0) || !(ls.distance > 0) || all_zero(ls.value)) continue;
      BandSpectrum value = ls.value * (1.0 / ls.pdf);
      value *= transmittance_.along(ScenePoint{x, piece.tet, -1}, ls.wi, ls.distance);
      scatter(std::size_t(piece.index), s, ls.wi, value, 1.0 / (pdf_s * double(n)));
    }
  }
}

BandSpectrum DirectLight::in_scatter(const ViewSegment& seg, std::uint64_t seed) const {
  const int nb = num_bands();
  BandSpectrum sum(nb);
  if (medium_.is_vacuum() || !medium_.scatters() || !(seg.t1 > seg.t0) || seg.tet < 0) return sum;
  double sigma[optics::kMaxBands], beta[optics::kMaxBands];
  bool any = false;
  for (int b = 0; b < nb; ++b) {
    sigma[b] = medium_.sigma_s(seg.tet, b);
    beta[b] = medium_.extinction(seg.tet, b);
    any = any || sigma[b] > 0;
  }
  if (!any) return sum;
  const bool equi = settings_.scatter_sampling == ScatterSampling::Equiangular;
  const glm::dvec3 o = seg.origin, d = seg.direction;
  // One scattering event at distance s with the light arriving along wi (towards the light):
  // adds e^{-beta (s - t0)} sigma_s p(wi . d) value / pdf; value is the illuminance at x(s).
  auto scatter = [&](double s, const glm::dvec3& wi, const BandSpectrum& value, double weight) {
    const double mu = glm::dot(wi, d);  // cos between light travel (-wi) and the way to the eye (-d)
    for (int b = 0; b < nb; ++b)
      if (sigma[b] > 0 && value[b] != 0)
        sum[b] += std::exp(-beta[b] * (s - seg.t0)) * sigma[b] * medium_.phase(b).eval(mu) * value[b] * weight;
  };
  const int ns = settings_.scatter_samples;
  Rng rng(seed);
  for (std::size_t li = 0; li < lights_.size(); ++li) {
    const SceneLight& l = lights_[li];
    if (l.kind == SceneLight::Kind::Point) {
      const glm::dvec3 c = l.point->position();
      double a = seg.t0, b = seg.t1;
      // Only the lit part of the segment can scatter a spot's light (its intensity is 0 outside).
      if (l.cone_cos > 0 && !clip_to_cone(o, d, c, l.cone_axis, l.cone_cos, a, b)) continue;
      const Equiangular eq(o, d, c, a, b, phase_table_ ? &*phase_table_ : nullptr);
      for (int j = 0; j < ns; ++j) {
        const double u = (double(j) + rng.uniform()) / double(ns);
        double s, pdf;
        if (equi) {
          s = std::clamp(eq.sample(u), a, b);
          pdf = eq.pdf(s);
        } else {
          s = a + u * (b - a);
          pdf = 1.0 / (b - a);
        }
        const glm::dvec3 x = o + s * d, v = c - x;
        const double r = glm::length(v);
        if (!(r > 0) || !(pdf > 0)) continue;
        const glm::dvec3 wi = v / r;
        const double iy = l.point->luminous_intensity(-wi);
        if (!(iy > 0)) continue;
        BandSpectrum value = l.point->chromaticity() * (iy / (r * r));
        value *= transmittance_.along(ScenePoint{x, seg.tet, -1}, wi, r);
        scatter(s, wi, value, 1.0 / (pdf * double(ns)));
      }
      continue;
    }
    // Area and other lights: one segment, the whole of it in seg.tet (which scatters: `any`).
    area_in_scatter(
        l, seg, rng, [](const Equiangular&, const glm::dvec3&, double u, double&) { return u; },
        [&](double) {
          return Piece{0, seg.tet};
        },
        [&](std::size_t, double s, const glm::dvec3& wi, const BandSpectrum& value, double weight) {
          scatter(s, wi, value, weight);
        });
  }
  return sum;
}

BandSpectrum DirectLight::in_scatter_path(const glm::dvec3& o, const glm::dvec3& dir, std::span<const PathSegment> segs,
                                          std::uint64_t seed) const {
  const int nb = num_bands();
  BandSpectrum sum(nb);
  if (medium_.is_vacuum() || !medium_.scatters() || segs.empty()) return sum;
  const glm::dvec3 d = glm::normalize(dir);
  const std::size_t nbs = std::size_t(nb);
  // Prefix optical depth per segment and band: T(t_begin -> s) is exact for a piecewise
  // constant extinction, exp(-(tau[i] + beta_i (s - t0_i))) for s in segment i.
  std::vector<double> tau(segs.size() * nbs);
  std::array<double, optics::kMaxBands> acc{};
  bool any = false;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const PathSegment& g = segs[i];
    const double l = std::max(0.0, g.t1 - g.t0);
    for (int b = 0; b < nb; ++b) {
      tau[i * nbs + std::size_t(b)] = acc[std::size_t(b)];
      if (g.tet < 0) continue;
      acc[std::size_t(b)] += medium_.extinction(g.tet, b) * l;
      any = any || (l > 0 && medium_.sigma_s(g.tet, b) > 0);
    }
  }
  if (!any) return sum;
  const double t_begin = segs.front().t0, t_end = segs.back().t1;
  if (!(t_end > t_begin)) return sum;
  const bool equi = settings_.scatter_sampling == ScatterSampling::Equiangular;
  // One scattering event at s with light arriving along wi: T(eye -> s) sigma_s(tet) p(wi . d)
  // value weight. The segment holding s is found by binary search; a sample in no segment (a
  // gap, outside the fluid) carries no medium and adds nothing, which keeps it unbiased.
  auto locate = [&](double s) -> std::ptrdiff_t {
    const auto it = std::lower_bound(segs.begin(), segs.end(), s, [](const PathSegment& g, double v) { return g.t1 < v; });
    if (it == segs.end() || s < it->t0 || it->tet < 0 || !(it->t1 > it->t0)) return -1;
    return it - segs.begin();
  };
  auto scatter = [&](std::size_t i, double s, const glm::dvec3& wi, const BandSpectrum& value, double weight) {
    const PathSegment& g = segs[i];
    const double mu = glm::dot(wi, d);
    for (int b = 0; b < nb; ++b) {
      const double sig = medium_.sigma_s(g.tet, b);
      if (sig > 0 && value[b] != 0) {
        const double t = tau[i * nbs + std::size_t(b)] + medium_.extinction(g.tet, b) * (s - g.t0);
        sum[b] += std::exp(-t) * sig * medium_.phase(b).eval(mu) * value[b] * weight;
      }
    }
  };
  // Whether a sample at segment i can add anything (skips the shadow ray where sigma_s = 0).
  auto scatters_at = [&](std::size_t i) {
    for (int b = 0; b < nb; ++b)
      if (medium_.sigma_s(segs[i].tet, b) > 0) return true;
    return false;
  };
  // Equiangular sampling alone leaves the factor T(eye -> s) sigma_s(s) T(s -> light) to the
  // estimate; over a whole ray that factor varies by e^{-beta L}, which the old one-sample-per-
  // tet scheme hid by stratification. So the equiangular variable u in [0, 1] (Kulla & Fajardo
  // 2012, eq. 5-6) is itself importance-sampled from a piecewise-constant table of that factor
  // at kGuideBins bin midpoints (eye side exact from the prefix depths, light side e^{-beta r}
  // with the local beta: only the pdf's shape, so any error there costs noise, never bias).
  // pdf(s) = pdf_eq(s) g(u). Bins are floored at 1e-3 of the largest so none has probability 0.
  constexpr int kGuideBins = 64;
  std::array<double, kGuideBins + 1> cdf{};
  auto build_guide = [&](const Equiangular& eq, const glm::dvec3& c, double a, double b) {
    double wmax = 0;
    std::array<double, kGuideBins> w{};
    for (int k = 0; k < kGuideBins; ++k) {
      const double sm = std::clamp(eq.sample((k + 0.5) / kGuideBins), a, b);
      const std::ptrdiff_t i = locate(sm);
      if (i < 0) continue;
      const PathSegment& g = segs[std::size_t(i)];
      const double r = glm::length(c - (o + sm * d));
      double v = 0;
      for (int band = 0; band < nb; ++band) {
        const double beta = medium_.extinction(g.tet, band);
        v += medium_.sigma_s(g.tet, band) *
            std::exp(-(tau[std::size_t(i) * nbs + std::size_t(band)] + beta * (sm - g.t0) + beta * r));
      }
      w[std::size_t(k)] = v;
      wmax = std::max(wmax, v);
    }
    cdf[0] = 0;
    for (int k = 0; k < kGuideBins; ++k)
      cdf[std::size_t(k) + 1] = cdf[std::size_t(k)] + (wmax > 0 ? std::max(w[std::size_t(k)], 1e-3 * wmax) : 1.0);
  };
  // u in [0, 1) -> the equiangular variable and its density g.
  auto sample_guide = [&](double u, double& g) {
    const double total = cdf[kGuideBins], x = u * total;
    int k = int(std::upper_bound(cdf.begin() + 1, cdf.end(), x) - cdf.begin()) - 1;
    k = std::clamp(k, 0, kGuideBins - 1);
    const double wk = cdf[std::size_t(k) + 1] - cdf[std::size_t(k)];
    g = wk * kGuideBins / total;
    return std::clamp((double(k) + (x - cdf[std::size_t(k)]) / wk) / kGuideBins, 0.0, 1.0);
  };
  const int ns = settings_.scatter_samples;
  for (std::size_t li = 0; li < lights_.size(); ++li) {
    const SceneLight& l = lights_[li];
    // One stream per light: adding a light leaves the others' samples unchanged.
    Rng rng(mix_seed(seed, li));
    if (l.kind == SceneLight::Kind::Point) {
      const glm::dvec3 c = l.point->position();
      double a = t_begin, b = t_end;
      // Only the lit part of the ray can scatter a spot's light (its intensity is 0 outside).
      if (l.cone_cos > 0 && !clip_to_cone(o, d, c, l.cone_axis, l.cone_cos, a, b)) continue;
      // Equiangular about the closest approach over the whole ray (Kulla & Fajardo 2012): the
      // pdf follows 1/r^2 (x the band-mean phase), the part of the integrand that varies most.
      const Equiangular eq(o, d, c, a, b, phase_table_ ? &*phase_table_ : nullptr);
      if (equi) build_guide(eq, c, a, b);
      for (int j = 0; j < ns; ++j) {
        const double u = (double(j) + rng.uniform()) / double(ns);
        double s, pdf;
        if (equi) {
          double g;
          s = std::clamp(eq.sample(sample_guide(u, g)), a, b);
          pdf = eq.pdf(s) * g;
        } else {
          s = a + u * (b - a);
          pdf = 1.0 / (b - a);
        }
        const std::ptrdiff_t i = locate(s);
        if (i < 0 || !scatters_at(std::size_t(i))) continue;
        const glm::dvec3 x = o + s * d, v = c - x;
        const double r = glm::length(v);
        if (!(r > 0) || !(pdf > 0)) continue;
        const glm::dvec3 wi = v / r;
        const double iy = l.point->luminous_intensity(-wi);
        if (!(iy > 0)) continue;
        BandSpectrum value = l.point->chromaticity() * (iy / (r * r));
        value *= transmittance_.along(ScenePoint{x, segs[std::size_t(i)].tet, -1}, wi, r);
        scatter(std::size_t(i), s, wi, value, 1.0 / (pdf * double(ns)));
      }
      continue;
    }
    // Area and other lights: the per-segment scheme of in_scatter applied to the whole ray,
    // the distance guided by the ray's transmittance and scattering (build_guide above).
    area_in_scatter(
        l, ViewSegment{o, d, t_begin, t_end, -1}, rng,
        [&](const Equiangular& eq, const glm::dvec3& q, double u, double& g) {
          build_guide(eq, q, t_begin, t_end);
          return sample_guide(u, g);
        },
        [&](double s) {
          const std::ptrdiff_t i = locate(s);
          return i < 0 || !scatters_at(std::size_t(i)) ? Piece{} : Piece{i, segs[std::size_t(i)].tet};
        },
        scatter);
  }
  return sum;
}

ViewRay DirectLight::in_scatter_ray(const glm::dvec3& origin, const glm::dvec3& dir, double t_max, std::int32_t start_tet,
                                    std::uint64_t seed) const {
  const int nb = num_bands();
  ViewRay out{BandSpectrum(nb), BandSpectrum(nb, 1.0), {}};
  const glm::dvec3 d = glm::normalize(dir);
  std::uint64_t index = 0;
  out.walk = walker_.walk(origin, d, t_max, start_tet, [&](const mesh::RaySegment& s) {
    if (!(s.t1 > s.t0)) return true;
    const BandSpectrum ls = in_scatter(ViewSegment{origin, d, s.t0, s.t1, s.tet}, mix_seed(seed, index++));
    double largest = 0;
    for (int b = 0; b < nb; ++b) {
      out.in_scatter[b] += out.transmittance[b] * ls[b];
      out.transmittance[b] *= std::exp(-medium_.extinction(s.tet, b) * (s.t1 - s.t0));
      largest = std::max(largest, out.transmittance[b]);
    }
    return largest > 1e-20;
  });
  return out;
}

}  // namespace vst::direct
