#pragma once
// Rayleigh-Debye-Gans theory for fractal aggregates (RDG-FA): the usual model for soot
// (Dobbins & Megaridis 1991, Appl. Opt. 30:4747; Koylu & Faeth 1994, J. Heat Transfer 116:152;
// Sorensen 2001, Aerosol Sci. Technol. 35:648).
//
// | parameter          | symbol | unit   | typical soot                                      |
// |--------------------|--------|--------|---------------------------------------------------|
// | refractive index   | m      | -      | 1.57 - 0.56 i (Dalzell & Sarofim 1969)            |
// | wavelength         | lambda | m      |                                                   |
// | primary diameter   | d_p    | m      | 20-50 nm                                          |
// | primaries          | N      | -      | 10-1000 per aggregate                             |
// | fractal dimension  | D_f    | -      | 1.7-1.8                                           |
// | fractal prefactor  | k_f    | -      | 1.9-2.4                                           |
// | particle density   | rho_p  | kg/m^3 | 1800                                              |
//
// Primaries are Rayleigh spheres, x_p = pi d_p/lambda, k = 2 pi/lambda:
//   C_abs^a = N C_abs^p = N 4 pi x_p^3 E(m) / k^2                     (absorption is additive)
//   dC_sca^a/dOmega = N^2 (x_p^6 F(m) / k^2) S(q R_g) (1 + cos^2 theta)/2   (unpolarised)
//   N = k_f (R_g / a)^{D_f}, a = d_p/2;  q = 2 k sin(theta/2)
// Structure factor (Dobbins & Megaridis 1991, continuous at q^2 R_g^2 = 3 D_f/2):
//   S = exp(-q^2 R_g^2 / 3)                        for q^2 R_g^2 <= 3 D_f / 2  (Guinier)
//   S = (3 D_f / (2 e q^2 R_g^2))^{D_f/2}          otherwise                  (power law)
// C_sca^a and g = <cos theta> integrate S over angle (Gauss-Legendre, split at the regime
// change: exact to round-off). Mass per aggregate N rho_p pi d_p^3 / 6.
#include <optional>

#include "solver/optics/mie.h"
#include "solver/optics/phase.h"
#include "solver/optics/rayleigh.h"

namespace vst::optics {

struct FractalAggregate {
  double primary_diameter = 30e-9;  // m
  double primaries = 400;           // N >= 1
  double fractal_dimension = 1.8;   // D_f, 1 <= D_f <= 3
  double fractal_prefactor = 2.3;   // k_f > 0
};

struct AggregateOptics {
  BulkOptics bulk;
  double radius_of_gyration = 0;  // m
  double C_abs = 0, C_sca = 0;    // m^2 per aggregate
  std::optional<TabulatedPhase> phase;
};

double fractal_radius_of_gyration(const FractalAggregate& a);
// S(q R_g) of the Dobbins-Megaridis form, argument q^2 R_g^2.
double fractal_structure_factor(double q2_rg2, double fractal_dimension);
AggregateOptics rdg_fa(Complex m, double wavelength, const FractalAggregate& aggregate, double particle_density,
                       int phase_angles = 0);

}  // namespace vst::optics
