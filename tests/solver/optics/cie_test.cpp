// CIE 1931 table and Rec.709 colorimetry.
#include "solver/optics/cie.h"

#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"

using namespace vst::optics;

namespace {
constexpr double nm = 1e-9;
}

TEST(Cie1931, TableInvariants) {
  const CieObserver& cie = CieObserver::cie1931();
  EXPECT_DOUBLE_EQ(cie.min_wavelength(), 380 * nm);
  EXPECT_DOUBLE_EQ(cie.max_wavelength(), 780 * nm);
  // V(555 nm) = 1 defines the photopic curve's peak; the table is zero outside 380..780 nm.
  EXPECT_DOUBLE_EQ(cie.V(555 * nm), 1.0);
  EXPECT_EQ(cie.V(300 * nm), 0.0);
  EXPECT_NEAR(cie.V(557.5 * nm), 0.5 * (1.0 + 0.995), 1e-12);  // linear interpolation
  // The CMFs are normalised so that the equal-energy spectrum has X = Y = Z: the 5 nm sums of
  // the published table are 21.371524, 21.371327, 21.371540 (the CIE 1931 2-degree observer at 5 nm, ISO/CIE 11664-1).
  glm::dvec3 total = cie.integrate(380 * nm, 780 * nm) / (5 * nm);
  // integrate() is the trapezoid, which differs from the plain sum by half the end values.
  glm::dvec3 ends = 0.5 * (cie.xyz_bar(380 * nm) + cie.xyz_bar(780 * nm));
  EXPECT_NEAR(total.x + ends.x, 21.371524, 1e-6);
  EXPECT_NEAR(total.y + ends.y, 21.371327, 1e-6);
  EXPECT_NEAR(total.z + ends.z, 21.371540, 1e-6);
  // ∫ V dλ = 106.857 nm (the photopic equivalent width, e.g. Wyszecki & Stiles).
  EXPECT_NEAR(cie.integrate(380 * nm, 780 * nm).y / nm, 106.857, 0.002);
  // Equal-energy white E has chromaticity (1/3, 1/3) (to the table's 4e-5 truncation at 380/780 nm).
  glm::dvec3 e = cie.integrate(380 * nm, 780 * nm);
  EXPECT_NEAR(e.x / (e.x + e.y + e.z), 1.0 / 3.0, 4e-5);
  EXPECT_NEAR(e.y / (e.x + e.y + e.z), 1.0 / 3.0, 4e-5);
}

TEST(Cie1931, IntegralsAreAdditiveAndWeightedMomentIsExact) {
  const CieObserver& cie = CieObserver::cie1931();
  glm::dvec3 whole = cie.integrate(400 * nm, 700 * nm);
  glm::dvec3 parts = cie.integrate(400 * nm, 512.3 * nm) + cie.integrate(512.3 * nm, 700 * nm);
  EXPECT_NEAR(whole.y, parts.y, 1e-20);
  // Between two table nodes the weighted integral of the linear interpolant is known in closed form.
  double a = 550 * nm, b = 555 * nm, va = cie.V(a), vb = cie.V(b), h = b - a;
  double exact = h * (va * (2 * a + b) + vb * (a + 2 * b)) / 6.0;
  EXPECT_NEAR(cie.integrate_weighted(a, b).y, exact, 1e-28);
}

TEST(Rec709, MatrixReproducesPublishedLumaAndD65) {
  glm::dmat3 m = rec709_to_xyz();
  // Y row: 0.2126, 0.7152, 0.0722 (ITU-R BT.709-6 luminance equation, 4 digits).
  EXPECT_NEAR(m[0].y, 0.2126, 1e-4);
  EXPECT_NEAR(m[1].y, 0.7152, 1e-4);
  EXPECT_NEAR(m[2].y, 0.0722, 1e-4);
  // White (1,1,1) -> the BT.709 white point x, y = 0.3127, 0.3290: XYZ = (x/y, 1, (1-x-y)/y)
  // = (0.950456, 1, 1.089058).
  glm::dvec3 w = m * glm::dvec3(1.0);
  EXPECT_NEAR(w.x, 0.950456, 1e-6);
  EXPECT_NEAR(w.y, 1.0, 1e-12);
  EXPECT_NEAR(w.z, 1.089058, 1e-6);
  glm::dmat3 round_trip = xyz_to_rec709() * m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(round_trip[c][r], c == r ? 1.0 : 0.0, 1e-12);
}

TEST(Rec709, DominantWavelengthsOfPrimaries) {
  const CieObserver& cie = CieObserver::cie1931();
  // Dominant wavelengths of the Rec.709 primaries against D65, computed by hand from the 5 nm
  // table (ray-locus intersection, locus linear in xy between nodes; an independent script):
  // 611.374, 549.136, 464.204 nm - the usual "611 / 549 / 464 nm" of the sRGB primaries.
  const double expected[3] = {611.374, 549.136, 464.204};
  for (int c = 0; c < 3; ++c) {
    auto lambda = cie.dominant_wavelength(rec709_primary(c), d65_white());
    ASSERT_TRUE(lambda.has_value());
    EXPECT_NEAR(*lambda / nm, expected[c], 0.002) << "primary " << c;
    // Geometric definition: white, primary and the locus point are collinear, primary in between.
    glm::dvec2 w = d65_white(), p = rec709_primary(c), l = cie.locus(*lambda);
    glm::dvec2 d1 = p - w, d2 = l - w;
    EXPECT_NEAR(d1.x * d2.y - d1.y * d2.x, 0.0, 1e-4);
    EXPECT_GT(glm::length(d2), glm::length(d1));
  }
  // Purples have no dominant wavelength.
  EXPECT_FALSE(cie.dominant_wavelength({0.35, 0.15}, d65_white()).has_value());
}

TEST(Srgb, TransferFunction) {
  // IEC 61966-2-1 values: 0.5 -> 0.214041, 140/255 -> 0.262251, the break at 0.04045.
  EXPECT_NEAR(srgb_to_linear(0.5), 0.214041, 1e-6);
  EXPECT_NEAR(srgb_to_linear(140.0 / 255.0), 0.262251, 1e-6);
  EXPECT_NEAR(srgb_to_linear(0.04045), 0.04045 / 12.92, 1e-12);
  EXPECT_NEAR(srgb_to_linear(0.04046), 0.04045 / 12.92, 1e-6);  // continuous
  EXPECT_DOUBLE_EQ(srgb_to_linear(1.0), 1.0);
  for (double c : {0.0, 0.001, 0.02, 0.3, 0.77, 1.0}) EXPECT_NEAR(linear_to_srgb(srgb_to_linear(c)), c, 1e-12);
}

TEST(Cie1931, MalformedTableNamesFileAndLine) {
  auto path = std::filesystem::temp_directory_path() / "vst_cie_bad.csv";
  {
    std::ofstream f(path);
    f << "# header\n380,0.1,0.2,0.3\n385,0.1,0.2\n";
  }
  try {
    CieObserver::from_file(path);
    FAIL() << "malformed table accepted";
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.category(), vst::ErrorCategory::InputFile);
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().file, path.string());
  }
  {
    std::ofstream f(path);
    f << "380,0.1,0.2,0.3\n385,0.1,0.2,0.3\n395,0.1,0.2,0.3\n";
  }
  try {
    CieObserver::from_file(path);
    FAIL() << "unequal spacing accepted";
  } catch (const vst::Error& e) { EXPECT_EQ(e.where().line, 3); }
  std::filesystem::remove(path);
}
