// The near-field rule of the tet source (direct_light.h): ∫_tet I T / r^2 dV for a point light
// close to (or inside) the tet, where point rules fail on the 1/r^2 singularity.
//
// 1. The indicator of a tet is the signed sum of the cones from the light c over its four faces
//    (+ where c lies on the inner side of the face plane, - on the outer side), so
//    ∫_tet f dV = sum_faces s_i ∫_cone_i f dV.
// 2. Over a cone, with the face at distance delta from c, L = |y - c| for y on the face and
//    Tbar(y) = (1/L) ∫_0^L T(r) dr the mean transmittance along the ray c -> y:
//    ∫_cone I T / r^2 dV = ∫_face delta I(w) Tbar(y) / L^2 dA   (Modest ch. 16, the cone form).
// 3. Tbar = H(L) R(y): H(L) = (1 - e^{-beta L}) / (beta L) is the homogeneous-medium value for
//    the extinction beta of the light's tet, exact at every quadrature point; the ratio R (1 in
//    a homogeneous medium, smooth where the medium varies gently) is taken quadratic over the
//    face (Lagrange at the vertices and edge midpoints, one shadow walk each). The rest is
//    geometry: moments M_k = ∫ delta I H phi_k / L^2 dA per band, integrated in polar coordinates
//    (rho, phi) about the foot of c on the face plane with L = delta e^v, which turns
//    delta rho drho / L^2 into delta dv and removes the singularity; per edge of the face one
//    signed polar sector (the foot may lie outside the triangle), adaptive Gauss-Legendre in phi,
//    composite Gauss-Legendre panels of unit width in v.
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "solver/direct/direct_light.h"

namespace vst::direct {
namespace {

// ∫_0^L T(r) dr / L per band along the unit direction w from c (walking from the light's tet).
void mean_transmittance(const mesh::TetWalker& walker, const MediumOptics& medium, const glm::dvec3& c,
                        std::int32_t light_tet, const glm::dvec3& y, double* out) {
  const int nb = medium.num_bands();
  const glm::dvec3 v = y - c;
  const double length = glm::length(v);
  for (int b = 0; b < nb; ++b) out[b] = 1.0;
  if (!(length > 0)) return;
  double t[optics::kMaxBands], f[optics::kMaxBands] = {};
  for (int b = 0; b < nb; ++b) t[b] = 1.0;
  walker.walk(c, v / length, length, light_tet, [&](const mesh::RaySegment& s) {
    const double l = s.t1 - s.t0;
    for (int b = 0; b < nb; ++b) {
      const double x = medium.extinction(s.tet, b) * l;
      f[b] += t[b] * (x > 1e-8 ? -std::expm1(-x) / x : 1.0 - 0.5 * x) * l;
      t[b] *= std::exp(-x);
    }
    return true;
  });
  for (int b = 0; b < nb; ++b) out[b] = f[b] / length;
}

// Per band, the 6 quadratic Lagrange functions and their 4 moments each (scalar, flux x y z):
// [(band * 6 + k) * 4 + component].
using Moments = std::vector<double>;

double homogeneous_mean(double beta, double length) {
  const double x = beta * length;
  return x > 1e-8 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;
}

struct Sector {
  const lights::PointLikeLight* light;
  glm::dvec3 c, foot, e1, e2, n;
  glm::dvec3 v[3];        // the face's vertices
  double delta, p, phi0;  // distance to the plane, foot-edge distance, edge normal angle
  double inv_area2;       // 1 / |(v1 - v0) x (v2 - v0)| . n
  const optics::GaussLegendreRule* gl;
  int bands;
  const double* beta;  // per band, of the light's tet

  // delta ∫_0^V I phi_k dv (and w-weighted) along direction phi, V from the edge.
  void radial(double phi, double weight, Moments& m) const {
    const double rho_max = p / std::cos(phi - phi0);
    const double vmax = 0.5 * std::log1p((rho_max / delta) * (rho_max / delta));
    const glm::dvec3 u = std::cos(phi) * e1 + std::sin(phi) * e2;
    const int panels = std::max(1, int(std::ceil(vmax)));
    const double h = vmax / panels;
    for (int k = 0; k < panels; ++k)
      for (std::size_t i = 0; i < gl->x.size(); ++i) {
        const double vv = h * (k + 0.5 * (1.0 + gl->x[i])), wv = 0.5 * h * gl->w[i];
        const double rho = delta * std::sqrt(std::expm1(2.0 * vv));
        const glm::dvec3 y = foot + rho * u, w = glm::normalize(y - c);
        const double iy = light->luminous_intensity(w);
        if (!(iy > 0)) continue;
        // Barycentrics of y in the face (signed areas over the face's area).
        const double l0 = glm::dot(glm::cross(v[1] - y, v[2] - y), n) * inv_area2;
        const double l1 = glm::dot(glm::cross(v[2] - y, v[0] - y), n) * inv_area2;
        const double l2 = 1.0 - l0 - l1;
        const double phi_k[6] = {l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1),
                                 4 * l0 * l1,       4 * l1 * l2,       4 * l2 * l0};
        const double length = delta * std::exp(vv);
        for (int band = 0; band < bands; ++band) {
          const double s = weight * wv * delta * iy * homogeneous_mean(beta[band], length);
          double* mb = m.data() + std::size_t(band) * 24;
          for (int j = 0; j < 6; ++j) {
            mb[4 * j] += s * phi_k[j];
            for (int a = 0; a < 3; ++a) mb[4 * j + 1 + a] += s * phi_k[j] * w[a];
          }
        }
      }
  }
  Moments rule(double lo, double hi) const {
    Moments m(std::size_t(bands) * 24, 0.0);
    for (std::size_t i = 0; i < gl->x.size(); ++i)
      radial(0.5 * (lo + hi) + 0.5 * (hi - lo) * gl->x[i], 0.5 * (hi - lo) * gl->w[i], m);
    return m;
  }
  // Adaptive bisection in phi: V(phi) has log-type end behaviour where the edge runs nearly
  // through the foot; stop when the halves agree with the whole to tol (absolute, on sum_k M_k).
  Moments adaptive(double lo, double hi, const Moments& whole, double tol, int depth) const {
    const double mid = 0.5 * (lo + hi);
    const Moments a = rule(lo, mid), b = rule(mid, hi);
    Moments sum(a.size());
    double diff = 0;
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = a[i] + b[i];
    for (int j = 0; j < 6; ++j) diff += sum[std::size_t(4 * j)] - whole[std::size_t(4 * j)];
    if (depth >= 10 || std::abs(diff) <= tol) return sum;
    const Moments ra = adaptive(lo, mid, a, 0.5 * tol, depth + 1), rb = adaptive(mid, hi, b, 0.5 * tol, depth + 1);
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = ra[i] + rb[i];
    return sum;
  }
};

}  // namespace

