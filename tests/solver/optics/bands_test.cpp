// Band sets: photometric scaling, spectral weights, RGB <-> spectral conversion.
#include "solver/optics/bands.h"

#include <numeric>

#include <gtest/gtest.h>

#include "solver/optics/cie.h"

using namespace vst::optics;
using vst::Rgb;

namespace {
constexpr double nm = 1e-9;
}

TEST(RgbBands, WeightsAndWavelengths) {
  BandSet b = BandSet::rgb();
  ASSERT_EQ(b.size(), 3);
  EXPECT_EQ(b.mode(), BandSet::Mode::Rgb);
  EXPECT_DOUBLE_EQ(b[0].luminance_weight, 0.2126);
  EXPECT_DOUBLE_EQ(b[1].luminance_weight, 0.7152);
  EXPECT_DOUBLE_EQ(b[2].luminance_weight, 0.0722);
  // Representative wavelengths: dominant wavelengths of the primaries (cie_test checks them).
  EXPECT_NEAR(b[0].wavelength / nm, 611.37, 0.01);
  EXPECT_NEAR(b[1].wavelength / nm, 549.14, 0.01);
  EXPECT_NEAR(b[2].wavelength / nm, 464.20, 0.01);
  // Y of white (1,1,1) cd/m^2 is 1 cd/m^2.
  std::array<double, 3> white{1, 1, 1};
  EXPECT_NEAR(b.luminance(white), 1.0, 1e-15);
}

TEST(RgbBands, EmissionIsScaledToTheGivenLuminance) {
  BandSet b = BandSet::rgb();
  BandSpectrum e = b.emission({1.0, 0.5, 0.2}, 250.0);
  EXPECT_NEAR(b.luminance(e), 250.0, 1e-12);
  EXPECT_NEAR(e[1] / e[0], 0.5, 1e-15);  // chromaticity kept
  EXPECT_NEAR(e[2] / e[0], 0.2, 1e-15);
  Rgb rgb = b.to_rgb(e);
  EXPECT_DOUBLE_EQ(rgb.x, e[0]);
}

TEST(SpectralBands, EvenSplitAndPhotopicWeights) {
  const int n = 16;
  BandSet b = BandSet::spectral(n);
  ASSERT_EQ(b.size(), n);
  const CieObserver& cie = CieObserver::cie1931();
  double v_total = cie.integrate(380 * nm, 780 * nm).y, sum = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(b[i].lo / nm, 380 + 25.0 * i, 1e-9);
    EXPECT_NEAR(b[i].hi / nm, 405 + 25.0 * i, 1e-9);
    EXPECT_NEAR(b[i].wavelength, 0.5 * (b[i].lo + b[i].hi), 1e-18);
    EXPECT_NEAR(b[i].luminance_weight, cie.integrate(b[i].lo, b[i].hi).y / v_total, 1e-14);
    sum += b[i].luminance_weight;
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
  // Hand values (trapezoids of the 5 nm table, independent script): the two bands either side of
  // 555 nm hold 0.223435 and 0.223477 of V(lambda), the most of any 25 nm band.
  EXPECT_NEAR(b[6].luminance_weight, 0.2234352, 1e-6);  // 530-555 nm
  EXPECT_NEAR(b[7].luminance_weight, 0.2234773, 1e-6);  // 555-580 nm
  for (int i = 0; i < n; ++i) EXPECT_LE(b[i].luminance_weight, b[7].luminance_weight);
  // A flat spectrum of level Y has luminance Y (the definition of the spectral band scale).
  BandSpectrum flat(n, 42.0);
  EXPECT_NEAR(b.luminance(flat), 42.0, 1e-12);
}

TEST(SpectralBands, GreyReflectanceStaysFlatAndColoursRoundTrip) {
  BandSet b = BandSet::spectral(16);
  BandSpectrum grey = b.from_rgb(Rgb(0.35));
  for (int i = 0; i < b.size(); ++i) EXPECT_NEAR(grey[i], 0.35, 1e-12) << "band " << i;
  // Inside the gamut of positive smooth spectra the uplift is exact: to_rgb(from_rgb(c)) = c.
  for (Rgb c : {Rgb(0.2, 0.5, 0.3), Rgb(0.8, 0.6, 0.4), Rgb(0.3, 0.3, 0.6)}) {
    BandSpectrum s = b.from_rgb(c);
    for (int i = 0; i < b.size(); ++i) ASSERT_GE(s[i], 0.0);
    Rgb back = b.to_rgb(s);
    EXPECT_NEAR(back.x, c.x, 1e-10);
    EXPECT_NEAR(back.y, c.y, 1e-10);
    EXPECT_NEAR(back.z, c.z, 1e-10);
  }
  // Emission is scaled to the requested luminance even for saturated colours (clipped lobes).
  BandSpectrum red = b.emission({1, 0, 0}, 80.0);
  EXPECT_NEAR(b.luminance(red), 80.0, 1e-10);
  for (int i = 0; i < b.size(); ++i) EXPECT_GE(red[i], 0.0);
  EXPECT_GT(red[b.size() - 3], red[2]);  // red light sits at long wavelengths
}

TEST(GreyBand, IsOneThermalBand) {
  BandSet b = BandSet::grey();
  ASSERT_EQ(b.size(), 1);
  EXPECT_FALSE(b.photometric());
  std::array<double, 1> v{123.0};
  EXPECT_DOUBLE_EQ(b.luminance(v), 123.0);
  EXPECT_NEAR(b.from_rgb({1, 1, 1})[0], 1.0, 1e-15);
}

TEST(BandSetSettings, SelectsAndRejectsWithKey) {
  vst::SolverSettings s;
  EXPECT_EQ(BandSet::from_settings(s).mode(), BandSet::Mode::Rgb);
  s.bands = vst::BandMode::Spectral;
  s.spectral_bands = 8;
  EXPECT_EQ(BandSet::from_settings(s).size(), 8);
  s.spectral_bands = 0;
  try {
    BandSet::from_settings(s);
    FAIL();
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.category(), vst::ErrorCategory::CaseFile);
    EXPECT_EQ(e.where().key, "solver.spectral_bands");
  }
  // An unknown band set cannot reach here: the case reader refuses it (tests/core/case_test.cpp).
}

TEST(BandSpectrum, Arithmetic) {
  BandSpectrum a(3, 2.0), b(3, 0.5);
  b[2] = 4.0;
  BandSpectrum c = a * b + a * 3.0;
  EXPECT_DOUBLE_EQ(c[0], 2.0 * 0.5 + 6.0);
  EXPECT_DOUBLE_EQ(c[2], 2.0 * 4.0 + 6.0);
  EXPECT_EQ(c.size(), 3);
  EXPECT_THROW(BandSpectrum(kMaxBands + 1), vst::Error);
}
