#include "solver/dom/krylov.h"

#include <algorithm>
#include <cmath>

namespace vst::dom {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  constexpr std::size_t kChunk = 8192;
  const std::size_t n = a.size(), nc = (n + kChunk - 1) / kChunk;
  std::vector<double> part(nc, 0.0);
  // Bare pragma (not vst::parallel_for): arithmetic on preallocated arrays, nothing can throw.
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < nc; ++c) {
    double s = 0;
    for (std::size_t i = c * kChunk, e = std::min(n, (c + 1) * kChunk); i < e; ++i) s += a[i] * b[i];
    part[c] = s;
  }
  double s = 0;
  for (double v : part) s += v;
  return s;
}

double norm(const std::vector<double>& a) { return std::sqrt(dot(a, a)); }

namespace {
void axpy(double alpha, const std::vector<double>& x, std::vector<double>& y) {
  const std::size_t n = x.size();
  // Bare pragma (not vst::parallel_for): arithmetic on preallocated arrays, nothing can throw.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) y[i] += alpha * x[i];
}
}  // namespace

KrylovResult gmres(const LinearOperator& A, const std::vector<double>& b, std::vector<double>& x, int restart, int max_apply,
                   double tolerance, const std::function<void(int)>& on_apply) {
  KrylovResult res;
  const std::size_t n = b.size();
  const double bnorm = norm(b);
  if (bnorm == 0) {
    std::fill(x.begin(), x.end(), 0.0);
    res.converged = true;
    return res;
  }
  restart = std::max(1, restart);
  std::vector<double> r(n), w(n);
  std::vector<std::vector<double>> V;
  auto apply = [&](const std::vector<double>& in, std::vector<double>& out) {
    A(in, out);
    ++res.applications;
    if (on_apply) on_apply(res.applications);
  };
  while (true) {
    // r = b - A x
    apply(x, r);
    for (std::size_t i = 0; i < n; ++i) r[i] = b[i] - r[i];
    double beta = norm(r);
    res.residual = beta / bnorm;
    if (res.residual <= tolerance) {
      res.converged = true;
      return res;
    }
    if (res.applications >= max_apply) return res;
    V.assign(1, r);
    for (double& v : V[0]) v /= beta;
    std::vector<std::vector<double>> H;  // columns of the Hessenberg matrix
    std::vector<double> cs, sn, gvec{beta};
    int k = 0;
    for (; k < restart && res.applications < max_apply; ++k) {
      apply(V[std::size_t(k)], w);
      std::vector<double> h(std::size_t(k) + 2, 0.0);
      for (int j = 0; j <= k; ++j) {
        h[std::size_t(j)] = dot(w, V[std::size_t(j)]);
        axpy(-h[std::size_t(j)], V[std::size_t(j)], w);
      }
      h[std::size_t(k) + 1] = norm(w);
      for (int j = 0; j < k; ++j) {  // previous rotations
        const double t = cs[std::size_t(j)] * h[std::size_t(j)] + sn[std::size_t(j)] * h[std::size_t(j) + 1];
        h[std::size_t(j) + 1] = -sn[std::size_t(j)] * h[std::size_t(j)] + cs[std::size_t(j)] * h[std::size_t(j) + 1];
        h[std::size_t(j)] = t;
      }
      const double d = std::hypot(h[std::size_t(k)], h[std::size_t(k) + 1]);
      const double c = d > 0 ? h[std::size_t(k)] / d : 1.0, s = d > 0 ? h[std::size_t(k) + 1] / d : 0.0;
      cs.push_back(c);
      sn.push_back(s);
      h[std::size_t(k)] = d;
      const double hk1 = h[std::size_t(k) + 1];
      h[std::size_t(k) + 1] = 0;
      gvec.push_back(-s * gvec[std::size_t(k)]);
      gvec[std::size_t(k)] *= c;
      H.push_back(h);
      const bool breakdown = hk1 <= 1e-300;
      if (!breakdown) {
        V.push_back(w);
        for (double& v : V.back()) v /= hk1;
      }
      if (std::abs(gvec[std::size_t(k) + 1]) / bnorm <= tolerance || breakdown) {
        ++k;
        break;
      }
    }
    // Solve the k x k triangular system and update x.
    std::vector<double> y(std::size_t(k), 0.0);
    for (int i = k - 1; i >= 0; --i) {
      double s = gvec[std::size_t(i)];
      for (int j = i + 1; j < k; ++j) s -= H[std::size_t(j)][std::size_t(i)] * y[std::size_t(j)];
      y[std::size_t(i)] = s / H[std::size_t(i)][std::size_t(i)];
    }
    for (int j = 0; j < k; ++j) axpy(y[std::size_t(j)], V[std::size_t(j)], x);
  }
}

}  // namespace vst::dom
