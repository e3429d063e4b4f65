// Lognormal polydisperse Mie optics.
#include "solver/optics/polydisperse.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

using namespace vst::optics;

namespace {
const Complex kSoot(1.57, -0.56);
constexpr double kRho = 1800, kLambda = 550e-9;
}  // namespace

TEST(Polydisperse, MonodisperseEqualsOneSphere) {
  const double d = 200e-9;
  ParticleOptics p = lognormal_mie(kSoot, kLambda, {d, 1.0}, kRho);
  EXPECT_EQ(p.size_nodes, 1);
  MieEfficiencies e = mie_efficiencies(kSoot, std::numbers::pi * d / kLambda);
  double mass = kRho * std::numbers::pi / 6 * d * d * d, area = std::numbers::pi * d * d / 4;
  EXPECT_NEAR(p.bulk.mass_extinction, e.Q_ext * area / mass, 1e-9 * p.bulk.mass_extinction);
  EXPECT_NEAR(p.bulk.mass_scattering, e.Q_sca * area / mass, 1e-9 * p.bulk.mass_scattering);
  EXPECT_NEAR(p.bulk.g, e.g, 1e-12);
  EXPECT_NEAR(p.bulk.albedo, e.Q_sca / e.Q_ext, 1e-12);
}

TEST(Polydisperse, RayleighRegimeMatchesLognormalMoments) {
  // Small particles: C_abs ∝ D^3, C_sca ∝ D^6. With <D^k> = D_g^k exp(k^2 ln^2 s / 2):
  //   K_abs = 6 pi E / (rho lambda) for any distribution,
  //   K_sca = (2 pi^5 F / (3 lambda^4)) <D^6> / (rho pi/6 <D^3>).
  // Finite-size corrections are O(x^2) weighted by D^5 (D^8) moments: D_g = 0.5 nm keeps them < 1e-4.
  const double dg = 0.5e-9, s = 1.5, ln2 = std::log(s) * std::log(s);
  ParticleOptics p = lognormal_mie(kSoot, kLambda, {dg, s}, kRho);
  EXPECT_NEAR(p.bulk.mass_absorption / rayleigh_mass_absorption(kSoot, kLambda, kRho), 1.0, 2e-4);
  double d6 = std::pow(dg, 6) * std::exp(18 * ln2), d3 = std::pow(dg, 3) * std::exp(4.5 * ln2);
  double k_sca = 2 * std::pow(std::numbers::pi, 5) * scattering_function(kSoot) / (3 * std::pow(kLambda, 4)) * d6 /
      (kRho * std::numbers::pi / 6 * d3);
  EXPECT_NEAR(p.bulk.mass_scattering / k_sca, 1.0, 5e-4);
}

TEST(Polydisperse, ConvergedInTheSizeQuadrature) {
  LognormalSize size{150e-9, 2.0};
  ParticleOptics fine = lognormal_mie(kSoot, kLambda, size, kRho, 0, 2000);
  ParticleOptics standard = lognormal_mie(kSoot, kLambda, size, kRho);
  EXPECT_NEAR(standard.bulk.mass_extinction / fine.bulk.mass_extinction, 1.0, 1e-9);
  EXPECT_NEAR(standard.bulk.g, fine.bulk.g, 1e-9);
  // Nearly non-absorbing water has ripple structure and resonance spikes in x; the default step
  // (x steps of 0.05 near the mass mean) lands within 5e-4 of a 20000-node reference.
  ParticleOptics w1 = lognormal_mie({1.33, -1e-8}, kLambda, {2e-6, 1.5}, 1000);
  ParticleOptics w2 = lognormal_mie({1.33, -1e-8}, kLambda, {2e-6, 1.5}, 1000, 0, 20000);
  EXPECT_GT(w1.size_nodes, 1000);
  EXPECT_NEAR(w1.bulk.mass_extinction / w2.bulk.mass_extinction, 1.0, 5e-4);
}

TEST(Polydisperse, LargeDropletsApproachGeometricOptics) {
  // D >> lambda: Q_ext -> 2, so K_ext -> 2 * <D^2> pi/4 / (rho pi/6 <D^3>) = 3 / (rho D_32),
  // approached as Q_ext - 2 = O(x^{-2/3}) (van de Hulst 1957, large spheres): the excess shrinks with D.
  const double s = 1.3, ln2 = std::log(s) * std::log(s);
  double previous = 1.0;
  for (double dg : {10e-6, 40e-6}) {
    ParticleOptics p = lognormal_mie({1.33, -1e-8}, kLambda, {dg, s}, 1000, 0, 200);
    double d32 = dg * std::exp(2.5 * ln2);  // Sauter mean diameter of a lognormal
    double excess = p.bulk.mass_extinction * 1000 * d32 / 3.0 - 1.0;
    EXPECT_GT(excess, 0.0);
    EXPECT_LT(excess, previous * std::pow(4.0, -2.0 / 3.0) * 1.2);
    previous = excess;
  }
  EXPECT_LT(previous, 0.03);
}

TEST(Polydisperse, TabulatedPhaseFunctionIsConsistentWithG) {
  ParticleOptics p = lognormal_mie(kSoot, kLambda, {120e-9, 1.6}, kRho, 361);
  ASSERT_TRUE(p.phase.has_value());
  EXPECT_NEAR(p.phase->mean_cosine(), p.bulk.g, 2e-4);
  EXPECT_GT(p.bulk.g, 0.1);  // 120 nm soot spheres scatter forward at 550 nm
  EXPECT_LT(p.bulk.albedo, 0.5);
}
