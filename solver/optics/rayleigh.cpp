#include "solver/optics/rayleigh.h"

#include <numbers>

#include "core/error.h"

namespace vst::optics {

std::complex<double> lorentz_lorenz(std::complex<double> m) {
  std::complex<double> m2 = std::conj(m) * std::conj(m);  // B&H convention: Im >= 0 absorbs
  return (m2 - 1.0) / (m2 + 2.0);
}

double absorption_function(std::complex<double> m) { return lorentz_lorenz(m).imag(); }

double scattering_function(std::complex<double> m) { return std::norm(lorentz_lorenz(m)); }

RayleighEfficiencies rayleigh_efficiencies(std::complex<double> m, double x) {
  RayleighEfficiencies r;
  r.Q_abs = 4.0 * x * absorption_function(m);
  r.Q_sca = 8.0 / 3.0 * x * x * x * x * scattering_function(m);
  r.Q_ext = r.Q_abs + r.Q_sca;
  return r;
}

double rayleigh_mass_absorption(std::complex<double> m, double wavelength, double particle_density) {
  require(wavelength > 0 && particle_density > 0, "rayleigh_mass_absorption: lambda, rho > 0");
  // C_abs = pi^2 d^3 E / lambda per sphere of mass rho pi d^3 / 6.
  return 6.0 * std::numbers::pi * absorption_function(m) / (particle_density * wavelength);
}

}  // namespace vst::optics
