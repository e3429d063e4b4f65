#include "solver/zone/exchange.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/parallel.h"
#include "solver/direct/sampling.h"

namespace vst::zone {

ExtinctionClasses extinction_classes(const transport::TransportProblem& p) {
  ExtinctionClasses c;
  const int nb = p.num_bands;
  c.class_of_band.assign(std::size_t(nb), -1);
  const std::size_t nt = p.medium->is_vacuum() ? 0 : p.num_tets();
  for (int b = 0; b < nb; ++b) {
    for (int k = 0; k < c.size() && c.class_of_band[std::size_t(b)] < 0; ++k) {
      const int r = c.band_of_class[std::size_t(k)];
      bool same = true;
      for (std::size_t t = 0; t < nt && same; ++t)
        same = p.medium->extinction(std::int32_t(t), b) == p.medium->extinction(std::int32_t(t), r);
      if (same) c.class_of_band[std::size_t(b)] = k;
    }
    if (c.class_of_band[std::size_t(b)] < 0) {
      c.class_of_band[std::size_t(b)] = c.size();
      c.band_of_class.push_back(b);
    }
  }
  return c;
}

namespace {

constexpr int kPrimes[5] = {2, 3, 5, 7, 11};
constexpr double kMinTransmittance = 1e-20;  // e^-46: the walk stops, the rest is deposited

double radical_inverse(int base, std::uint64_t i) {
  const double inv = 1.0 / base;
  double f = inv, r = 0;
  while (i > 0) {
    r += f * double(i % std::uint64_t(base));
    i /= std::uint64_t(base);
    f *= inv;
  }
  return r;
}

struct RayStart {
  glm::dvec3 origin{0}, dir{0};
  std::int32_t face = -1, tet = -1;
};

// Ray origins and directions of every zone, and the walk with per-class transmittance.
class Shooter {
public:
  Shooter(const transport::TransportProblem& p, const GasZones& zones, const PatchFaces& faces,
          const ExtinctionClasses& classes, const RaySettings& rs)
      : p_(p), m_(*p.mesh), zones_(zones), faces_(faces), classes_(classes), rs_(rs) {
    require(rs.rays_per_zone > 0, "zone rays: rays_per_zone must be > 0");
    face_cdf_.resize(faces.faces.size());
    for (std::size_t i = 0; i < faces.faces.size(); ++i) {
      double a = 0;
      for (std::int32_t f : faces.faces[i]) face_cdf_[i].push_back(a += m_.boundary_face_area(std::size_t(f)));
    }
    // Gas origins are drawn with density beta_mean V (beta_mean: mean over the classes).
    tet_cdf_.resize(zones.size());
    for (std::size_t g = 0; g < zones.size(); ++g) {
      double a = 0;
      for (std::int32_t t : zones.tets[g]) tet_cdf_[g].push_back(a += beta_mean(t) * m_.tet_volume(std::size_t(t)));
    }
  }

  int classes() const { return classes_.size(); }
  double beta(std::int32_t t, int c) const {
    return p_.medium->is_vacuum() ? 0.0 : p_.medium->extinction(t, classes_.band_of_class[std::size_t(c)]);
  }
  double beta_mean(std::int32_t t) const {
    double s = 0;
    for (int c = 0; c < classes(); ++c) s += beta(t, c);
    return s / classes();
  }

