#pragma once
// Thermal emission for the grey heat-transfer mode (one band, W m^-2 sr^-1).
//
// | quantity                 | symbol   | unit               | value / definition                    |
// |--------------------------|----------|--------------------|---------------------------------------|
// | Planck constant          | h        | J s                | 6.62607015e-34 (exact, SI 2019)       |
// | Boltzmann constant       | k_B      | J/K                | 1.380649e-23 (exact)                  |
// | speed of light           | c        | m/s                | 299792458 (exact)                     |
// | Stefan-Boltzmann         | sigma    | W m^-2 K^-4        | 2 pi^5 k^4 / (15 h^3 c^2)             |
// | second radiation const.  | C2       | m K                | h c / k_B = 1.438777e-2               |
// | spectral radiance        | B_lambda | W m^-2 sr^-1 m^-1  | 2 h c^2 / lambda^5 / (e^{C2/λT} - 1)  |
// | total radiance           | B        | W m^-2 sr^-1       | sigma T^4 / pi                        |
// | blackbody fraction       | f(λT)    | -                  | ∫_0^λ B_λ dλ / (σT⁴/π) (Modest ch. 1) |
#include <numbers>

namespace vst::optics {

inline constexpr double kPlanck = 6.62607015e-34;
inline constexpr double kBoltzmann = 1.380649e-23;
inline constexpr double kSpeedOfLight = 299792458.0;
inline constexpr double kStefanBoltzmann = 2.0 * std::numbers::pi * std::numbers::pi * std::numbers::pi * std::numbers::pi *
    std::numbers::pi * kBoltzmann * kBoltzmann * kBoltzmann * kBoltzmann /
    (15.0 * kPlanck * kPlanck * kPlanck * kSpeedOfLight * kSpeedOfLight);
inline constexpr double kSecondRadiation = kPlanck * kSpeedOfLight / kBoltzmann;  // m K

// Planck's law in vacuum (refractive index 1), W m^-2 sr^-1 per metre of wavelength.
double planck_spectral_radiance(double wavelength, double temperature);
// sigma T^4 / pi, W m^-2 sr^-1.
double blackbody_radiance(double temperature);
// Fraction of blackbody emission below wavelength lambda at temperature T, as a function of
// lambda*T (m K). Exponential series (Modest, Radiative Heat Transfer, 3rd ed., ch. 1) for
// C2/λT >= 2, the small-argument series of the Planck integral otherwise; |error| < 1e-12.
double blackbody_fraction(double lambda_T);
// Blackbody radiance emitted in [lo, hi] (m), W m^-2 sr^-1.
double band_blackbody_radiance(double lo, double hi, double temperature);

// Grey surface: epsilon sigma T^4 / pi (W m^-2 sr^-1). Grey gas: emission per unit volume and
// solid angle kappa sigma T^4 / pi (W m^-3 sr^-1), kappa the absorption coefficient (1/m).
inline double grey_surface_radiance(double emissivity, double temperature) {
  return emissivity * blackbody_radiance(temperature);
}
inline double grey_gas_emission(double kappa, double temperature) { return kappa * blackbody_radiance(temperature); }

}  // namespace vst::optics
