// Mie theory for homogeneous spheres against published values and analytic identities.
#include "solver/optics/mie.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/optics/quadrature.h"
#include "solver/optics/rayleigh.h"

using namespace vst::optics;

namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

// MIEV0's built-in self-test (Wiscombe, MIEV0.f subroutine TESTMI): x = 10, m = 1.5 - 0.1i.
TEST(Mie, Miev0SelfTest) {
  MieEfficiencies e = mie_efficiencies({1.5, -0.1}, 10.0);
  EXPECT_LT(rel(e.Q_ext, 2.459790528), 1e-8);
  EXPECT_LT(rel(e.Q_sca, 1.235144209), 1e-8);
  EXPECT_LT(rel(e.g * e.Q_sca, 1.139234775), 1e-8);
}

// Test cases 5-19 of Wiscombe (1979), NCAR/TN-140+STR, as printed (6 decimals) by MVTstNew.f of
// the MIEV0 distribution (transcribed in S. Prahl's miepython tests). NaN = not printed there.
struct WiscombeCase {
  double n, k, x;
  double Q_ext, Q_sca, g;
};

class MieWiscombe : public ::testing::TestWithParam<WiscombeCase> {};

TEST_P(MieWiscombe, MatchesPublishedTable) {
  const WiscombeCase c = GetParam();
  MieEfficiencies e = mie_efficiencies({c.n, -c.k}, c.x);
  const double tol = 1.5e-6;  // half a unit of the sixth decimal, plus margin
  if (!std::isnan(c.Q_ext)) { EXPECT_NEAR(e.Q_ext, c.Q_ext, tol); }
  EXPECT_NEAR(e.Q_sca, c.Q_sca, tol);
  EXPECT_NEAR(e.g, c.g, tol);
  EXPECT_TRUE(std::isfinite(e.Q_back) && e.Q_back >= 0);
}

constexpr double kNotPrinted = std::numeric_limits<double>::quiet_NaN();
INSTANTIATE_TEST_SUITE_P(Table, MieWiscombe,
                         ::testing::Values(WiscombeCase{0.75, 0, 0.099, kNotPrinted, 0.000007, 0.001448},
                                           WiscombeCase{0.75, 0, 0.101, kNotPrinted, 0.000008, 0.001507},
                                           WiscombeCase{0.75, 0, 10, 2.232265, 2.232265, 0.896473},
                                           WiscombeCase{0.75, 0, 1000, 1.997908, 1.997908, 0.844944},
                                           WiscombeCase{1.33, 1e-5, 1, kNotPrinted, 0.093923, 0.184517},
                                           WiscombeCase{1.33, 1e-5, 100, 2.101321, 2.096594, 0.868959},
                                           WiscombeCase{1.33, 1e-5, 10000, 2.004089, 1.723857, 0.907840},
                                           WiscombeCase{1.5, 1, 0.055, 0.101491, 0.000011, 0.000491},
                                           WiscombeCase{1.5, 1, 0.056, 0.103347, 0.000012, 0.000509},
                                           WiscombeCase{1.5, 1, 1, 2.336321, 0.663454, 0.192136},
                                           WiscombeCase{1.5, 1, 100, 2.097502, 1.283697, 0.850252},
                                           WiscombeCase{1.5, 1, 10000, 2.004368, 1.236575, 0.846309},
                                           WiscombeCase{10, 10, 1, 2.532993, 2.049405, -0.110664},
                                           WiscombeCase{10, 10, 100, 2.071124, 1.836785, 0.556215},
                                           WiscombeCase{10, 10, 10000, 2.005914, 1.795393, 0.548194}));

