#include "solver/dom/phase_matrix.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <glm/geometric.hpp>

namespace vst::dom {

namespace {
struct Moments {
  Eigen::VectorXd E, G;  // per column j: sum_i w_i Phi_ij, sum_i w_i Phi_ij mu_ij
};
}  // namespace

PhaseMatrix make_phase_matrix(const AngularSet& q, const optics::PhaseFunction& phase) {
  const int M = int(q.size());
  const double g = phase.mean_cosine();
  Eigen::MatrixXd mu(M, M), p(M, M);
  Eigen::VectorXd w(M);
  for (int i = 0; i < M; ++i) w[i] = q.w[std::size_t(i)];
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < M; ++j) {
      mu(i, j) = std::clamp(glm::dot(q.dir[std::size_t(i)], q.dir[std::size_t(j)]), -1.0, 1.0);
      p(i, j) = phase.eval(mu(i, j));
    }
  auto phi_of = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    Eigen::MatrixXd phi(M, M);
    for (int i = 0; i < M; ++i)
      for (int j = 0; j < M; ++j) phi(i, j) = p(i, j) * std::exp(a[i] + a[j] + (b[i] + b[j]) * mu(i, j));
    return phi;
  };
  auto moments = [&](const Eigen::MatrixXd& phi) {
    Moments m;
    m.E = phi.transpose() * w;
    m.G = (phi.cwiseProduct(mu)).transpose() * w;
    return m;
  };
  auto errors = [&](const Moments& m) {
    return std::pair{(m.E.array() - 1).abs().maxCoeff(), (m.G.array() - g).abs().maxCoeff()};
  };
  PhaseMatrix out;
  out.size = M;
  std::tie(out.raw_energy_error, out.raw_asymmetry_error) = errors(moments(p));

  // Start: symmetric Sinkhorn scaling d_i d_j (energy only), a = log d.
  Eigen::VectorXd a = Eigen::VectorXd::Zero(M), b = Eigen::VectorXd::Zero(M);
  for (int it = 0; it < 500; ++it) {
    const Moments m = moments(phi_of(a, b));
    if ((m.E.array() - 1).abs().maxCoeff() < 1e-13) break;
    a -= 0.5 * m.E.array().log().matrix();
  }
  const Eigen::VectorXd a_sinkhorn = a;
  // Newton on F = (E - 1, G - g) in (a, b), with backtracking on |F|.
  bool ok = false;
  for (int it = 0; it < 60; ++it) {
    const Eigen::MatrixXd phi = phi_of(a, b);
    const Moments m = moments(phi);
    Eigen::VectorXd F(2 * M);
    F << m.E.array() - 1, m.G.array() - g;
    const double fn = F.lpNorm<Eigen::Infinity>();
    if (fn < 1e-12) {
      ok = true;
      break;
    }
    // dE_j/da_k = w_k Phi_kj + delta_jk E_j, dE_j/db_k = w_k Phi_kj mu_kj + delta_jk G_j,
    // dG_j/da_k = w_k Phi_kj mu_kj + delta_jk G_j, dG_j/db_k = w_k Phi_kj mu_kj^2 + delta_jk H_j.
    const Eigen::MatrixXd wphi = (w.asDiagonal() * phi).transpose();  // (j, k) = w_k Phi_kj
    const Eigen::MatrixXd wphimu = (w.asDiagonal() * phi.cwiseProduct(mu)).transpose();
    const Eigen::MatrixXd wphimu2 = (w.asDiagonal() * phi.cwiseProduct(mu).cwiseProduct(mu)).transpose();
    const Eigen::VectorXd H = wphimu2.rowwise().sum();
    Eigen::MatrixXd J(2 * M, 2 * M);
    J.topLeftCorner(M, M) = wphi;
    J.topLeftCorner(M, M).diagonal() += m.E;
    J.topRightCorner(M, M) = wphimu;
    J.topRightCorner(M, M).diagonal() += m.G;
    J.bottomLeftCorner(M, M) = wphimu;
    J.bottomLeftCorner(M, M).diagonal() += m.G;
    J.bottomRightCorner(M, M) = wphimu2;
    J.bottomRightCorner(M, M).diagonal() += H;
    const Eigen::VectorXd step = J.colPivHouseholderQr().solve(-F);
    if (!step.allFinite()) break;
    double t = 1;
    for (; t > 1e-6; t /= 2) {
      const Eigen::VectorXd a2 = a + t * step.head(M), b2 = b + t * step.tail(M);
      const Moments m2 = moments(phi_of(a2, b2));
      Eigen::VectorXd F2(2 * M);
      F2 << m2.E.array() - 1, m2.G.array() - g;
      if (F2.allFinite() && F2.lpNorm<Eigen::Infinity>() < fn) {
        a = a2;
        b = b2;
        break;
      }
    }
    if (t <= 1e-6) break;
  }
  if (!ok) {
    a = a_sinkhorn;
    b.setZero();
  }
  const Eigen::MatrixXd phi = phi_of(a, b);
  std::tie(out.energy_error, out.asymmetry_error) = errors(moments(phi));
  out.asymmetry_conserved = ok;
  out.P.resize(std::size_t(M) * std::size_t(M));
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < M; ++j) out.P[std::size_t(i) * std::size_t(M) + std::size_t(j)] = w[j] * phi(i, j);
  return out;
}

}  // namespace vst::dom
