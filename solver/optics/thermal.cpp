#include "solver/optics/thermal.h"

#include <cmath>
#include <iterator>

#include "core/error.h"

namespace vst::optics {

double planck_spectral_radiance(double wavelength, double temperature) {
  require(wavelength > 0 && temperature >= 0, "planck_spectral_radiance: lambda > 0, T >= 0");
  if (temperature == 0) return 0.0;
  double z = kSecondRadiation / (wavelength * temperature);
  double l5 = wavelength * wavelength * wavelength * wavelength * wavelength;
  // expm1 keeps the Rayleigh-Jeans end (z -> 0) accurate; large z underflows cleanly to 0.
  return 2.0 * kPlanck * kSpeedOfLight * kSpeedOfLight / l5 / std::expm1(z);
}

double blackbody_radiance(double temperature) {
  double t2 = temperature * temperature;
  return kStefanBoltzmann * t2 * t2 / std::numbers::pi;
}

double blackbody_fraction(double lambda_T) {
  if (lambda_T <= 0) return 0.0;
  const double z = kSecondRadiation / lambda_T;
  const double pi4 = std::pow(std::numbers::pi, 4);
  if (z >= 2.0) {
    // f = 15/pi^4 sum_n e^{-n z}/n (z^3 + 3 z^2/n + 6 z/n^2 + 6/n^3): terms fall like e^{-n z}.
    double sum = 0;
    for (int n = 1; n <= 60; ++n) {
      double dn = n;
      double term = std::exp(-dn * z) / dn * (z * z * z + 3 * z * z / dn + 6 * z / (dn * dn) + 6 / (dn * dn * dn));
      sum += term;
      if (term < 1e-17 * sum) break;
    }
    return 15.0 / pi4 * sum;
  }
  // 1 - f = 15/pi^4 ∫_0^z t^3/(e^t - 1) dt; expand t/(e^t - 1) in Bernoulli numbers:
  // ∫_0^z t^3/(e^t-1) dt = sum_k B_k z^{k+3} / (k! (k+3)), converging for z < 2 pi.
  static constexpr double bernoulli[] = {1.0,
                                         -0.5,
                                         1.0 / 6,
                                         0,
                                         -1.0 / 30,
                                         0,
                                         1.0 / 42,
                                         0,
                                         -1.0 / 30,
                                         0,
                                         5.0 / 66,
                                         0,
                                         -691.0 / 2730,
                                         0,
                                         7.0 / 6,
                                         0,
                                         -3617.0 / 510,
                                         0,
                                         43867.0 / 798,
                                         0,
                                         -174611.0 / 330,
                                         0,
                                         854513.0 / 138,
                                         0,
                                         -236364091.0 / 2730,
                                         0,
                                         8553103.0 / 6};
  double sum = 0, zk = z * z * z, factorial = 1;
  for (int k = 0; k < static_cast<int>(std::size(bernoulli)); ++k) {
    if (k > 0) factorial *= k;
    sum += bernoulli[k] * zk / (factorial * (k + 3));
    zk *= z;
  }
  return 1.0 - 15.0 / pi4 * sum;
}

double band_blackbody_radiance(double lo, double hi, double temperature) {
  require(hi >= lo && lo >= 0, "band_blackbody_radiance: 0 <= lo <= hi");
  return (blackbody_fraction(hi * temperature) - blackbody_fraction(lo * temperature)) * blackbody_radiance(temperature);
}

}  // namespace vst::optics