// Backscatter amplitudes S1(180 deg) of test cases 5-8 (same source), van de Hulst convention.
TEST(Mie, BackscatterAmplitudesOfNonAbsorbingCases) {
  struct Back {
    double x;
    std::complex<double> s1;
  } cases[] = {{0.099, {1.81756e-8, -1.64810e-4}},
               {0.101, {2.04875e-8, -1.74965e-4}},
               {10.0, {-1.07857, -3.60881e-2}},
               {1000.0, {1.70578e1, 4.84251e2}}};
  for (const Back& b : cases) {
    MieSphere s({0.75, 0.0}, b.x);
    auto [s1, s2] = s.amplitudes(-1.0);
    EXPECT_NEAR(s1.real(), b.s1.real(), 6e-6 * std::abs(b.s1)) << "x = " << b.x;
    EXPECT_NEAR(s1.imag(), b.s1.imag(), 6e-6 * std::abs(b.s1)) << "x = " << b.x;
    // Q_back = 4 |S1(180)|^2 / x^2 (B&H ch. 4).
    EXPECT_LT(rel(s.efficiencies().Q_back, 4.0 * std::norm(s1) / (b.x * b.x)), 1e-12);
  }
}

// Amplitudes of test case 14 (x = 1, m = 1.5 - 1i) at 0, 30, ..., 180 degrees (same source).
TEST(Mie, AmplitudesOfCase14) {
  const double s1[7][2] = {{0.584080, 0.190515}, {0.565702, 0.187200}, {0.517525, 0.178443}, {0.456340, 0.167167},
                           {0.400212, 0.156643}, {0.362157, 0.149391}, {0.348844, 0.146829}};
  const double s2[7][2] = {{0.584080, 0.190515},   {0.500161, 0.145611},   {0.287964, 0.041054},  {0.0362285, -0.0618265},
                           {-0.174875, -0.122959}, {-0.305682, -0.143846}, {-0.348844, -0.146829}};
  MieSphere s({1.5, -1.0}, 1.0);
  for (int i = 0; i < 7; ++i) {
    auto [a, b] = s.amplitudes(std::cos(i * 30.0 * std::numbers::pi / 180.0));
    EXPECT_NEAR(a.real(), s1[i][0], 1e-6);
    EXPECT_NEAR(a.imag(), s1[i][1], 1e-6);
    EXPECT_NEAR(b.real(), s2[i][0], 1e-6);
    EXPECT_NEAR(b.imag(), s2[i][1], 1e-6);
  }
}

TEST(Mie, RayleighLimit) {
  // x -> 0: Q_sca = 8/3 x^4 F(m), Q_abs = 4 x E(m) (B&H ch. 5), relative error
  // O((|m| x)^2): take |m| x = 1e-3.
  for (std::complex<double> m : {std::complex<double>(1.5, 0), {1.57, -0.56}, {1.33, -1e-8}, {10, -10}}) {
    const double x = 1e-3 / std::abs(m);
    MieEfficiencies e = mie_efficiencies(m, x);
    RayleighEfficiencies r = rayleigh_efficiencies(m, x);
    EXPECT_LT(rel(e.Q_sca, r.Q_sca), 1e-4) << m;
    if (r.Q_abs > 0) { EXPECT_LT(rel(e.Q_abs, r.Q_abs), 1e-4) << m; }
    EXPECT_NEAR(e.g, 0.0, 1e-5);  // Rayleigh scattering is symmetric fore/aft
  }
  // Convergence is O(x^2): the error drops 100x per decade of x.
  MieEfficiencies e1 = mie_efficiencies({1.5, 0}, 1e-2), e2 = mie_efficiencies({1.5, 0}, 1e-3);
  double d1 = rel(e1.Q_sca, rayleigh_efficiencies({1.5, 0}, 1e-2).Q_sca);
  double d2 = rel(e2.Q_sca, rayleigh_efficiencies({1.5, 0}, 1e-3).Q_sca);
  EXPECT_NEAR(d1 / d2, 100.0, 1.0);
}

TEST(Mie, OpticalTheorem) {
  // Q_ext = (4 / x^2) Re S(0) (the optical theorem, B&H ch. 3-4), S(0) = S1(0) = S2(0).
  for (std::complex<double> m : {std::complex<double>(1.33, -1e-8), {1.57, -0.56}, {0.75, 0}, {10, -10}})
    for (double x : {0.01, 0.7, 5.0, 60.0, 3000.0}) {
      MieSphere s(m, x);
      auto [s1, s2] = s.amplitudes(1.0);
      EXPECT_LT(std::abs(s1 - s2), 1e-12 * std::abs(s1));
      EXPECT_LT(rel(4.0 / (x * x) * s1.real(), s.efficiencies().Q_ext), 1e-11) << m << " x=" << x;
    }
}

