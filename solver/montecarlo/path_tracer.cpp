// The path loop of PathTracer: free flights, collisions, wall hits, next-event estimation and
// direction sampling with hero-band spectral MIS (path_tracer.h). Notation per path prefix x̄
// sampled with hero band h (PBRT 4th ed. sec. 14.2, "r_u" and "r_l"):
//   beta[b] = f_b(x̄) / p_h(x̄)          throughput of band b over the hero's path pdf
//   ru[k]   = p_k(x̄) / p_h(x̄)          pdf the path would have had with hero k
//   rl      = mean_k p_k(x̄_prev) / p_h(x̄)  the light-sampling technique's pdf of the current
//             segment without its light pdf (0 where no light sampling competes)
// A contribution f_b / (mean_k p_k) is then beta[b] / mean(ru), and an area-light hit by
// unidirectional sampling is weighted beta[b] / (mean(ru) + rl p_light): the balance heuristic
// over (band, technique), whose NEE counterpart has the same denominator.
#include "solver/montecarlo/path_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "solver/montecarlo/free_flight.h"
#include "solver/montecarlo/path_state.h"

namespace vst::montecarlo {

namespace {
constexpr double kPi = std::numbers::pi;

// Cosine-weighted direction about unit n (Malley's method), pdf (n . w) / pi.
glm::dvec3 cosine_hemisphere(const glm::dvec3& n, glm::dvec2 u) {
  const double r = std::sqrt(u.x), phi = 2.0 * kPi * u.y;
  const double z = std::sqrt(std::max(0.0, 1.0 - u.x));
  // Orthonormal frame about n (Duff et al. 2017).
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  const glm::dvec3 t(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x), s(b, sign + n.y * n.y * a, -n.y);
  return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * s + z * n);
}
}  // namespace

PathStats& PathStats::operator+=(const PathStats& o) {
  paths += o.paths;
  vertices += o.vertices;
  tet_steps += o.tet_steps;
  shadow_rays += o.shadow_rays;
  capped += o.capped;
  lost += o.lost;
  return *this;
}

