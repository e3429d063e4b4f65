#include "solver/dom/angular_set.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include <Eigen/Dense>
#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::dom {

namespace {
constexpr double kPi = std::numbers::pi;

// The eight sign combinations of an octant's points (x, y, z >= 0 there).
void reflect_octants(const std::vector<glm::dvec3>& d, const std::vector<double>& w, AngularSet& s) {
  for (int o = 0; o < 8; ++o) {
    const glm::dvec3 sign{(o & 1) ? -1.0 : 1.0, (o & 2) ? -1.0 : 1.0, (o & 4) ? -1.0 : 1.0};
    for (std::size_t i = 0; i < d.size(); ++i) {
      s.dir.push_back(d[i] * sign);
      s.w.push_back(w[i]);
    }
  }
}

}  // namespace

// Names of the sets below come from to_string(QuadratureSpec), the one naming rule.
bool valid_angular_spelling(std::string_view spelling) { return try_parse_quadrature(spelling).has_value(); }

AngularSet make_angular_set(std::string_view spelling) { return make_angular_set(parse_quadrature(spelling)); }

AngularSet make_angular_set(const QuadratureSpec& q) {
  switch (q.family) {
    case QuadratureSpec::Family::LevelSymmetric: return level_symmetric(q.order);
    case QuadratureSpec::Family::Thurgood: return thurgood(q.order);
    case QuadratureSpec::Family::PolarAzimuthal: return polar_azimuthal(q.n_theta, q.n_phi);
    case QuadratureSpec::Family::Fds: return fds_angles(q.order);
  }
  require(false, "make_angular_set: unknown quadrature family");
  return {};
}

