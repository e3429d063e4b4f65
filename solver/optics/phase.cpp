#include "solver/optics/phase.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "solver/optics/quadrature.h"

namespace vst::optics {
namespace {

constexpr double kFourPi = 4.0 * std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

double legendre(int l, double mu) {
  if (l == 0) return 1.0;
  double p0 = 1.0, p1 = mu;
  for (int k = 2; k <= l; ++k) {
    double p2 = ((2.0 * k - 1.0) * mu * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

double IsotropicPhase::eval(double) const { return 1.0 / kFourPi; }

HenyeyGreensteinPhase::HenyeyGreensteinPhase(double g) : g_(g) {
  require(std::abs(g) < 1.0, "Henyey-Greenstein asymmetry must satisfy |g| < 1");
}

double HenyeyGreensteinPhase::eval(double mu) const {
  double denom = 1.0 + g_ * g_ - 2.0 * g_ * mu;
  return (1.0 - g_ * g_) / (kFourPi * denom * std::sqrt(denom));
}

double HenyeyGreensteinPhase::sample_mu(double u) const {
  if (std::abs(g_) < 1e-4) {
    // Near isotropic the closed form cancels (error ~ eps/g); invert the first-order HG,
    // p = (1 + 3 g mu)/(4 pi): mu = mu0 + (3g/2)(1 - mu0^2), error O(g^2).
    double mu0 = 2.0 * u - 1.0;
    return std::clamp(mu0 + 1.5 * g_ * (1.0 - mu0 * mu0), -1.0, 1.0);
  }
  double s = (1.0 - g_ * g_) / (1.0 - g_ + 2.0 * g_ * u);
  return std::clamp((1.0 + g_ * g_ - s * s) / (2.0 * g_), -1.0, 1.0);
}

double HenyeyGreensteinPhase::legendre_moment(int l) const { return std::pow(g_, l); }

TabulatedPhase::TabulatedPhase(std::vector<double> mu, std::vector<double> p) : mu_(std::move(mu)), p_(std::move(p)) {
  require(mu_.size() >= 2 && mu_.size() == p_.size(), "TabulatedPhase: need >= 2 (mu, p) pairs");
  require(std::abs(mu_.front() + 1.0) < 1e-12 && std::abs(mu_.back() - 1.0) < 1e-12, "TabulatedPhase: mu must span [-1, 1]");
  mu_.front() = -1.0;
  mu_.back() = 1.0;
  for (std::size_t j = 0; j < p_.size(); ++j) {
    require(p_[j] >= 0 && std::isfinite(p_[j]), "TabulatedPhase: values must be finite and >= 0");
    if (j > 0) require(mu_[j] > mu_[j - 1], "TabulatedPhase: mu must increase");
  }
  double total = 0;
  for (std::size_t j = 0; j + 1 < mu_.size(); ++j) total += 0.5 * (p_[j] + p_[j + 1]) * (mu_[j + 1] - mu_[j]);
  total *= kTwoPi;
  require(total > 0, "TabulatedPhase: phase function is zero everywhere");
  for (double& v : p_) v /= total;
  cdf_.assign(mu_.size(), 0.0);
  double first = 0;
  for (std::size_t j = 0; j + 1 < mu_.size(); ++j) {
    double h = mu_[j + 1] - mu_[j];
    cdf_[j + 1] = cdf_[j] + kTwoPi * 0.5 * (p_[j] + p_[j + 1]) * h;
    // ∫ mu p dmu on a linear piece: h/6 (p_j (2 mu_j + mu_{j+1}) + p_{j+1} (mu_j + 2 mu_{j+1})).
    first += h / 6.0 * (p_[j] * (2 * mu_[j] + mu_[j + 1]) + p_[j + 1] * (mu_[j] + 2 * mu_[j + 1]));
  }
  cdf_.back() = 1.0;
  mean_cosine_ = kTwoPi * first;
}

double TabulatedPhase::eval(double mu) const {
  mu = std::clamp(mu, -1.0, 1.0);
  auto it = std::upper_bound(mu_.begin(), mu_.end(), mu);
  std::size_t j =
      std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - mu_.begin() - 1, 0)), mu_.size() - 2);
  double t = (mu - mu_[j]) / (mu_[j + 1] - mu_[j]);
  return (1 - t) * p_[j] + t * p_[j + 1];
}

double TabulatedPhase::sample_mu(double u) const {
  auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  std::size_t j =
      std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - cdf_.begin() - 1, 0)), mu_.size() - 2);
  // Within the piece, 2 pi ∫_0^s (p_j + (p_{j+1}-p_j) t/h) dt = r: solve the quadratic in s stably.
  double h = mu_[j + 1] - mu_[j];
  double a = kTwoPi * 0.5 * (p_[j + 1] - p_[j]) / h;  // coefficient of s^2
  double b = kTwoPi * p_[j];                          // coefficient of s
  double r = std::max(0.0, u - cdf_[j]);
  double s;
  if (std::abs(a) * h < 1e-12 * std::max(b, 1e-300)) {
    s = b > 0 ? r / b : 0.0;
  } else {
    double disc = std::max(0.0, b * b + 4 * a * r);
    s = 2 * r / (b + std::sqrt(disc));
  }
  return std::clamp(mu_[j] + std::clamp(s, 0.0, h), -1.0, 1.0);
}