  // Ray r of zone z (z < np: patch z; else gas zone z - np): its start and per-class share w.
  void start(std::size_t z, int r, RayStart& ray, double* w) const {
    double u[5];
    Rng rng(mix_seed(rs_.seed, 0x7a6f6e65ULL, z));
    for (int d = 0; d < 5; ++d) {
      u[d] = radical_inverse(kPrimes[d], std::uint64_t(r) + 1) + rng.uniform();
      u[d] -= std::floor(u[d]);
    }
    const std::size_t np = faces_.faces.size();
    const double N = rs_.rays_per_zone;
    if (z < np) {
      const auto& cdf = face_cdf_[z];
      const std::size_t k = pick(cdf, u[0]);
      const std::int32_t b = faces_.faces[z][k];
      const auto& f = m_.boundary_faces[std::size_t(b)];
      const glm::dvec2 bc = direct::square_to_triangle({u[0], u[1]});
      ray.origin = bc.x * m_.points[std::size_t(f[0])] + bc.y * m_.points[std::size_t(f[1])] +
          (1.0 - bc.x - bc.y) * m_.points[std::size_t(f[2])];
      ray.dir = cosine_direction(-m_.boundary_face_normal(std::size_t(b)), u[2], u[3]);
      ray.face = b;
      ray.tet = -1;
      for (int c = 0; c < classes(); ++c) w[c] = cdf.back() / N;
    } else {
      const std::size_t g = z - np;
      const auto& cdf = tet_cdf_[g];
      const std::int32_t t = zones_.tets[g][pick(cdf, u[0])];
      ray.origin = point_in_tet(t, u[0], u[1], u[2]);
      const double mu = 1.0 - 2.0 * u[3], s = std::sqrt(std::max(0.0, 1.0 - mu * mu)), ph = 2 * std::numbers::pi * u[4];
      ray.dir = {s * std::cos(ph), s * std::sin(ph), mu};
      ray.face = -1;
      ray.tet = t;
      const double bm = beta_mean(t);
      for (int c = 0; c < classes(); ++c) w[c] = 4.0 * cdf.back() * beta(t, c) / bm / N;
    }
  }

  // Walks the ray; seg(tet, length, T_in, T_out) for every segment (T per class; the last one
  // has T_out = 0 if the walk stopped at the optical-depth cut-off). T ends with what reaches
  // the wall. Returns the patch hit, or -1 for a ray the walker could not finish.
  template <class Seg>
  std::int32_t walk(const RayStart& ray, double* T, double* T_out, Seg&& seg) const {
    const int C = classes();
    for (int c = 0; c < C; ++c) T[c] = 1.0;
    bool cut = false;
    auto visit = [&](const mesh::RaySegment& s) {
      const double l = s.t1 - s.t0;
      bool alive = false;
      for (int c = 0; c < C; ++c) {
        T_out[c] = T[c] * std::exp(-beta(s.tet, c) * l);
        alive = alive || T_out[c] > kMinTransmittance;
      }
      if (!alive) std::fill(T_out, T_out + C, 0.0);
      seg(s.tet, l, static_cast<const double*>(T), static_cast<const double*>(T_out));
      std::copy(T_out, T_out + C, T);
      cut = !alive;
      return alive;
    };
    const mesh::WalkResult res = ray.face >= 0
        ? p_.walker->walk_from_boundary(ray.face, ray.origin, ray.dir, std::numeric_limits<double>::infinity(), visit)
        : p_.walker->walk(ray.origin, ray.dir, std::numeric_limits<double>::infinity(), ray.tet, visit);
    if (cut) return -2;  // fully extinguished in the medium: nothing reaches a wall
    if (res.end == mesh::WalkEnd::Boundary && res.exit_face >= 0) return m_.boundary_face_patch[std::size_t(res.exit_face)];
    return -1;
  }

private:
  // Item of the cumulative table hit by u, and u's rescaled remainder inside that item's
  // interval: the remainder serves as the next coordinate, so the (u0, u1) point set keeps its
  // 2-D stratification over the whole patch (or zone), not only within one triangle.
  static std::size_t pick(const std::vector<double>& cdf, double& u) {
    const double x = u * cdf.back();
    const auto it = std::upper_bound(cdf.begin(), cdf.end(), x);
    const std::size_t k = std::min(std::size_t(it - cdf.begin()), cdf.size() - 1);
    const double lo = k > 0 ? cdf[k - 1] : 0.0, w = cdf[k] - lo;
    u = w > 0 ? std::clamp((x - lo) / w, 0.0, std::nextafter(1.0, 0.0)) : 0.5;
    return k;
  }
  static glm::dvec3 cosine_direction(const glm::dvec3& n, double u, double v) {
    const glm::dvec3 a = std::abs(n.x) > 0.5 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(a, n)), b = glm::cross(n, t);
    const double r = std::sqrt(u), ph = 2 * std::numbers::pi * v;
    return glm::normalize(r * std::cos(ph) * t + r * std::sin(ph) * b + std::sqrt(std::max(0.0, 1.0 - u)) * n);
  }
  // Uniform point in a tet from three uniforms (Rocchini & Cignoni 2000, folding the cube).
  glm::dvec3 point_in_tet(std::int32_t t, double s, double q, double u) const {
    if (s + q > 1) {
      s = 1 - s;
      q = 1 - q;
    }
    if (q + u > 1) {
      const double tmp = u;
      u = 1 - s - q;
      q = 1 - tmp;
    } else if (s + q + u > 1) {
      const double tmp = u;
      u = s + q + u - 1;
      s = 1 - q - tmp;
    }
    const auto& v = m_.tets[std::size_t(t)];
    const glm::dvec3 a = m_.points[std::size_t(v[0])];
    return a + s * (m_.points[std::size_t(v[1])] - a) + q * (m_.points[std::size_t(v[2])] - a) +
        u * (m_.points[std::size_t(v[3])] - a);
  }

