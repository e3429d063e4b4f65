#include "solver/zone/smoothing.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/IterativeLinearSolvers>

#include "core/error.h"

namespace vst::zone {

namespace {

// (diag(sum_j W_ij) + W) lambda = r; rows without any exchange get lambda = 0.
Eigen::VectorXd solve_normal_equations(const Eigen::MatrixXd& W, const Eigen::VectorXd& r, int dense_threshold) {
  const Eigen::Index n = W.rows();
  Eigen::MatrixXd M = W;
  const Eigen::VectorXd rows = W.rowwise().sum();
  Eigen::VectorXd rhs = r;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (rows(i) > 0) {
      M(i, i) += rows(i);
    } else {
      M(i, i) = 1.0;
      rhs(i) = 0.0;
    }
  }
  Eigen::VectorXd lambda;
  if (n <= dense_threshold) {
    lambda = M.ldlt().solve(rhs);
  } else {
    Eigen::ConjugateGradient<Eigen::MatrixXd, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
    cg.setTolerance(1e-13);
    cg.setMaxIterations(int(std::min<Eigen::Index>(10 * n, 100000)));
    cg.compute(M);
    lambda = cg.solve(rhs);
  }
  if (!lambda.allFinite())
    throw Error(ErrorCategory::Numerical, "zone smoothing: the least-squares correction is not finite");
  return lambda;
}

}  // namespace

SmoothingReport smooth_exchange_areas(Eigen::MatrixXd& S, const Eigen::VectorXd& target, int dense_threshold) {
  const Eigen::Index n = S.rows();
  require(S.cols() == n && target.size() == n, "smooth_exchange_areas: sizes disagree");
  SmoothingReport rep;
  if (n == 0) return rep;
  if (!S.allFinite()) throw Error(ErrorCategory::Numerical, "zone smoothing: non-finite raw exchange areas");

  // Raw quality figures.
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = target(i);
    if (t > 0) rep.raw_conservation = std::max(rep.raw_conservation, std::abs(S.row(i).sum() - t) / t);
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double a = S(i, j), b = S(j, i);
      if (a + b > 1e-3 * std::min(target(i), target(j)))
        rep.raw_reciprocity = std::max(rep.raw_reciprocity, std::abs(a - b) / (a + b));
    }
  }

  // H_ij = D_i D_j / (D_i + D_j): the binomial variance of the ray estimate of S_ij from zone i
  // is ~ D_i S_ij / N, so the inverse-variance mean of the two estimates is
  // (D_j S_ij + D_i S_ji) / (D_i + D_j), and the variance of that mean is ~ S_ij H_ij / N.
  Eigen::MatrixXd H(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const double sum = target(i) + target(j);
      H(i, j) = sum > 0 ? target(i) * target(j) / sum : 0.0;
    }
  Eigen::MatrixXd S0(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const double sum = target(i) + target(j);
      S0(i, j) = sum > 0 ? (target(j) * S(i, j) + target(i) * S(j, i)) / sum : 0.5 * (S(i, j) + S(j, i));
    }
  S0 = (0.5 * (S0 + S0.transpose())).eval();  // symmetric to the last bit
  S = S0;
  for (rep.passes = 1; rep.passes <= 20; ++rep.passes) {
    const Eigen::VectorXd r = target - S.rowwise().sum();
    const Eigen::MatrixXd W = S.cwiseProduct(H);
    const Eigen::VectorXd lambda = solve_normal_equations(W, r, dense_threshold);
    int negative = 0;
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = 0; i < n; ++i) {
        double v = S(i, j) * (1.0 + H(i, j) * (lambda(i) + lambda(j)));
        if (v < 0) {
          v = 0;
          ++negative;
        }
        S(i, j) = v;
      }
    rep.clamped += negative;
    if (negative == 0) break;
  }
  S = (0.5 * (S + S.transpose())).eval();  // exact symmetry to the last bit (eval: no aliasing)

  double sum_d2 = 0, sum_s2 = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = S(i, j) - S0(i, j);
      sum_d2 += d * d;
      sum_s2 += S0(i, j) * S0(i, j);
      if (S0(i, j) > 1e-9 * target(i)) rep.max_rel_correction = std::max(rep.max_rel_correction, std::abs(d) / S0(i, j));
    }
  rep.rms_rel_correction = sum_s2 > 0 ? std::sqrt(sum_d2 / sum_s2) : 0.0;
  if (!S.allFinite()) throw Error(ErrorCategory::Numerical, "zone smoothing: non-finite smoothed exchange areas");
  return rep;
}

}  // namespace vst::zone
