// Planck emission for the grey thermal mode.
#include "solver/optics/thermal.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/optics/quadrature.h"

using namespace vst::optics;

namespace {

// ∫_a^b B_lambda d lambda by Gauss-Legendre on many log-spaced pieces (independent of the series).
double planck_integral(double a, double b, double T) {
  const GaussLegendreRule r = gauss_legendre(20);
  const int pieces = 400;
  double la = std::log(a), lb = std::log(b), sum = 0;
  for (int p = 0; p < pieces; ++p) {
    double u0 = la + (lb - la) * p / pieces, u1 = la + (lb - la) * (p + 1) / pieces;
    for (std::size_t q = 0; q < r.x.size(); ++q) {
      double u = 0.5 * (u0 + u1) + 0.5 * (u1 - u0) * r.x[q];
      double lambda = std::exp(u);
      sum += 0.5 * (u1 - u0) * r.w[q] * planck_spectral_radiance(lambda, T) * lambda;
    }
  }
  return sum;
}

}  // namespace

TEST(Thermal, StefanBoltzmannConstantFromExactSiConstants) {
  // CODATA 2018: sigma = 5.670374419e-8 W m^-2 K^-4 (exact digits given, derived from h, k, c).
  EXPECT_NEAR(kStefanBoltzmann / 5.670374419e-8, 1.0, 1e-10);
  EXPECT_NEAR(kSecondRadiation, 1.438776877e-2, 1e-11);  // CODATA 2018 c2
}

TEST(Thermal, PlanckIntegratesToSigmaT4OverPi) {
  for (double T : {300.0, 1000.0, 5778.0}) {
    double total = planck_integral(1e-8, 1e-1, T);
    EXPECT_NEAR(total / blackbody_radiance(T), 1.0, 1e-8) << "T = " << T;
  }
}

TEST(Thermal, WienDisplacement) {
  // Maximum of B_lambda at lambda T = b = 2.897771955e-3 m K (CODATA 2018). Golden-section search.
  const double T = 1500;
  double a = 1e-6, b = 4e-6;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 200; ++i) {
    double c = b - g * (b - a), d = a + g * (b - a);
    if (planck_spectral_radiance(c, T) > planck_spectral_radiance(d, T)) b = d;
    else a = c;
  }
  EXPECT_NEAR(0.5 * (a + b) * T, 2.897771955e-3, 1e-10);
}

TEST(Thermal, BlackbodyFractionAgreesWithQuadrature) {
  const double T = 1000;
  for (double lt :
       {5e-4, 1e-3, 2.897771955e-3, kSecondRadiation / 2.0 * 0.999, kSecondRadiation / 2.0 * 1.001, 1e-2, 3e-2, 1e-1}) {
    double lambda = lt / T;
    double quad = planck_integral(1e-9, lambda, T) / blackbody_radiance(T);
    EXPECT_NEAR(blackbody_fraction(lt), quad, 1e-9) << "lambda T = " << lt;
  }
  EXPECT_EQ(blackbody_fraction(0), 0.0);
  // lambda T = 10 m K: 1 - f = (15/pi^4)(z^3/3 - z^4/8 + ...), z = C2/(lambda T) (Rayleigh-Jeans end).
  double z = kSecondRadiation / 10.0;
  EXPECT_NEAR(1.0 - blackbody_fraction(10.0), 15 / std::pow(std::numbers::pi, 4) * (z * z * z / 3 - z * z * z * z / 8),
              1e-16);
  // Continuity where the two series meet (C2 / lambda T = 2).
  double at = kSecondRadiation / 2.0;
  EXPECT_NEAR(blackbody_fraction(at * (1 - 1e-12)), blackbody_fraction(at * (1 + 1e-12)), 1e-11);
}

TEST(Thermal, GreyEmission) {
  const double T = 800;
  EXPECT_NEAR(grey_surface_radiance(0.9, T), 0.9 * kStefanBoltzmann * std::pow(T, 4) / std::numbers::pi, 1e-9);
  EXPECT_NEAR(grey_gas_emission(0.5, T), 0.5 * blackbody_radiance(T), 1e-12);
  // The visible band carries a tiny part of an 800 K blackbody; bands add up to the total.
  double vis = band_blackbody_radiance(380e-9, 780e-9, T);
  double rest = band_blackbody_radiance(0, 380e-9, T) + band_blackbody_radiance(780e-9, 1.0, T);
  EXPECT_NEAR((vis + rest) / blackbody_radiance(T), 1.0, 1e-10);
  EXPECT_LT(vis / blackbody_radiance(T), 1e-5);
}
