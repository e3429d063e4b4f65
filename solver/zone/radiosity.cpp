#include "solver/zone/radiosity.h"

#include <cmath>
#include <string>

#include <Eigen/IterativeLinearSolvers>

#include "core/error.h"

namespace vst::zone {

Eigen::VectorXd solve_radiosity(const Eigen::MatrixXd& S, const Eigen::VectorXd& D, const Eigen::VectorXd& r,
                                const Eigen::VectorXd& s, const LinearSolveSettings& st, LinearSolveReport& rep) {
  const Eigen::Index n = S.rows();
  require(S.cols() == n && D.size() == n && r.size() == n && s.size() == n, "solve_radiosity: sizes disagree");
  for (Eigen::Index i = 0; i < n; ++i) require(D(i) > 0, "solve_radiosity: a zone with zero area or extinction");

  // Known rows first: x = s / D where r = 0.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Index> unknown, known;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!st.skip_known || r(i) > 0) unknown.push_back(i);
    else known.push_back(i);
  }
  for (Eigen::Index i : known) x(i) = s(i) / D(i);

  const Eigen::Index m = Eigen::Index(unknown.size());
  rep = {};
  rep.unknowns = int(m);
  if (m == 0) return x;
  Eigen::MatrixXd A(m, m);
  Eigen::VectorXd b(m);
  for (Eigen::Index a = 0; a < m; ++a) {
    const Eigen::Index i = unknown[std::size_t(a)];
    const double f = r(i) / D(i);
    double rhs = s(i);
    for (Eigen::Index j : known) rhs += r(i) * S(i, j) * x(j);
    b(a) = rhs / D(i);
    for (Eigen::Index c = 0; c < m; ++c) A(a, c) = -f * S(i, unknown[std::size_t(c)]);
    A(a, a) += 1.0;
  }
  const double bnorm = b.norm();
  Eigen::VectorXd y;
  if (bnorm == 0) {
    y = Eigen::VectorXd::Zero(m);
  } else if (m <= st.dense_threshold) {
    y = A.partialPivLu().solve(b);
    rep.iterations = 1;
  } else {
    rep.dense = false;
    Eigen::BiCGSTAB<Eigen::MatrixXd, Eigen::DiagonalPreconditioner<double>> solver;
    solver.setTolerance(st.tolerance);
    solver.setMaxIterations(st.max_iterations);
    solver.compute(A);
    y = solver.solve(b);
    rep.iterations = int(solver.iterations());
  }
  for (Eigen::Index a = 0; a < m; ++a)
    if (!std::isfinite(y(a))) {
      const std::size_t i = std::size_t(unknown[std::size_t(a)]);
      const std::string zone =
          i < st.num_patches ? "patch " + std::to_string(i) : "gas zone " + std::to_string(i - st.num_patches);
      throw Error(ErrorCategory::Numerical,
                  "zone radiosity solve: non-finite radiosity of " + zone + " (overflow or a singular system)");
    }
  rep.residual = bnorm > 0 ? (A * y - b).norm() / bnorm : 0.0;
  rep.converged = rep.residual <= st.tolerance;
  for (Eigen::Index a = 0; a < m; ++a) x(unknown[std::size_t(a)]) = y(a);
  return x;
}

}  // namespace vst::zone