TEST(Mie, RealIndexDoesNotAbsorb) {
  for (double n : {0.75, 1.33, 1.5, 3.0})
    for (double x : {0.05, 1.0, 10.0, 1000.0}) {
      MieEfficiencies e = mie_efficiencies({n, 0.0}, x);
      EXPECT_LT(rel(e.Q_ext, e.Q_sca), 1e-12) << "n=" << n << " x=" << x;
    }
}

TEST(Mie, BackwardAmplitudesAreOpposite) {
  // S2(180 deg) = -S1(180 deg) (pi_n(-1) = -tau_n(-1), B&H ch. 4).
  for (std::complex<double> m : {std::complex<double>(1.5, -0.1), {1.57, -0.56}, {10, -10}})
    for (double x : {0.1, 3.0, 250.0}) {
      auto [s1, s2] = MieSphere(m, x).amplitudes(-1.0);
      EXPECT_LT(std::abs(s1 + s2), 1e-12 * std::abs(s1));
    }
}

TEST(Mie, PhaseFunctionIsNormalisedAndHasMeanCosineG) {
  const GaussLegendreRule r = gauss_legendre(400);
  for (std::complex<double> m : {std::complex<double>(1.33, -1e-5), {1.57, -0.56}})
    for (double x : {0.5, 5.0, 30.0}) {
      MieSphere s(m, x);
      double norm = 0, first = 0;
      for (std::size_t i = 0; i < r.x.size(); ++i) {
        double p = s.phase_function(r.x[i]);
        norm += 2 * std::numbers::pi * r.w[i] * p;
        first += 2 * std::numbers::pi * r.w[i] * p * r.x[i];
      }
      EXPECT_NEAR(norm, 1.0, 1e-9) << m << " x=" << x;
      EXPECT_NEAR(first, s.efficiencies().g, 1e-9) << m << " x=" << x;
    }
}

TEST(Mie, LogarithmicDerivativeMatchesClosedForm) {
  // D_0(z) = cot z, D_1(z) = -1/z + 1/(1/z - cot z) for complex z (from psi_0 = sin z).
  for (std::complex<double> z : {std::complex<double>(1.5, -0.7), {30.0, -2.0}, {0.01, -0.002}}) {
    std::vector<std::complex<double>> d = log_derivative(z, 40);
    std::complex<double> cot = std::cos(z) / std::sin(z);
    EXPECT_LT(std::abs(d[0] - cot), 1e-12 * std::abs(cot)) << z;
    std::complex<double> d1 = -1.0 / z + 1.0 / (1.0 / z - cot);
    EXPECT_LT(std::abs(d[1] - d1), 1e-10 * std::abs(d1)) << z;
  }
}

TEST(Mie, StableAcrossTheSizeRange) {
  // No overflow, NaN or negative efficiencies from x = 1e-3 to 2e4, weak to strong absorption.
  for (std::complex<double> m : {std::complex<double>(1.33, -1e-8), {1.57, -0.56}, {10, -10}, {0.75, 0}})
    for (double x : {1e-3, 0.3, 7.0, 200.0, 4500.0, 20000.0}) {
      MieEfficiencies e = mie_efficiencies(m, x);
      EXPECT_TRUE(std::isfinite(e.Q_ext) && std::isfinite(e.Q_sca) && std::isfinite(e.g)) << m << " x=" << x;
      EXPECT_GT(e.Q_ext, 0);
      EXPECT_GE(e.Q_abs, -1e-12 * e.Q_ext);
      EXPECT_LE(e.Q_sca, e.Q_ext * (1 + 1e-12));
      EXPECT_LE(std::abs(e.g), 1.0);
      if (x >= 4500) {
        EXPECT_NEAR(e.Q_ext, 2.0, 0.02);  // extinction paradox: Q_ext -> 2
      }
    }
}