void DirectLight::near_field(std::size_t li, std::int32_t tet, double* g, double* q) const {
  const int nb = num_bands();
  const lights::PointLikeLight& light = *lights_[li].point;
  const glm::dvec3 c = light.position();
  const auto& tv = mesh_.tets[std::size_t(tet)];
  double scale = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      scale = std::max(
          scale, glm::length(mesh_.points[std::size_t(tv[std::size_t(i)])] - mesh_.points[std::size_t(tv[std::size_t(j)])]));
  // beta of H: the light's own tet, so R = 1 wherever the rays stay in the light's medium.
  double beta[optics::kMaxBands] = {};
  for (int band = 0; band < nb; ++band) beta[band] = light_tet_[li] >= 0 ? medium_.extinction(light_tet_[li], band) : 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto fv = mesh_.tet_face(std::size_t(tet), i);
    Sector s;
    s.light = &light;
    s.c = c;
    s.gl = &gauss_;
    s.bands = nb;
    s.beta = beta;
    for (int j = 0; j < 3; ++j) s.v[j] = mesh_.points[std::size_t(fv[std::size_t(j)])];
    const glm::dvec3 cr = glm::cross(s.v[1] - s.v[0], s.v[2] - s.v[0]);
    s.n = glm::normalize(cr);  // out of the tet
    s.inv_area2 = 1.0 / glm::dot(cr, s.n);
    const double side = glm::dot(s.n, s.v[0] - c);  // > 0: c on the inner side, the cone adds
    s.delta = std::abs(side);
    // A light in the face plane (to 1e-10 of the tet size) spans no cone over it.
    if (s.delta < 1e-10 * scale) continue;
    const double sign = side > 0 ? 1.0 : -1.0;
    s.foot = c + side * s.n;
    Moments m(std::size_t(nb) * 24, 0.0);
    for (int e = 0; e < 3; ++e) {
      const glm::dvec3 a = s.v[e], b = s.v[(e + 1) % 3], fa = a - s.foot;
      const double la = glm::length(fa);
      if (!(la > 1e-12 * scale)) continue;  // the foot on a vertex: no angle from it
      s.e1 = fa / la;
      s.e2 = glm::cross(s.n, s.e1);
      const glm::dvec2 a2(la, 0.0), b2(glm::dot(b - s.foot, s.e1), glm::dot(b - s.foot, s.e2));
      const double dphi = std::atan2(b2.y, b2.x);  // signed angle a -> b about n
      glm::dvec2 en(b2.y - a2.y, -(b2.x - a2.x));
      const double el = glm::length(en);
      if (!(el > 0) || std::abs(dphi) < 1e-15) continue;
      en /= el;
      s.p = glm::dot(a2, en);
      if (s.p < 0) {
        s.p = -s.p;
        en = -en;
      }
      if (!(s.p > 1e-14 * scale)) continue;  // the foot on the edge line: no area
      s.phi0 = std::atan2(en.y, en.x);
      // Tolerance: 1e-7 of the sector's own value (absolute through the bisection).
      const Moments whole = s.rule(std::min(0.0, dphi), std::max(0.0, dphi));
      double mag = 0;
      for (int j = 0; j < 6; ++j) mag += whole[std::size_t(4 * j)];
      const Moments r = s.adaptive(std::min(0.0, dphi), std::max(0.0, dphi), whole, 1e-7 * std::abs(mag) + 1e-300, 0);
      const double orient = dphi > 0 ? 1.0 : -1.0;
      for (std::size_t k = 0; k < m.size(); ++k) m[k] += orient * r[k];
    }
    // R = Tbar / H at the vertices and edge midpoints (one walk from the light each).
    const glm::dvec3 nodes[6] = {
        s.v[0], s.v[1], s.v[2], 0.5 * (s.v[0] + s.v[1]), 0.5 * (s.v[1] + s.v[2]), 0.5 * (s.v[2] + s.v[0])};
    for (int k = 0; k < 6; ++k) {
      double tbar[optics::kMaxBands];
      mean_transmittance(walker_, medium_, c, light_tet_[li], nodes[k], tbar);
      const double length = glm::length(nodes[k] - c);
      for (int band = 0; band < nb; ++band) {
        const double ratio = tbar[band] / homogeneous_mean(beta[band], length);
        const double ch = sign * light.chromaticity()[band] * ratio;
        const double* mb = m.data() + std::size_t(band) * 24;
        g[band] += ch * mb[4 * k];
        for (int a = 0; a < 3; ++a) q[a * nb + band] += ch * mb[4 * k + 1 + a];
      }
    }
  }
}

}  // namespace vst::direct