PathTracer::PathTracer(const mesh::TetWalker& walker, const direct::MediumOptics& medium, const direct::SceneLights& lights,
                       SurfaceProperties surfaces, PathTracerSettings settings)
    : walker_(walker),
      mesh_(walker.mesh()),
      medium_(medium),
      lights_(lights),
      surfaces_(std::move(surfaces)),
      settings_(settings),
      transmittance_(walker, medium, settings.tolerance),
      bands_(medium.num_bands()) {
  require(bands_ > 0 && bands_ <= optics::kMaxBands, "PathTracer: band count out of range");
  require(surfaces_.num_bands == bands_, "PathTracer: surfaces and medium have different band counts");
  require(medium.is_vacuum() || medium.num_tets() == mesh_.num_tets(), "PathTracer: medium does not match the mesh");
  require(settings.rr_depth >= 0 && settings.max_depth >= 1 && settings.rr_min_survival > 0 &&
              settings.rr_min_survival <= 1 && settings.rr_threshold > 0,
          "PathTracer: rr_depth >= 0, max_depth >= 1, rr_threshold > 0 and 0 < rr_min_survival <= 1");
  surfaces_.validate(mesh_.patches.size());
  for (const direct::SceneLight& l : lights) {
    const lights::LightSample probe = l.source->sample_incident(glm::dvec3(0), glm::dvec2(0.5));
    require(probe.value.size() == bands_, "PathTracer: a light has a different band count");
  }

  light_of_patch_.assign(mesh_.patches.size(), -1);
  frames_.resize(lights.size());
  for (std::size_t l = 0; l < lights.size(); ++l) {
    const direct::SceneLight& s = lights[l];
    if (s.kind != direct::SceneLight::Kind::Area || s.region < 0) continue;
    // The rectangle from the emitter's own position sampling (origin + u edge_u + v edge_v), so
    // texture coordinates of a hit are those the emitter samples.
    const glm::dvec2 c(0.5);
    AreaFrame& f = frames_[l];
    f.origin = s.area->sample_emission({0, 0}, c).origin;
    f.edge_u = s.area->sample_emission({1, 0}, c).origin - f.origin;
    f.edge_v = s.area->sample_emission({0, 1}, c).origin - f.origin;
    for (std::size_t p = 0; p < mesh_.patches.size(); ++p)
      if (mesh_.patches[p].region == s.region) light_of_patch_[p] = int(l);
  }

  patch_faces_.resize(mesh_.patches.size());
  patch_cdf_.resize(mesh_.patches.size());
  for (std::size_t b = 0; b < mesh_.boundary_faces.size(); ++b) {
    const auto p = std::size_t(mesh_.boundary_face_patch[b]);
    patch_faces_[p].push_back(std::int32_t(b));
    const double prev = patch_cdf_[p].empty() ? 0.0 : patch_cdf_[p].back();
    patch_cdf_[p].push_back(prev + mesh_.boundary_face_area(b));
  }
  for (auto& c : patch_cdf_)
    for (double& v : c) v /= c.back();

  bool points = false, anisotropic = false;
  for (const direct::SceneLight& l : lights) points = points || l.kind == direct::SceneLight::Kind::Point;
  for (int b = 0; b < bands_; ++b) anisotropic = anisotropic || !medium.phase(b).isotropic();
  ray_nee_ = points && !medium.is_vacuum() && medium.scatters();
  if (ray_nee_ && anisotropic) {
    // h(theta) = band mean of p(-sin theta) on 2048 bins, as solver/direct/direct_light.cpp.
    const int bins = 2048;
    std::vector<double> h(bins, 0.0);
    for (int i = 0; i < bins; ++i) {
      const double theta = -0.5 * kPi + (i + 0.5) * kPi / bins;
      for (int b = 0; b < bands_; ++b) h[std::size_t(i)] += medium.phase(b).eval(-std::sin(theta));
      h[std::size_t(i)] = std::max(h[std::size_t(i)] / bands_, 1e-300);
    }
    phase_table_.emplace(h);
  }
}

bool PathTracer::eval(const Vertex& v, const glm::dvec3& wi, double* f, double* pdf) const {
  switch (v.kind) {
    case Vertex::Kind::Medium: {
      // Light arrives travelling along -wi and leaves along -w: mu = wi . w (p is symmetric).
      const double mu = std::clamp(glm::dot(wi, v.w), -1.0, 1.0);
      bool any = false;
      for (int b = 0; b < bands_; ++b) {
        pdf[b] = medium_.phase(b).eval(mu);
        f[b] = medium_.sigma_s(v.tet, b) * pdf[b];
        any = any || f[b] > 0 || pdf[b] > 0;
      }
      return any;
    }
    case Vertex::Kind::Surface: {
      const double c = glm::dot(v.n, wi);
      if (!(c > 0)) return false;
      const std::size_t row = std::size_t(v.patch) * std::size_t(bands_);
      for (int b = 0; b < bands_; ++b) {
        f[b] = surfaces_.reflectance[row + std::size_t(b)] * c / kPi;
        pdf[b] = c / kPi;
      }
      return true;
    }
    case Vertex::Kind::Fluence:
      for (int b = 0; b < bands_; ++b) {
        f[b] = 1.0;
        pdf[b] = 1.0 / (4.0 * kPi);
      }
      return true;
    case Vertex::Kind::Irradiance: {
      const double c = glm::dot(v.n, wi);
      if (!(c > 0)) return false;
      for (int b = 0; b < bands_; ++b) {
        f[b] = c;
        pdf[b] = c / kPi;
      }
      return true;
    }
  }
  return false;
}

glm::dvec3 PathTracer::sample_dir(const Vertex& v, int hero, Rng& rng) const {
  const glm::dvec2 u = rng.uniform2();
  switch (v.kind) {
    case Vertex::Kind::Medium: return medium_.phase(hero).sample_direction(v.w, u.x, u.y);
    case Vertex::Kind::Fluence: return lights::uniform_sphere(u);
    default: return cosine_hemisphere(v.n, u);
  }
}

