// Direct light at points and single scattering along view segments (direct_light.h).
#include "solver/direct/direct_light.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/parallel.h"
#include "solver/direct/sampling.h"

namespace vst::direct {
namespace {

bool all_zero(const BandSpectrum& s) {
  for (int b = 0; b < s.size(); ++b)
    if (s[b] != 0) return false;
  return true;
}

// The lit part [a, b] of a ray segment for a spot cone (apex c, unit axis, cos of the half-angle
// > 0): the cone is convex, so the lit part is one interval; it is found from the roots of
// (v.axis)^2 - cos^2 |v|^2 = 0, v = x(s) - c, testing the pieces between them.
bool clip_to_cone(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, const glm::dvec3& axis,
                  double cos_cone, double& a, double& b) {
  const glm::dvec3 w = o - c;
  const double da = glm::dot(d, axis), wa = glm::dot(w, axis), c2 = cos_cone * cos_cone;
  const double qa = da * da - c2, qb = 2.0 * (wa * da - c2 * glm::dot(w, d)), qc = wa * wa - c2 * glm::dot(w, w);
  double cuts[4] = {a, b, a, a};
  int n = 2;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (qa != 0 && disc >= 0) {
    const double sq = std::sqrt(disc), q = -0.5 * (qb + std::copysign(sq, qb));
    const double r1 = q / qa, r2 = q != 0 ? qc / q : r1;
    for (double r : {r1, r2})
      if (r > a && r < b) cuts[n++] = r;
  } else if (qa == 0 && qb != 0) {
    const double r = -qc / qb;
    if (r > a && r < b) cuts[n++] = r;
  }
  // Insertion sort of the n <= 4 cuts (std::sort here trips GCC 12's -Warray-bounds under ASan).
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && cuts[j - 1] > cuts[j]; --j) std::swap(cuts[j - 1], cuts[j]);
  double lo = b, hi = a;
  for (int i = 0; i + 1 < n; ++i) {
    const double m = 0.5 * (cuts[i] + cuts[i + 1]);
    const glm::dvec3 v = w + m * d;
    if (glm::dot(v, axis) >= cos_cone * glm::length(v)) {
      lo = std::min(lo, cuts[i]);
      hi = std::max(hi, cuts[i + 1]);
    }
  }
  a = lo;
  b = hi;
  return hi > lo;
}

}  // namespace

DirectLight::DirectLight(const mesh::TetWalker& walker, const MediumOptics& medium, const SceneLights& lights,
                         DirectSettings settings)
    : walker_(walker), mesh_(walker.mesh()), medium_(medium), lights_(lights), settings_(settings),
      transmittance_(walker, medium, settings.tolerance) {
  require(settings.area_samples >= 1 && settings.scatter_samples >= 1 && settings.patch_points >= 1 &&
              settings.near_order >= 1 && settings.near_field >= 0,
          "DirectSettings: sample counts must be >= 1 and near_field >= 0");
  tet_rule(settings.tet_points);  // validates the rule size
  for (const SceneLight& l : lights)
    require(l.source->luminous_flux() >= 0 && (l.kind != SceneLight::Kind::Point ||
                                               l.point->chromaticity().size() == medium.num_bands()),
            "DirectLight: light and medium band counts differ");
  gauss_ = optics::gauss_legendre(settings.near_order);
  bool anisotropic = false;
  for (int b = 0; b < medium.num_bands(); ++b) anisotropic = anisotropic || !medium.phase(b).isotropic();
  if (medium.scatters() && anisotropic) {
    // h(theta) = mean over bands of p(-sin theta), 2048 bins over [-pi/2, pi/2].
    const int bins = 2048;
    std::vector<double> h(bins, 0.0);
    for (int i = 0; i < bins; ++i) {
      const double theta = -0.5 * std::numbers::pi + (i + 0.5) * std::numbers::pi / bins;
      for (int b = 0; b < medium.num_bands(); ++b) h[std::size_t(i)] += medium.phase(b).eval(-std::sin(theta));
      h[std::size_t(i)] = std::max(h[std::size_t(i)] / medium.num_bands(), 1e-300);
    }
    phase_table_.emplace(h);
  }
  light_tet_.assign(lights.size(), -1);
  for (std::size_t i = 0; i < lights.size(); ++i)
    if (lights[i].kind == SceneLight::Kind::Point) light_tet_[i] = walker.locate(lights[i].point->position());
}

