#pragma once
// The object-space transport problem of one frame, as every solver (zone method, discrete
// ordinates, Monte Carlo) receives it, and what every solver returns.
//
// Split (first-collision source; Modest, Radiative Heat Transfer, 3rd ed., sec. 16.7/17.7): the
// direct-light engine (solver/direct) computes the UNCOLLIDED light of the light sources. A
// solver computes the COLLIDED field L_c: light that has been scattered by the gas or reflected
// by a wall at least once, plus all thermal / ambient emission that is not a light source:
//
//   w . grad L_c = -beta L_c + sigma_s ∫ p L_c dw' + S_1 p-weighted + kappa B          (gas)
//   S_1 = sigma_s G_direct (first-collision source, tet_direct.source). Solvers that resolve
//         anisotropy give it the angular shape sigma_s [f G p(w . q^) + (1 - f) G / 4 pi],
//         q^ = q_direct / |q_direct|, f = |q_direct| / G_direct (a collimated fraction along
//         the mean direct flux: exact for one point light, conserves G and q); isotropic
//         solvers use sigma_s G / 4 pi
//   J_c = rho (E_direct + E_c) + M_e                                                  (walls)
//
// Inputs, per band b (band units: photometric lm, lx, cd/m^2; grey W, W/m^2, W m^-2 sr^-1):
// | field            | layout                   | unit      | meaning                                      |
// |------------------|--------------------------|-----------|----------------------------------------------|
// | reflectance rho  | [patch * bands + b]      | -         | diffuse reflectance (0 for openings, 1 - eps |
// |                  |                          |           | in grey mode)                                |
// | exitance M_e     | [patch * bands + b]      | lm/m^2 (W/m^2) | diffuse emission NOT already a light of   |
// |                  |                          |           | the direct engine: grey eps sigma T^4, the  |
// |                  |                          |           | ambient pi L_open of openings, emitting     |
// |                  |                          |           | materials outside any [[surface]] region    |
// | open             | [patch]                  | -         | 1: an opening (absorbs, reflects nothing)    |
// | patch_direct     | irradiance [patch, b]    | lx        | mean direct irradiance E_direct (empty: none)|
// | tet_direct       | source [tet, b]          | lx/m      | tet mean sigma_s G_direct (empty: none);     |
// |                  | fluence, flux, absorbed  |           | G_direct, q_direct, beta G V (direct_light.h)|
// | medium           | kappa, sigma_s, phase,   | 1/m       | per tet and band; emission kappa B           |
// |                  | emission                 | (cd/m^3)  | (MediumOptics)                               |
//
// Outputs (TransportResult::frame: the solution.h layout, COLLIDED parts only; the solver stage
// adds the direct parts of fluence, flux and patch irradiance before storing):
// | field            | layout                        | unit    | meaning                              |
// |------------------|-------------------------------|---------|--------------------------------------|
// | patch_radiance   | [patch * bands + b]           | cd/m^2  | rho E_c / pi (reflected collided)    |
// | patch_irradiance | [patch * bands + b]           | lx      | E_c, mean over the patch             |
// | tet_source       | [(tet*bands + b) * K + k]     | cd/m^3  | SH coefficients of j(w) = sigma_s    |
// |                  |                               |         | ∫ p L_c dw' + kappa B (order 0: c_0 = |
// |                  |                               |         | sqrt(4 pi) (sigma_s G_c / 4pi + kB)) |
// | tet_fluence      | [tet * bands + b]             | lx      | G_c                                  |
// | tet_flux         | [(tet * bands + b) * 3 + axis]| lx      | q_c                                  |
//
// Energy balance of the collided field, per band (W or lm):
//   source  = Σ_tets S_1 V + Σ_patches rho E_direct A + Σ_patches M_e A + Σ_tets 4 pi kappa B V
//   sinks   = Σ_walls (1 - rho) E_c A     (absorbed_walls: patches that are not openings)
//           + Σ_openings E_c A           (escaped)
//           + Σ_tets kappa G_c V         (absorbed_gas)
//   rel_error = |source - sinks| / max(source, tiny)
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mesh/field/tet_walker.h"
#include "mesh/tet_mesh.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/medium_optics.h"
#include "solver/solution.h"

namespace vst::transport {

struct TransportProblem {
  const mesh::TetMesh* mesh = nullptr;           // required
  const mesh::TetWalker* walker = nullptr;       // required (over *mesh)
  const direct::MediumOptics* medium = nullptr;  // required (vacuum allowed)
  int num_bands = 0;
  std::vector<double> reflectance;   // [patch * bands + b]
  std::vector<double> exitance;      // [patch * bands + b]
  std::vector<std::uint8_t> open;    // [patch]
  direct::PatchDirect patch_direct;  // irradiance.bands == 0: no direct light
  direct::TetDirect tet_direct;      // source.bands == 0: no first-collision source
  double time = 0;                   // s, the frame

  std::size_t num_patches() const { return mesh->patches.size(); }
  std::size_t num_tets() const { return mesh->num_tets(); }
  bool has_patch_direct() const { return patch_direct.irradiance.bands > 0; }
  bool has_tet_direct() const { return tet_direct.source.bands > 0; }
  // Throws vst::Error(Internal) if sizes disagree or a value is negative / not finite.
  void validate() const;
};

// Per band, W or lm (see the header table).
struct EnergyBalance {
  std::vector<double> source, absorbed_walls, absorbed_gas, escaped;
  std::vector<double> rel_errors;  // per band, |source - (walls + gas + escaped)| / source
  double rel_error = 0;            // max over bands of rel_errors
};

// Where one band's iterative solve stopped.
struct BandConvergence {
  int iterations = 0;     // sweeps (DOM) or linear-solver iterations (zone)
  double residual = 0;    // final relative residual
  bool converged = true;  // residual within the tolerance before max_iterations
};

// What a solver returns. Convergence is judged by the solver stage (solve_stage.h) from
// `bands`, `tolerance`, `balance` and `balance_limit`, so both solvers are held to one rule.
struct TransportResult {
  solver::FrameSolution frame;  // collided parts, layouts above (tet_source with sh_order)
  int sh_order = 0;
  int iterations = 0;
  double residual = 0;                 // final relative residual of the linear solve (worst band)
  bool converged = false;              // every band's residual within tolerance
  std::vector<BandConvergence> bands;  // per band (empty: the solver does not report bands)
  double tolerance = 0;                // the residual tolerance the solve was asked for
  double balance_limit = 0;            // relative balance error per band the solver holds (0: no claim)
  EnergyBalance balance;
  std::vector<std::string> left_out;                    // what this scene did not need, and why
  std::vector<std::pair<std::string, double>> metrics;  // name -> value (counts, seconds, sizes)
};

// Fills balance.source from the problem and absorbed/escaped from a collided field with the
// result's patch_irradiance and tet_fluence set; computes rel_error.
void compute_energy_balance(const TransportProblem& p, TransportResult& r);
// The same relative error for one band from f's fields of that band alone (the other bands
// may still be unset): the DOM's check after each band's solve.
double band_balance_error(const TransportProblem& p, const solver::FrameSolution& f, int band);

}  // namespace vst::transport