void PathTracer::add_wall_emission(const State& st, std::int32_t face, const glm::dvec3& x, const glm::dvec3& d,
                                   BandSpectrum& L) const {
  const std::int32_t patch = mesh_.boundary_face_patch[std::size_t(face)];
  const double ru_mean = band_mean(st.ru);
  const int l = light_of_patch_[std::size_t(patch)];
  if (l >= 0 && !(settings_.collided_only && st.depth == 0)) {
    const direct::SceneLight& light = lights_[std::size_t(l)];
    const AreaFrame& fr = frames_[std::size_t(l)];
    const glm::dvec3 q = x - fr.origin;
    const glm::dvec2 uv(std::clamp(glm::dot(q, fr.edge_u) / glm::dot(fr.edge_u, fr.edge_u), 0.0, 1.0),
                        std::clamp(glm::dot(q, fr.edge_v) / glm::dot(fr.edge_v, fr.edge_v), 0.0, 1.0));
    const BandSpectrum Le = light.area->radiance(uv, -d);
    const double denom = ru_mean + (st.rl > 0 ? st.rl * light.source->pdf_incident(st.prev_x, d) : 0.0);
    for (int b = 0; b < bands_; ++b) L[b] += st.beta[b] * Le[b] / denom;
  }
  std::array<double, optics::kMaxBands> e{};
  if (surfaces_.emission_at) {
    surfaces_.emission_at(patch, x, e.data());
  } else {
    const std::size_t row = std::size_t(patch) * std::size_t(bands_);
    for (int b = 0; b < bands_; ++b) e[std::size_t(b)] = surfaces_.emission[row + std::size_t(b)];
  }
  for (int b = 0; b < bands_; ++b) L[b] += st.beta[b] * e[std::size_t(b)] / ru_mean;
}

void PathTracer::trace(State& st, Vertex v, glm::dvec3 d, Rng& rng, BandSpectrum& L, PathStats& stats) const {
  std::array<double, optics::kMaxBands> f{}, pdf{};
  const int h = st.hero;
  std::vector<direct::PathSegment> segments;
  for (;;) {
    const direct::ScenePoint from{v.x, v.tet, v.face};
    // Scattering of point lights along this ray is the next vertex's (depth + 1) event.
    const bool ray = ray_nee_ && st.depth < settings_.max_depth;
    const Flight fl = free_flight(walker_, medium_, from, d, h, rng.uniform(), ray ? &segments : nullptr);
    stats.tet_steps += fl.steps;
    if (fl.end == Flight::End::Lost) {
      ++stats.lost;
      return;
    }
    if (ray) ray_event(st, v.x, d, segments, rng, L, stats);
    const double th = fl.tau[h];
    const glm::dvec3 x = v.x + fl.t * d;
    if (fl.end == Flight::End::Collision) {
      // Collision density beta_k T_k for hero k: beta *= T_b / (beta_h T_h), ru *= ratio.
      const double* ext = medium_.extinction_row(fl.tet);
      const double bh = ext[h];
      for (int b = 0; b < bands_; ++b) {
        const double r = std::exp(th - fl.tau[b]) / bh;
        st.beta[b] *= r;
        st.ru[b] *= ext[b] * r;
      }
      if (medium_.emits()) {
        const double ru_mean = band_mean(st.ru);
        for (int b = 0; b < bands_; ++b) L[b] += st.beta[b] * medium_.emission(fl.tet, b) / ru_mean;
      }
      if (++st.depth > settings_.max_depth) {
        ++stats.capped;
        return;
      }
      v = Vertex{Vertex::Kind::Medium, x, fl.tet, -1, -1, glm::dvec3(0), d};
    } else {
      // Escape to the wall: probability T_k for hero k.
      for (int b = 0; b < bands_; ++b) {
        const double r = std::exp(th - fl.tau[b]);
        st.beta[b] *= r;
        st.ru[b] *= r;
      }
      st.rl *= std::exp(th);
      add_wall_emission(st, fl.face, x, d, L);
      const std::int32_t patch = mesh_.boundary_face_patch[std::size_t(fl.face)];
      if (surfaces_.open[std::size_t(patch)]) return;  // an opening absorbs
      if (++st.depth > settings_.max_depth) {
        ++stats.capped;
        return;
      }
      v = Vertex{Vertex::Kind::Surface, x, fl.tet, fl.face, patch, -mesh_.boundary_face_normal(std::size_t(fl.face)),
                 glm::dvec3(0)};
    }
    ++stats.vertices;

    // Russian roulette on the MIS-weighted throughput after the vertex's albedo.
    const double ru_mean = band_mean(st.ru);
    double best = 0;
    for (int b = 0; b < bands_; ++b) {
      const double a = v.kind == Vertex::Kind::Medium
          ? medium_.sigma_s(v.tet, b)
          : surfaces_.reflectance[std::size_t(v.patch) * std::size_t(bands_) + std::size_t(b)];
      best = std::max(best, st.beta[b] * a / ru_mean);
    }
    if (!(best > 0)) return;
    if (st.depth > settings_.rr_depth) {
      const double q = std::clamp(best / settings_.rr_threshold, settings_.rr_min_survival, 1.0);
      if (rng.uniform() >= q) return;
      st.beta *= 1.0 / q;
    }

    next_event(v, st, ray_nee_ && v.kind == Vertex::Kind::Medium, rng, L, stats);

    const glm::dvec3 wi = sample_dir(v, h, rng);
    if (!eval(v, wi, f.data(), pdf.data()) || !(pdf[std::size_t(h)] > 0)) return;
    const double ph = pdf[std::size_t(h)];
    st.rl = ru_mean / ph;
    for (int b = 0; b < bands_; ++b) {
      st.beta[b] *= f[std::size_t(b)] / ph;
      st.ru[b] *= pdf[std::size_t(b)] / ph;
    }
    st.prev_x = v.x;
    d = wi;
  }
}