void DirectLight::gather(const ScenePoint& x, const glm::dvec3& normal, std::uint64_t seed, bool volume,
                         const char* skip, IncidentDirect& out) const {
  const int nb = num_bands();
  const bool has_normal = glm::dot(normal, normal) > 0;
  auto add = [&](const BandSpectrum& value, const glm::dvec3& wi) {
    // value: the illuminance this sample brings at normal incidence (lx), wi towards the light.
    const double cos_n = has_normal ? std::max(0.0, glm::dot(normal, wi)) : 0.0;
    for (int b = 0; b < nb; ++b) {
      out.irradiance[b] += value[b] * cos_n;
      out.fluence[b] += value[b];
      for (int k = 0; k < 3; ++k) out.flux[std::size_t(k)][b] -= value[b] * wi[k];
    }
  };
  for (std::size_t li = 0; li < lights_.size(); ++li) {
    if (skip && skip[li]) continue;
    const SceneLight& l = lights_[li];
    if (l.kind == SceneLight::Kind::Point) {
      // Exact: one shadow ray, E = I(-wi) T cos / r^2.
      const glm::dvec3 v = l.point->position() - x.position;
      const double r = glm::length(v);
      if (!(r > 0)) continue;
      const glm::dvec3 wi = v / r;
      if (!volume && !(glm::dot(normal, wi) > 0)) continue;
      const double iy = l.point->luminous_intensity(-wi);
      if (!(iy > 0)) continue;
      BandSpectrum value = l.point->chromaticity() * (iy / (r * r));
      value *= transmittance_.along(x, wi, r);
      add(value, wi);
      continue;
    }
    // Area (and other non-delta) lights: k x k stratified samples of the light's own sampling.
    const int k = strata_side(settings_.area_samples), n = k * k;
    Rng rng(mix_seed(seed, li));
    for (int i = 0; i < n; ++i) {
      const lights::LightSample s = l.source->sample_incident(x.position, stratified_2d(i, k, rng));
      if (!(s.pdf > 0) || !(s.distance > 0) || all_zero(s.value)) continue;
      if (!volume && !(glm::dot(normal, s.wi) > 0)) continue;
      BandSpectrum value = s.value * (1.0 / (s.pdf * double(n)));
      value *= transmittance_.along(x, s.wi, s.distance);
      add(value, s.wi);
    }
  }
}

IncidentDirect DirectLight::incident(const ScenePoint& x, const glm::dvec3& normal, std::uint64_t seed) const {
  const int nb = num_bands();
  IncidentDirect out{BandSpectrum(nb), BandSpectrum(nb), {BandSpectrum(nb), BandSpectrum(nb), BandSpectrum(nb)}};
  gather(x, normal, seed, true, nullptr, out);
  return out;
}

BandSpectrum DirectLight::irradiance(const ScenePoint& x, const glm::dvec3& normal, std::uint64_t seed) const {
  const int nb = num_bands();
  IncidentDirect out{BandSpectrum(nb), BandSpectrum(nb), {BandSpectrum(nb), BandSpectrum(nb), BandSpectrum(nb)}};
  gather(x, normal, seed, false, nullptr, out);
  return out.irradiance;
}

std::vector<BandSpectrum> DirectLight::irradiance(std::span<const ScenePoint> points,
                                                  std::span<const glm::dvec3> normals, std::uint64_t seed) const {
  require(points.size() == normals.size(), "DirectLight::irradiance: one normal per point");
  std::vector<BandSpectrum> out(points.size());
  parallel_for(0, std::int64_t(points.size()), Schedule::dynamic(16), [&](std::int64_t i) {
    out[std::size_t(i)] = irradiance(points[std::size_t(i)], normals[std::size_t(i)], mix_seed(seed, std::uint64_t(i)));
  });
  return out;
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
    const int k = strata_side(ns), n = k * k;
    const glm::dvec3 mid = o + 0.5 * (seg.t0 + seg.t1) * d;
    for (int j = 0; j < n; ++j) {
      const glm::dvec2 u2 = stratified_2d(j, k, rng);
      const double u = (double(j) + rng.uniform()) / double(n);
      if (l.kind == SceneLight::Kind::Area && equi) {
        // A point q on the emitter first (uniform in area), then the distance equiangularly
        // towards q (Kulla & Fajardo 2012, sec. 4.3): pdf = pdf_s / A.
        const lights::LightSample at = l.area->sample_incident(mid, u2);
        if (!(at.distance > 0)) continue;
        const glm::dvec3 q = mid + at.wi * at.distance;
        const Equiangular eq(o, d, q, seg.t0, seg.t1, phase_table_ ? &*phase_table_ : nullptr);
        const double s = std::clamp(eq.sample(u), seg.t0, seg.t1), pdf = eq.pdf(s);
        const glm::dvec3 x = o + s * d, v = q - x;
        const double r = glm::length(v);
        if (!(r > 0) || !(pdf > 0)) continue;
        const glm::dvec3 wi = v / r;
        const double cos_l = -glm::dot(wi, l.area->normal());
        if (!(cos_l > 0)) continue;
        BandSpectrum value = l.area->radiance(u2, -wi) * (cos_l * l.area->area() / (r * r));
        if (all_zero(value)) continue;
        value *= transmittance_.along(ScenePoint{x, seg.tet, -1}, wi, r);
        scatter(s, wi, value, 1.0 / (pdf * double(n)));
      } else {
        // Uniform distance, then the light's own direction sampling from x(s).
        const double s = seg.t0 + u * (seg.t1 - seg.t0), pdf_s = 1.0 / (seg.t1 - seg.t0);
        const glm::dvec3 x = o + s * d;
        const lights::LightSample ls = l.source->sample_incident(x, u2);
        if (!(ls.pdf > 0) || !(ls.distance > 0) || all_zero(ls.value)) continue;
        BandSpectrum value = ls.value * (1.0 / ls.pdf);
        value *= transmittance_.along(ScenePoint{x, seg.tet, -1}, ls.wi, ls.distance);
        scatter(s, ls.wi, value, 1.0 / (pdf_s * double(n)));
      }
    }
  }
  return sum;
}