  const transport::TransportProblem& p_;
  const mesh::TetMesh& m_;
  const GasZones& zones_;
  const PatchFaces& faces_;
  const ExtinctionClasses& classes_;
  RaySettings rs_;
  std::vector<std::vector<double>> face_cdf_, tet_cdf_;
};

}  // namespace

ExchangeAreas direct_exchange_areas(const transport::TransportProblem& p, const GasZones& zones, const PatchFaces& faces,
                                    const ExtinctionClasses& classes, const RaySettings& rs, ProgressSink* progress) {
  ExchangeAreas ex;
  ex.num_patches = p.num_patches();
  ex.num_gas = zones.size();
  const std::size_t N = ex.size(), np = ex.num_patches;
  const int C = classes.size();
  ex.S.assign(std::size_t(C), Eigen::MatrixXd::Zero(Eigen::Index(N), Eigen::Index(N)));
  ex.target.assign(std::size_t(C), Eigen::VectorXd::Zero(Eigen::Index(N)));
  for (int c = 0; c < C; ++c) {
    const int b = classes.band_of_class[std::size_t(c)];
    for (std::size_t i = 0; i < np; ++i) ex.target[std::size_t(c)](Eigen::Index(i)) = p.mesh->patches[i].area;
    for (std::size_t g = 0; g < zones.size(); ++g)
      ex.target[std::size_t(c)](Eigen::Index(np + g)) = 4.0 * zones.beta_V[g * std::size_t(zones.bands) + std::size_t(b)];
  }
  const Shooter shooter(p, zones, faces, classes, rs);
  ProgressStep step(progress, "zone: direct exchange areas", N);
  std::atomic<std::size_t> done{0};
  std::atomic<std::uint64_t> lost{0};
  // Per-thread scratch: one row of the exchange matrices and the per-class ray state.
  struct Scratch {
    std::vector<double> row, w, T, To;
  };
  parallel_for_scratch(
      0, std::int64_t(N), Schedule::dynamic(1),
      [&] {
        const std::size_t nc = static_cast<std::size_t>(C);
        return Scratch{std::vector<double>(N * nc), std::vector<double>(nc), std::vector<double>(nc),
                       std::vector<double>(nc)};
      },
      [&](Scratch& scratch, std::int64_t zi) {
        std::vector<double>& row = scratch.row;
        std::vector<double>& w = scratch.w;
        std::vector<double>& T = scratch.T;
        std::vector<double>& To = scratch.To;
        const std::size_t z = std::size_t(zi);
        std::fill(row.begin(), row.end(), 0.0);
        std::uint64_t lost_here = 0;
        RayStart ray;
        for (int r = 0; r < rs.rays_per_zone; ++r) {
          shooter.start(z, r, ray, w.data());
          const std::int32_t hit =
              shooter.walk(ray, T.data(), To.data(), [&](std::int32_t t, double, const double* Ti, const double* Tn) {
                const std::int32_t g = zones.zone_of_tet[std::size_t(t)];
                if (g < 0) return;
                for (int c = 0; c < C; ++c)
                  row[std::size_t(c) * N + np + std::size_t(g)] += w[std::size_t(c)] * (Ti[c] - Tn[c]);
              });
          if (hit >= 0)
            for (int c = 0; c < C; ++c) row[std::size_t(c) * N + std::size_t(hit)] += w[std::size_t(c)] * T[std::size_t(c)];
          else if (hit == -1) ++lost_here;
        }
        for (int c = 0; c < C; ++c)
          for (std::size_t j = 0; j < N; ++j)
            ex.S[std::size_t(c)](Eigen::Index(z), Eigen::Index(j)) = row[std::size_t(c) * N + j];
        lost += lost_here;
        const std::size_t d = ++done;
#pragma omp critical(vst_zone_progress)
        step.advance(d);
      });
  ex.rays = std::uint64_t(N) * std::uint64_t(rs.rays_per_zone);
  ex.lost = lost;
  return ex;
}

