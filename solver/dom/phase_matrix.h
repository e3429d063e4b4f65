#pragma once
// The discrete phase matrix of anisotropic scattering on an angular set, renormalised so that
// scattering conserves energy AND the asymmetry factor on the discrete set (Hunter & Guo 2012,
// "Phase-function normalization for accurate analysis of ultrafast collimated radiative
// transfer", Applied Optics 51(12)): without it a forward-peaked HG phase function (g -> 1)
// sampled at the ordinates loses or gains energy and its mean cosine drifts, so the
// scattered field is wrong in both magnitude and direction.
//
// In-scattering into ordinate i: sum_j P_ij L_j with P_ij = w_j Phi_ij, Phi_ij = Phi_ji, and
//   sum_i w_i Phi_ij = 1                   (energy, every incoming j; p in 1/sr)
//   sum_i w_i Phi_ij (s_i . s_j) = g       (asymmetry, every j)
// Phi_ij = p(s_i . s_j) exp(a_i + a_j + (b_i + b_j) s_i . s_j): Hunter & Guo's constraints
// with a symmetric correction (as theirs), written as an exponential factor so that Phi stays
// positive for any g; a, b (2M unknowns, 2M conditions) by damped Newton from a symmetric
// Sinkhorn start. Symmetry gives the row sums too, so an isotropic equilibrium field stays
// exactly in equilibrium.
//
// | quantity   | unit | meaning                                                         |
// |------------|------|-----------------------------------------------------------------|
// | P          | -    | M x M, row-major, P[i * M + j] = w_j Phi_ij                     |
// | g_target   | -    | phase.mean_cosine()                                             |
// | asymmetry_error | - | max_j |sum_i w_i Phi_ij mu_ij - g| after renormalisation       |
// | energy_error | -  | max_j |sum_i w_i Phi_ij - 1|                                      |
#include <vector>

#include "solver/dom/angular_set.h"
#include "solver/optics/phase.h"

namespace vst::dom {

struct PhaseMatrix {
  int size = 0;
  std::vector<double> P;    // [i * size + j]
  double energy_error = 0;  // after renormalisation
  double asymmetry_error = 0;
  double raw_energy_error = 0;  // of the plain sampled p (for reports)
  double raw_asymmetry_error = 0;
  bool asymmetry_conserved = false;  // false: Newton failed, energy-only (Sinkhorn) fallback
};

PhaseMatrix make_phase_matrix(const AngularSet& q, const optics::PhaseFunction& phase);

}  // namespace vst::dom