AngularSet level_symmetric(int N) {
  require(N >= 2 && N <= 16 && N % 2 == 0, "level_symmetric: N must be even, 2..16");
  const int n = N / 2;
  // Octant points (i, j, k), 1-based level indices with i + j + k = n + 2; class = sorted triple.
  std::vector<std::array<int, 3>> pts;
  std::map<std::array<int, 3>, int> class_of;
  std::vector<int> cls;
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      const int k = n + 2 - i - j;
      if (k < 1 || k > n) continue;
      pts.push_back({i, j, k});
      std::array<int, 3> c{i, j, k};
      std::sort(c.begin(), c.end());
      auto it = class_of.find(c);
      if (it == class_of.end()) it = class_of.emplace(c, int(class_of.size())).first;
      cls.push_back(it->second);
    }
  const int nc = int(class_of.size()), nu = 1 + nc;
  auto levels = [&](double mu1) {
    std::vector<double> mu(std::size_t(n) + 1, 0.0);
    const double delta = N > 2 ? 2.0 * (1.0 - 3.0 * mu1 * mu1) / double(N - 2) : 0.0;
    for (int i = 1; i <= n; ++i) mu[std::size_t(i)] = std::sqrt(mu1 * mu1 + (i - 1) * delta);
    return mu;
  };
  // Unknowns u = (mu_1, class weights), as many conditions on the octant: the zeroth moment
  // (pi / 2), the half-range first moment ∑ w mu = pi / 4 (exact wall fluxes; Fiveland 1991,
  // Modest sec. 16.6), and the even moments ∑ w mu^(2k) = (pi / 2) / (2k + 1), k = 2, 3, ...
  // (k = 1 holds for every permutation-symmetric set since mu_x^2 + mu_y^2 + mu_z^2 = 1).
  auto residual = [&](const Eigen::VectorXd& u) {
    const auto mu = levels(u[0]);
    Eigen::VectorXd r(nu);
    for (int e = 0; e < nu; ++e) {
      double s = 0;
      for (std::size_t p = 0; p < pts.size(); ++p) {
        const double m = mu[std::size_t(pts[p][0])];
        s += u[1 + cls[p]] * (e == 0 ? 1.0 : e == 1 ? m : std::pow(m, 2 * e));
      }
      r[e] = s - (e == 0 ? kPi / 2 : e == 1 ? kPi / 4 : (kPi / 2) / (2 * e + 1));
    }
    return r;
  };
  // S4 .. S8: Newton from the tabulated mu_1 (Modest Table 16.1) on these conditions.
  static const std::map<int, double> mu1_start = {{4, 0.2958759}, {6, 0.1838670}, {8, 0.1422555}};
  Eigen::VectorXd u = Eigen::VectorXd::Constant(nu, (kPi / 2) / double(pts.size()));
  if (N == 2) {
    u[0] = 1.0 / std::sqrt(3.0);  // one point; its half-range moment cannot be exact
  } else if (N <= 8) {
    u[0] = mu1_start.at(N);
    for (int it = 0; it < 200; ++it) {
      const Eigen::VectorXd r = residual(u);
      if (r.norm() < 1e-15) break;
      Eigen::MatrixXd J(nu, nu);
      for (int c = 0; c < nu; ++c) {
        Eigen::VectorXd up = u;
        up[c] += 1e-7;
        J.col(c) = (residual(up) - r) / 1e-7;
      }
      const Eigen::VectorXd step = J.colPivHouseholderQr().solve(-r);
      double t = 1;  // damped: keep mu_1 inside (0, 1/sqrt 3)
      while (t > 1e-4 && (u[0] + t * step[0] <= 0 || u[0] + t * step[0] >= 1 / std::sqrt(3.0))) t /= 2;
      u += t * step;
    }
    require(residual(u).norm() < 1e-12, "level_symmetric: the moment conditions did not converge");
  } else {
    // S10 .. S16: with the half-range condition some weight turns negative (the known limit of
    // level-symmetric sets), so these keep the even-moment conditions of LQ_N only, k = 0, 2,
    // .., n - 1, which leave mu_1 free: take the mu_1 whose minimum-norm weights have the
    // largest smallest weight (scan, then golden section). Their half-range first moment is
    // within 1.5 % of pi; the solver renormalises wall fluxes per face (sweep.h).
    auto weights_at = [&](double mu1) {
      const auto mu = levels(mu1);
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n - 1, nc);
      Eigen::VectorXd b(n - 1);
      for (int e = 0; e < n - 1; ++e) {
        const int k = e == 0 ? 0 : e + 1;
        for (std::size_t p = 0; p < pts.size(); ++p) A(e, cls[p]) += std::pow(mu[std::size_t(pts[p][0])], 2 * k);
        b[e] = (kPi / 2) / (2 * k + 1);
      }
      Eigen::VectorXd uu(nu);
      uu[0] = mu1;
      uu.tail(nc) = A.completeOrthogonalDecomposition().solve(b);
      return std::pair{uu, (A * uu.tail(nc) - b).norm()};
    };
    auto min_w = [&](double mu1) {
      const auto [uu, res] = weights_at(mu1);
      return res < 1e-12 ? uu.tail(nc).minCoeff() : -1e300;
    };
    double best = 0.02, best_v = -1e300;
    for (double m = 0.02; m < 0.5; m += 0.001)
      if (const double v = min_w(m); v > best_v) best_v = v, best = m;
    double lo = best - 0.001, hi = best + 0.001;
    for (int it = 0; it < 60; ++it) {
      const double a = lo + 0.381966 * (hi - lo), b = hi - 0.381966 * (hi - lo);
      if (min_w(a) > min_w(b)) hi = b;
      else lo = a;
    }
    double res = 0;
    std::tie(u, res) = weights_at(0.5 * (lo + hi));
    require(res < 1e-12, "level_symmetric: inconsistent even-moment conditions");
  }
  const auto mu = levels(u[0]);
  std::vector<glm::dvec3> d;
  std::vector<double> w;
  for (std::size_t p = 0; p < pts.size(); ++p) {
    d.push_back(
        glm::normalize(glm::dvec3{mu[std::size_t(pts[p][0])], mu[std::size_t(pts[p][1])], mu[std::size_t(pts[p][2])]}));
    w.push_back(u[1 + cls[p]]);
    require(w.back() > 0, "level_symmetric: a non-positive weight");
  }
  AngularSet s;
  s.name = to_string(QuadratureSpec{QuadratureSpec::Family::LevelSymmetric, N});
  reflect_octants(d, w, s);
  return s;
}

