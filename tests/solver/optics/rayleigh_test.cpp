// Rayleigh-limit functions E(m), F(m) and mass absorption.
#include "solver/optics/rayleigh.h"

#include <numbers>

#include <gtest/gtest.h>

using namespace vst::optics;

TEST(Rayleigh, SootFunctionsByHand) {
  // m = 1.57 - 0.56i (Dalzell & Sarofim): m_bh^2 = 2.1513 + 1.7584i, so
  // (m^2-1)/(m^2+2) = (1.1513 + 1.7584i)/(4.1513 + 1.7584i) = 0.3872699 + 0.2595391i
  // (hand calculation, checked with a separate script): E(m) = 0.2595391, F(m) = 0.2173385.
  std::complex<double> m(1.57, -0.56);
  EXPECT_NEAR(lorentz_lorenz(m).real(), 0.3872699, 1e-7);
  EXPECT_NEAR(absorption_function(m), 0.2595391, 1e-7);
  EXPECT_NEAR(scattering_function(m), 0.2173385, 1e-7);
  // A non-absorbing sphere has E = 0; water-like index: (1.7689-1)/(1.7689+2) = 0.204012.
  EXPECT_EQ(absorption_function({1.33, 0.0}), 0.0);
  EXPECT_NEAR(lorentz_lorenz({1.33, 0.0}).real(), 0.7689 / 3.7689, 1e-12);
}

TEST(Rayleigh, MassAbsorptionIsSizeIndependent) {
  // Q_abs pi r^2 / (rho 4/3 pi r^3) with Q_abs = 4 x E = 6 pi E / (rho lambda) for any r.
  std::complex<double> m(1.57, -0.56);
  const double lambda = 550e-9, rho = 1800;
  for (double r : {1e-9, 5e-9}) {
    double x = 2 * std::numbers::pi * r / lambda;
    double k_abs =
        rayleigh_efficiencies(m, x).Q_abs * std::numbers::pi * r * r / (rho * 4.0 / 3.0 * std::numbers::pi * r * r * r);
    EXPECT_NEAR(k_abs / rayleigh_mass_absorption(m, lambda, rho), 1.0, 1e-12);
  }
  // Soot at 550 nm: 6 pi 0.2595391 / (1800 kg/m^3 * 550e-9 m) = 4941.61 m^2/kg (hand value).
  EXPECT_NEAR(rayleigh_mass_absorption(m, lambda, rho), 4941.61, 0.01);
}