PathTracer::State PathTracer::start_state(Rng& rng) const {
  State st;
  st.hero = std::min(bands_ - 1, int(rng.uniform() * bands_));
  st.beta = BandSpectrum(bands_, 1.0);
  st.ru = BandSpectrum(bands_, 1.0);
  return st;
}

BandSpectrum PathTracer::sample_radiance(const glm::dvec3& origin, const glm::dvec3& dir, std::int32_t start_tet,
                                         std::uint64_t seed, PathStats& stats) const {
  Rng rng(seed);
  State st = start_state(rng);
  st.prev_x = origin;
  BandSpectrum L(bands_);
  ++stats.paths;
  // The eye: no light sampling competes with the first segment (rl = 0).
  Vertex eye{Vertex::Kind::Fluence, origin, start_tet, -1, -1, glm::dvec3(0), glm::dvec3(0)};
  trace(st, eye, glm::normalize(dir), rng, L, stats);
  return L;
}

BandSpectrum PathTracer::sample_from(const Vertex& v0, std::uint64_t seed, PathStats& stats) const {
  Rng rng(seed);
  State st = start_state(rng);
  st.prev_x = v0.x;
  BandSpectrum L(bands_);
  ++stats.paths;
  // Light reaching x straight from a source is uncollided: collided_only leaves it out here
  // (and add_wall_emission drops the depth-0 area-light hits with it).
  if (!settings_.collided_only) next_event(v0, st, false, rng, L, stats);
  std::array<double, optics::kMaxBands> f{}, pdf{};
  const glm::dvec3 wi = sample_dir(v0, st.hero, rng);
  if (!eval(v0, wi, f.data(), pdf.data()) || !(pdf[std::size_t(st.hero)] > 0)) return L;
  const double ph = pdf[std::size_t(st.hero)];
  st.rl = settings_.collided_only ? 0.0 : band_mean(st.ru) / ph;
  for (int b = 0; b < bands_; ++b) st.beta[b] *= f[std::size_t(b)] / ph;
  trace(st, v0, wi, rng, L, stats);
  return L;
}

