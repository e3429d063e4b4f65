#pragma once
// Small-particle (Rayleigh) optics and the bulk, mass-specific quantities every soot model
// reports.
//
// | quantity        | symbol | unit  | definition (m = n - i k, B&H ch. 5)                     |
// |-----------------|--------|-------|---------------------------------------------------------|
// | Lorentz-Lorenz  | L(m)   | -     | (m_bh^2 - 1)/(m_bh^2 + 2), m_bh = n + i k                |
// | absorption fn   | E(m)   | -     | Im L(m) >= 0                                            |
// | scattering fn   | F(m)   | -     | |L(m)|^2                                                |
// | Rayleigh Q_abs  |        | -     | 4 x E(m)                  (B&H eq. 5.11)                |
// | Rayleigh Q_sca  |        | -     | (8/3) x^4 F(m)            (B&H eq. 5.8)                 |
// | mass-specific   | K_ext, K_abs, K_sca | m^2/kg | cross section / particle mass          |
// | albedo          | omega  | -     | K_sca / K_ext                                           |
// | asymmetry       | g      | -     | mean cosine of the phase function                      |
#include <complex>

namespace vst::optics {

struct BulkOptics {
  double mass_extinction = 0;  // m^2/kg
  double mass_absorption = 0;  // m^2/kg
  double mass_scattering = 0;  // m^2/kg
  double albedo = 0;           // -
  double g = 0;                // -
};

std::complex<double> lorentz_lorenz(std::complex<double> m);  // m = n - i k
double absorption_function(std::complex<double> m);           // E(m)
double scattering_function(std::complex<double> m);           // F(m)

struct RayleighEfficiencies {
  double Q_abs = 0, Q_sca = 0, Q_ext = 0;
};
RayleighEfficiencies rayleigh_efficiencies(std::complex<double> m, double x);

// Mass absorption of any particle in the Rayleigh limit, independent of size:
// K_abs = 6 pi E(m) / (rho lambda)  (m^2/kg; rho particle density kg/m^3, lambda in m).
double rayleigh_mass_absorption(std::complex<double> m, double wavelength, double particle_density);

}  // namespace vst::optics