BandSpectrum DirectLight::in_scatter_path(const glm::dvec3& o, const glm::dvec3& dir,
                                          std::span<const PathSegment> segs, std::uint64_t seed) const {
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
    const auto it = std::lower_bound(segs.begin(), segs.end(), s,
                                     [](const PathSegment& g, double v) { return g.t1 < v; });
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
        v += medium_.sigma_s(g.tet, band) * std::exp(-(tau[std::size_t(i) * nbs + std::size_t(band)] +
                                                         beta * (sm - g.t0) + beta * r));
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
    // Area and other lights: the per-segment scheme of in_scatter applied to the whole ray.
    const int k = strata_side(ns), n = k * k;
    const glm::dvec3 mid = o + 0.5 * (t_begin + t_end) * d;
    for (int j = 0; j < n; ++j) {
      const glm::dvec2 u2 = stratified_2d(j, k, rng);
      const double u = (double(j) + rng.uniform()) / double(n);
      if (l.kind == SceneLight::Kind::Area && equi) {
        // A point q uniform in the emitter's area, then the distance equiangularly towards q
        // (Kulla & Fajardo 2012, sec. 4.3): pdf = pdf_s / A.
        const lights::LightSample at = l.area->sample_incident(mid, u2);
        if (!(at.distance > 0)) continue;
        const glm::dvec3 q = mid + at.wi * at.distance;
        const Equiangular eq(o, d, q, t_begin, t_end, phase_table_ ? &*phase_table_ : nullptr);
        build_guide(eq, q, t_begin, t_end);
        double g;
        const double s = std::clamp(eq.sample(sample_guide(u, g)), t_begin, t_end), pdf = eq.pdf(s) * g;
        const std::ptrdiff_t i = locate(s);
        if (i < 0 || !scatters_at(std::size_t(i))) continue;
        const glm::dvec3 x = o + s * d, v = q - x;
        const double r = glm::length(v);
        if (!(r > 0) || !(pdf > 0)) continue;
        const glm::dvec3 wi = v / r;
        const double cos_l = -glm::dot(wi, l.area->normal());
        if (!(cos_l > 0)) continue;
        BandSpectrum value = l.area->radiance(u2, -wi) * (cos_l * l.area->area() / (r * r));
        if (all_zero(value)) continue;
        value *= transmittance_.along(ScenePoint{x, segs[std::size_t(i)].tet, -1}, wi, r);
        scatter(std::size_t(i), s, wi, value, 1.0 / (pdf * double(n)));
      } else {
        // Uniform distance over the ray, then the light's own direction sampling from x(s).
        const double s = t_begin + u * (t_end - t_begin), pdf_s = 1.0 / (t_end - t_begin);
        const std::ptrdiff_t i = locate(s);
        if (i < 0 || !scatters_at(std::size_t(i))) continue;
        const glm::dvec3 x = o + s * d;
        const lights::LightSample ls = l.source->sample_incident(x, u2);
        if (!(ls.pdf > 0) || !(ls.distance > 0) || all_zero(ls.value)) continue;
        BandSpectrum value = ls.value * (1.0 / ls.pdf);
        value *= transmittance_.along(ScenePoint{x, segs[std::size_t(i)].tet, -1}, ls.wi, ls.distance);
        scatter(std::size_t(i), s, ls.wi, value, 1.0 / (pdf_s * double(n)));
      }
    }
  }
  return sum;
}

ViewRay DirectLight::in_scatter_ray(const glm::dvec3& origin, const glm::dvec3& dir, double t_max,
                                    std::int32_t start_tet, std::uint64_t seed) const {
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