TetGather gather_tets(const transport::TransportProblem& p, const GasZones& zones, const PatchFaces& faces,
                      const ExtinctionClasses& classes, const RaySettings& rs, const std::vector<double>& x,
                      ProgressSink* progress) {
  const std::size_t np = p.num_patches(), N = np + zones.size(), nt = p.num_tets();
  const int nb = p.num_bands, C = classes.size();
  require(x.size() == N * std::size_t(nb), "gather_tets: x has the wrong size");
  const Shooter shooter(p, zones, faces, classes, rs);
  // A fixed number of chunks of zones, each with its own accumulator, summed in chunk order:
  // the result does not depend on the thread count. The count depends only on the mesh size.
  const std::size_t per_chunk = nt * std::size_t(nb) * 4, budget = std::size_t(1) << 27;  // doubles
  const std::size_t K = std::clamp<std::size_t>(budget / std::max<std::size_t>(per_chunk, 1), 1, 8);
  std::vector<std::vector<double>> acc(K);
  ProgressStep step(progress, "zone: per-tet gather", K);
  std::atomic<std::size_t> done{0};
  parallel_for(0, std::int64_t(K), Schedule::dynamic(1), [&](std::int64_t ki) {
    std::vector<double>& a = acc[std::size_t(ki)];
    a.assign(per_chunk, 0.0);
    std::vector<double> w(static_cast<std::size_t>(C)), T(static_cast<std::size_t>(C)), To(static_cast<std::size_t>(C)),
        wb(static_cast<std::size_t>(nb));
    RayStart ray;
    const std::size_t z0 = N * std::size_t(ki) / K, z1 = N * std::size_t(ki + 1) / K;
    for (std::size_t z = z0; z < z1; ++z) {
      bool any = false;
      for (int b = 0; b < nb; ++b) any = any || x[z * std::size_t(nb) + std::size_t(b)] != 0;
      if (!any) continue;
      for (int r = 0; r < rs.rays_per_zone; ++r) {
        shooter.start(z, r, ray, w.data());
        for (int b = 0; b < nb; ++b)
          wb[std::size_t(b)] =
              w[std::size_t(classes.class_of_band[std::size_t(b)])] * x[z * std::size_t(nb) + std::size_t(b)];
        shooter.walk(ray, T.data(), To.data(), [&](std::int32_t t, double l, const double* Ti, const double*) {
          for (int b = 0; b < nb; ++b) {
            const int c = classes.class_of_band[std::size_t(b)];
            const double bl = shooter.beta(t, c) * l;
            // ∫_seg e^{-tau(s)} ds = T_in (1 - e^{-beta l}) / beta
            const double track = Ti[c] * (bl > 1e-12 ? -std::expm1(-bl) / shooter.beta(t, c) : l * (1 - 0.5 * bl));
            const double v = wb[std::size_t(b)] * track;
            const std::size_t k = std::size_t(t) * std::size_t(nb) + std::size_t(b);
            a[k * 4] += v;
            for (int ax = 0; ax < 3; ++ax) a[k * 4 + 1 + std::size_t(ax)] += v * ray.dir[ax];
          }
        });
      }
    }
    const std::size_t d = ++done;
#pragma omp critical(vst_zone_progress)
    step.advance(d);
  });
  TetGather out;
  out.GV.assign(nt * std::size_t(nb), 0.0);
  out.qV.assign(nt * std::size_t(nb) * 3, 0.0);
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t i = 0; i < nt * std::size_t(nb); ++i) {
      out.GV[i] += acc[k][i * 4];
      for (int ax = 0; ax < 3; ++ax) out.qV[i * 3 + std::size_t(ax)] += acc[k][i * 4 + 1 + std::size_t(ax)];
    }
  return out;
}

}  // namespace vst::zone
