#pragma once
// Matrix-free restarted GMRES(m) (Saad & Schultz 1986; Saad, Iterative Methods for Sparse
// Linear Systems, 2nd ed., alg. 6.9) with modified Gram-Schmidt and Givens rotations, for
// (I - K) x = b where K is one transport sweep: the Krylov acceleration of source iteration
// (Modest, 3rd ed., sec. 16.9; Warsa, Wareing & Morel 2004 for DSA-free Krylov sweeps).
//
// | parameter   | unit | meaning                                                        |
// |-------------|------|----------------------------------------------------------------|
// | restart     | -    | Krylov vectors kept before a restart (memory: restart x n)     |
// | max_apply   | -    | most operator applications (= sweeps)                          |
// | tolerance   | -    | relative residual |b - A x| / |b|                              |
//
// Dot products sum fixed chunks in a fixed order, so the result does not depend on the
// thread count.
#include <functional>
#include <vector>

namespace vst::dom {

struct KrylovResult {
  int applications = 0;  // operator applications
  double residual = 0;   // relative, true residual at exit
  bool converged = false;
};

// y = A x (y sized like x by the caller).
using LinearOperator = std::function<void(const std::vector<double>& x, std::vector<double>& y)>;

// Solves A x = b from the given x; `on_apply` (may be empty) is called after each application.
KrylovResult gmres(const LinearOperator& A, const std::vector<double>& b, std::vector<double>& x, int restart, int max_apply,
                   double tolerance, const std::function<void(int)>& on_apply = {});

// Deterministic parallel dot product and norm.
double dot(const std::vector<double>& a, const std::vector<double>& b);
double norm(const std::vector<double>& a);

}  // namespace vst::dom
