#include "solver/direct/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::direct {

int strata_side(int n) {
  int k = std::max(1, int(std::ceil(std::sqrt(double(std::max(n, 1))))));
  while (k * k < n) ++k;
  return k;
}

glm::dvec2 stratified_2d(int i, int k, Rng& rng) {
  const double inv = 1.0 / double(k);
  const double x = (double(i % k) + rng.uniform()) * inv, y = (double(i / k) + rng.uniform()) * inv;
  return {std::min(x, 1.0 - 0x1p-53), std::min(y, 1.0 - 0x1p-53)};
}

glm::dvec2 square_to_triangle(glm::dvec2 u) {
  if (u.x + u.y > 1.0) return {1.0 - u.x, 1.0 - u.y};
  return u;
}

PhaseAngleTable::PhaseAngleTable(const std::vector<double>& h) : h_(h) {
  require(!h_.empty(), "PhaseAngleTable: no bins");
  width_ = std::numbers::pi / double(h_.size());
  c_.assign(h_.size() + 1, 0.0);
  for (std::size_t i = 0; i < h_.size(); ++i) {
    require(h_[i] > 0 && std::isfinite(h_[i]), "PhaseAngleTable: densities must be positive");
    c_[i + 1] = c_[i] + h_[i] * width_;
  }
}

double PhaseAngleTable::cdf(double theta) const {
  const double x = (theta + 0.5 * std::numbers::pi) / width_;
  if (!(x > 0)) return 0.0;
  const std::size_t i = std::min(h_.size() - 1, std::size_t(x));
  return std::min(c_.back(), c_[i] + h_[i] * (theta + 0.5 * std::numbers::pi - double(i) * width_));
}

double PhaseAngleTable::inverse(double c) const {
  const std::size_t i = std::min(h_.size() - 1, std::size_t(std::upper_bound(c_.begin(), c_.end(), c) - c_.begin()) - 1);
  return -0.5 * std::numbers::pi + double(i) * width_ + (c - c_[i]) / h_[i];
}

double PhaseAngleTable::density(double theta) const {
  const double x = (theta + 0.5 * std::numbers::pi) / width_;
  return h_[std::min(h_.size() - 1, std::size_t(std::max(0.0, x)))];
}

Equiangular::Equiangular(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, double a, double b,
                         const PhaseAngleTable* phase) {
  delta_ = glm::dot(c - o, d);
  d_ = std::max(glm::length(c - (o + delta_ * d)), 1e-12);
  const double xa = a - delta_, xb = b - delta_;
  // A ray (nearly) through the light whose segment lies to one side of it (a torch seen
  // head-on): the angles crowd at +-pi/2 and lose precision, so sample pdf ~ 1/x^2 instead
  // (the D -> 0 limit of the same density, where mu = +-1 and the phase is constant; any exact
  // pdf keeps the estimator unbiased).
  inverse_square_ = xa * xb > 0 && d_ < 1e-4 * std::min(std::abs(xa), std::abs(xb));
  if (inverse_square_) {
    theta_a_ = 1.0 / xa;  // here: 1/x at the ends (x = s - delta, one sign)
    theta_b_ = 1.0 / xb;
  } else {
    theta_a_ = std::atan2(xa, d_);
    theta_b_ = std::atan2(xb, d_);
    if (phase) {
      phase_ = phase;
      cdf_a_ = phase->cdf(theta_a_);
      cdf_b_ = phase->cdf(theta_b_);
      if (!(cdf_b_ > cdf_a_)) phase_ = nullptr;  // a sliver within one bin: plain equiangular
    }
  }
  empty_ = !(b > a);
}

double Equiangular::sample(double u) const {
  if (inverse_square_) return delta_ + 1.0 / (theta_a_ + u * (theta_b_ - theta_a_));
  const double theta = phase_ ? std::clamp(phase_->inverse(cdf_a_ + u * (cdf_b_ - cdf_a_)), theta_a_, theta_b_)
                              : theta_a_ + u * (theta_b_ - theta_a_);
  return delta_ + d_ * std::tan(theta);
}

double Equiangular::pdf(double s) const {
  const double x = s - delta_;
  if (inverse_square_) return 1.0 / (x * x * (theta_a_ - theta_b_));
  const double dtheta_ds = d_ / (d_ * d_ + x * x);
  if (phase_) return phase_->density(std::atan2(x, d_)) / (cdf_b_ - cdf_a_) * dtheta_ds;
  return dtheta_ds / (theta_b_ - theta_a_);
}

namespace {

std::vector<TetRulePoint> make_rule(int n) {
  std::vector<TetRulePoint> r;
  auto s31 = [&](double a, double w) {
    const double b = 1.0 - 3.0 * a;
    for (int i = 0; i < 4; ++i) {
      TetRulePoint p{{a, a, a, a}, w};
      p.bary[std::size_t(i)] = b;
      r.push_back(p);
    }
  };
  if (n == 1) {
    r.push_back({{0.25, 0.25, 0.25, 0.25}, 1.0});
  } else if (n == 4) {
    s31(0.1381966011250105, 0.25);  // Keast (1986) rule 1: a = (5 - sqrt 5) / 20
  } else if (n == 14) {
    // Degree 5, positive weights (Walkington 2000; Keast 1986 rule 6 variant); weights x 6
    // of the unit-tet values so that they sum to 1.
    s31(0.0927352503108912264, 6 * 0.0122488405193936582);
    s31(0.3108859192633005519, 6 * 0.0187813209530026417);
    const double b = 0.0455037041256496494, c = 0.5 - b, w = 6 * 0.00709100346284691107;
    const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& pr : pairs) {
      TetRulePoint p{{c, c, c, c}, w};
      p.bary[std::size_t(pr[0])] = b;
      p.bary[std::size_t(pr[1])] = b;
      r.push_back(p);
    }
  }
  return r;
}

}  // namespace

std::span<const TetRulePoint> tet_rule(int n) {
  static const std::vector<TetRulePoint> r1 = make_rule(1), r4 = make_rule(4), r14 = make_rule(14);
  if (n == 1) return r1;
  if (n == 4) return r4;
  if (n == 14) return r14;
  throw Error(ErrorCategory::Internal, "tet_rule: only 1, 4 or 14 points");
}

}  // namespace vst::direct