double TabulatedPhase::legendre_moment(int l) const {
  if (l == 0) return 1.0;
  if (l == 1) return mean_cosine_;
  // Each piece: polynomial of degree l + 1; Gauss-Legendre with l/2 + 2 nodes is exact.
  const GaussLegendreRule rule = gauss_legendre(l / 2 + 2);
  const std::vector<double>& x = rule.x;
  const std::vector<double>& w = rule.w;
  double sum = 0;
  for (std::size_t j = 0; j + 1 < mu_.size(); ++j) {
    double c = 0.5 * (mu_[j] + mu_[j + 1]), h = 0.5 * (mu_[j + 1] - mu_[j]);
    for (std::size_t q = 0; q < x.size(); ++q) {
      double m = c + h * x[q];
      double t = (m - mu_[j]) / (2 * h);
      sum += w[q] * h * ((1 - t) * p_[j] + t * p_[j + 1]) * legendre(l, m);
    }
  }
  return kTwoPi * sum;
}

double PhaseFunction::eval(double mu) const {
  return std::visit([mu](const auto& p) { return p.eval(mu); }, model_);
}
double PhaseFunction::sample_mu(double u) const {
  return std::visit([u](const auto& p) { return p.sample_mu(u); }, model_);
}
double PhaseFunction::mean_cosine() const {
  return std::visit([](const auto& p) { return p.mean_cosine(); }, model_);
}
double PhaseFunction::legendre_moment(int l) const {
  return std::visit([l](const auto& p) { return p.legendre_moment(l); }, model_);
}
const char* PhaseFunction::name() const {
  switch (model_.index()) {
    case 0: return "isotropic";
    case 1: return "Henyey-Greenstein";
    default: return "tabulated";
  }
}

glm::dvec3 PhaseFunction::sample_direction(const glm::dvec3& d, double u1, double u2) const {
  double mu = sample_mu(u1);
  double sin_t = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  double phi = kTwoPi * u2;
  // Orthonormal frame about d (Duff et al. 2017, "Building an orthonormal basis, revisited").
  double sign = std::copysign(1.0, d.z);
  double a = -1.0 / (sign + d.z), b = d.x * d.y * a;
  glm::dvec3 t(1.0 + sign * d.x * d.x * a, sign * b, -sign * d.x);
  glm::dvec3 s(b, sign + d.y * d.y * a, -d.y);
  return glm::normalize(mu * d + sin_t * (std::cos(phi) * t + std::sin(phi) * s));
}

}  // namespace vst::optics