direct::ScenePoint PathTracer::located(const direct::ScenePoint& x) const {
  direct::ScenePoint p = x;
  if (p.boundary_face >= 0) {
    if (p.tet < 0) p.tet = mesh_.boundary_face_tet[std::size_t(p.boundary_face)];
    return p;
  }
  if (p.tet < 0 || !walker_.contains(p.tet, p.position)) p.tet = walker_.locate(p.position);
  require(p.tet >= 0, "PathTracer: the point lies outside the fluid");
  return p;
}

BandSpectrum PathTracer::sample_fluence(const direct::ScenePoint& x, std::uint64_t seed, PathStats& stats) const {
  require(x.boundary_face < 0, "PathTracer::fluence needs a point in the fluid, not on a wall");
  const direct::ScenePoint p = located(x);
  return sample_from(Vertex{Vertex::Kind::Fluence, p.position, p.tet, -1, -1, glm::dvec3(0), glm::dvec3(0)}, seed, stats);
}

BandSpectrum PathTracer::sample_irradiance(const direct::ScenePoint& x, const glm::dvec3& normal, std::uint64_t seed,
                                           PathStats& stats) const {
  const direct::ScenePoint p = located(x);
  return sample_from(
      Vertex{Vertex::Kind::Irradiance, p.position, p.tet, p.boundary_face, -1, glm::normalize(normal), glm::dvec3(0)}, seed,
      stats);
}

BandSpectrum PathTracer::sample_patch_irradiance(std::int32_t patch, std::uint64_t seed, PathStats& stats) const {
  require(patch >= 0 && std::size_t(patch) < patch_faces_.size() && !patch_faces_[std::size_t(patch)].empty(),
          "PathTracer: patch without boundary faces");
  // Uniform in area: a face by its area, a point uniform in it; its own stream (seed ^ ~0).
  Rng rng(mix_seed(seed, ~std::uint64_t{0}));
  const auto& cdf = patch_cdf_[std::size_t(patch)];
  const std::size_t i = std::size_t(std::upper_bound(cdf.begin(), cdf.end(), rng.uniform()) - cdf.begin());
  const std::int32_t face = patch_faces_[std::size_t(patch)][std::min(i, cdf.size() - 1)];
  const auto& fv = mesh_.boundary_faces[std::size_t(face)];
  const glm::dvec2 b = direct::square_to_triangle(rng.uniform2());
  const glm::dvec3 x = b.x * mesh_.points[std::size_t(fv[0])] + b.y * mesh_.points[std::size_t(fv[1])] +
      (1.0 - b.x - b.y) * mesh_.points[std::size_t(fv[2])];
  const direct::ScenePoint p{x, mesh_.boundary_face_tet[std::size_t(face)], face};
  return sample_irradiance(p, -mesh_.boundary_face_normal(std::size_t(face)), seed, stats);
}

BandSpectrum PathTracer::sample_tet_fluence(std::int32_t tet, std::uint64_t seed, PathStats& stats) const {
  require(tet >= 0 && std::size_t(tet) < mesh_.num_tets(), "PathTracer: tet index out of range");
  // Uniform in the tet: barycentrics from the spacings of three sorted uniforms (Dirichlet(1,1,1,1)).
  Rng rng(mix_seed(seed, ~std::uint64_t{0}));
  std::array<double, 3> u{rng.uniform(), rng.uniform(), rng.uniform()};
  std::sort(u.begin(), u.end());
  const std::array<double, 4> w{u[0], u[1] - u[0], u[2] - u[1], 1.0 - u[2]};
  glm::dvec3 x(0);
  for (int k = 0; k < 4; ++k)
    x += w[std::size_t(k)] * mesh_.points[std::size_t(mesh_.tets[std::size_t(tet)][std::size_t(k)])];
  return sample_from(Vertex{Vertex::Kind::Fluence, x, tet, -1, -1, glm::dvec3(0), glm::dvec3(0)}, seed, stats);
}

}  // namespace vst::montecarlo
