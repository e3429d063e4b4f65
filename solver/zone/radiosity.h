#pragma once
// The zone method's linear system for one band (Modest, Radiative Heat Transfer, 3rd ed.,
// eqs. 18.25-18.27 with isotropic scattering, sec. 18.5; Hottel & Sarofim 1967, ch. 14):
//
//   D_i x_i - r_i sum_j S_ij x_j = s_i            for every zone i
//
// | symbol | surface zone i (patch)                 | gas zone i                               |
// |--------|----------------------------------------|------------------------------------------|
// | x_i    | J_i, radiosity (W/m^2)                 | J_g,i = P_i / (4 beta_i V_i), the leaving |
// |        |                                        | power per unit extinction area (W/m^2)    |
// | D_i    | A_i (m^2)                              | 4 beta_i V_i (m^2)                        |
// | r_i    | rho_i                                  | omega_i = sigma_s / beta (zone albedo)    |
// | s_i    | A_i (rho_i E_direct,i + M_e,i) (W)     | sum_t (S_1 + 4 pi kappa B)_t V_t (W)      |
//
// S is the smoothed, symmetric direct exchange area matrix with row sums D (exchange.h,
// smoothing.h). Arrivals: A_i E_c,i = sum_j S_ij x_j (walls), beta_i V_i G_c,i = sum_j S_ij x_j
// (gas: extinguished power). Because the rows of S sum to D, the solution conserves energy to
// the solver residual.
//
// Rows with r_i = 0 (black walls, openings, non-scattering gas) have the known x_i = s_i / D_i
// and leave the system (skip_known = false keeps them in, for the test that skipping changes
// nothing). The remaining system, scaled by 1/D_i, is solved by LU (Eigen PartialPivLU) up to
// dense_threshold unknowns and by BiCGSTAB with a Jacobi preconditioner beyond, stopping at the
// relative residual `tolerance` or after max_iterations (then converged = false).
#include <vector>

#include <Eigen/Dense>

namespace vst::zone {

struct LinearSolveReport {
  int unknowns = 0;     // rows in the solved system
  int iterations = 0;   // 1 for a direct solve
  double residual = 0;  // ||A x - b|| / ||b|| of the scaled system (0 if b = 0)
  bool converged = true;
  bool dense = true;
};

struct LinearSolveSettings {
  double tolerance = 1e-6;
  int max_iterations = 500;
  int dense_threshold = 4000;
  bool skip_known = true;
  std::size_t num_patches = 0;  // zones below are patches, the rest gas zones (for messages)
};

// Returns x (every zone). D > 0, 0 <= r <= 1, s >= 0.
Eigen::VectorXd solve_radiosity(const Eigen::MatrixXd& S, const Eigen::VectorXd& D, const Eigen::VectorXd& r,
                                const Eigen::VectorXd& s, const LinearSolveSettings& settings, LinearSolveReport& report);

}  // namespace vst::zone
