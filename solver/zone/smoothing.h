#pragma once
// Smoothing of ray-traced direct exchange areas to exact reciprocity and conservation by a
// weighted least-squares correction (Larsen & Howell, J. Heat Transfer 108, 1986, 936-942;
// Lawson, Int. J. Heat Mass Transfer 38, 1995, 1331-1337; Modest, 3rd ed., sec. 18.4).
//
//   S0_ij = (D_j S_ij + D_i S_ji) / (D_i + D_j)          reciprocity first, D = target
//   minimise  sum_{i<j} d_ij^2 / w_ij + sum_i d_ii^2 / (2 w_ii),   w_ij = S0_ij H_ij
//   subject to  sum_j (S0_ij + d_ij) = target_i          conservation (A_i, 4 beta_i V_i)
//   =>  d_ij = w_ij (lambda_i + lambda_j),  (diag(sum_j w_ij) + W) lambda = target - S0 1
//
// Why these weights: the ray estimate of S_ij from zone i (N rays) has the binomial variance
// ~ D_i S_ij / N, so the estimate from the SMALLER zone is the better one (a small patch facing
// a large gas zone: the patch's rays measure the exchange, the zone's rays rarely hit the
// patch). S0 is the inverse-variance mean of the two estimates, its variance ~ S0_ij H_ij / N
// with H_ij = D_i D_j / (D_i + D_j), and weighting the least-squares correction by that
// variance (Lawson 1995) puts the correction where the estimates are least certain. A pair the
// rays never linked stays exactly zero. Should a corrected entry come out negative (far too
// few rays), it is set to zero and the correction repeated (at most 20 passes). The normal
// equations are solved densely (LDLT) up to dense_threshold zones, by Jacobi-preconditioned
// conjugate gradients beyond.
//
// | field               | unit | meaning                                                      |
// |---------------------|------|--------------------------------------------------------------|
// | max_rel_correction  | -    | max |S_ij - S0_ij| / S0_ij over entries > 1e-9 of the row     |
// | rms_rel_correction  | -    | sqrt(sum d^2 / sum S0^2) (Frobenius)                         |
// | raw_conservation    | -    | max_i |sum_j S_ij - target_i| / target_i before smoothing     |
// | raw_reciprocity     | -    | max |S_ij - S_ji| / (S_ij + S_ji) over entries > 1e-3 of rows  |
// | clamped             | -    | entries set to zero because the correction made them negative|
#include <Eigen/Dense>

namespace vst::zone {

struct SmoothingReport {
  double max_rel_correction = 0, rms_rel_correction = 0;
  double raw_conservation = 0, raw_reciprocity = 0;
  int clamped = 0, passes = 0;
};

// Smooths S in place. Throws vst::Error(Numerical) if the correction cannot be computed.
SmoothingReport smooth_exchange_areas(Eigen::MatrixXd& S, const Eigen::VectorXd& target, int dense_threshold);

}  // namespace vst::zone