AngularSet thurgood(int N) {
  require(N >= 1, "thurgood: N >= 1");
  auto node = [&](int i, int j) { return glm::normalize(glm::dvec3{double(i), double(j), double(N - i - j)} / double(N)); };
  // Solid angle of the spherical triangle a b c (Van Oosterom & Strackee 1983).
  auto solid_angle = [](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const double num = std::abs(glm::dot(a, glm::cross(b, c)));
    const double den = 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a);
    return 2.0 * std::atan2(num, den);
  };
  std::vector<glm::dvec3> d;
  std::vector<double> w;
  auto add = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    d.push_back(glm::normalize(a + b + c));
    w.push_back(solid_angle(a, b, c));
  };
  for (int i = 0; i < N; ++i)
    for (int j = 0; i + j < N; ++j) {
      add(node(i, j), node(i + 1, j), node(i, j + 1));
      if (i + j <= N - 2) add(node(i + 1, j), node(i, j + 1), node(i + 1, j + 1));
    }
  AngularSet s;
  s.name = to_string(QuadratureSpec{QuadratureSpec::Family::Thurgood, N});
  reflect_octants(d, w, s);
  return s;
}

namespace {
// One finite volume th1..th2 x ph1..ph2: normalised mean direction and exact solid angle.
void add_volume(double th1, double th2, double ph1, double ph2, AngularSet& s) {
  const double i2 = (th2 - th1) / 2 - (std::sin(2 * th2) - std::sin(2 * th1)) / 4;        // ∫ sin^2
  const double i3 = (std::sin(th2) * std::sin(th2) - std::sin(th1) * std::sin(th1)) / 2;  // ∫ sin cos
  const glm::dvec3 D{(std::sin(ph2) - std::sin(ph1)) * i2, (std::cos(ph1) - std::cos(ph2)) * i2, (ph2 - ph1) * i3};
  s.dir.push_back(glm::normalize(D));
  s.w.push_back((ph2 - ph1) * (std::cos(th1) - std::cos(th2)));
}
}  // namespace

AngularSet polar_azimuthal(int n_theta, int n_phi) {
  require(n_theta >= 2 && n_theta % 2 == 0 && n_phi >= 4 && n_phi % 4 == 0, "polar_azimuthal: bad counts");
  AngularSet s;
  s.name = to_string(QuadratureSpec{QuadratureSpec::Family::PolarAzimuthal, 0, n_theta, n_phi});
  for (int i = 0; i < n_theta; ++i)
    for (int j = 0; j < n_phi; ++j)
      add_volume(kPi * i / n_theta, kPi * (i + 1) / n_theta, 2 * kPi * j / n_phi, 2 * kPi * (j + 1) / n_phi, s);
  return s;
}

AngularSet fds_angles(int n) {
  int nt = int(2 * std::lround(1.17 * std::pow(double(n), 1.0 / 2.26) / 2.0));
  nt = std::max(nt, 2);
  AngularSet s;
  s.name = to_string(QuadratureSpec{QuadratureSpec::Family::Fds, n});
  for (int i = 0; i < nt; ++i) {
    const double th1 = kPi * i / nt, th2 = kPi * (i + 1) / nt;
    const double target = 0.5 * n * (std::cos(th1) - std::cos(th2));
    const int np = std::max(4, int(4 * std::lround(target / 4.0)));
    for (int j = 0; j < np; ++j) add_volume(th1, th2, 2 * kPi * j / np, 2 * kPi * (j + 1) / np, s);
  }
  return s;
}

}  // namespace vst::dom
