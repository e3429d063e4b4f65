// IES LM-63 reader: shared assets with exact values, synthetic files of every type and
// symmetry, TILT, and refusal of broken files with file and line.
#include "solver/lights/ies_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.h"
#include "solver/lights/photometric_text.h"

using namespace vst::lights;

namespace {

const std::filesystem::path kAssets = std::filesystem::path(VST_SHARED_DIR) / "assets";
constexpr double kDeg = std::numbers::pi / 180.0;

// Luminaire-frame direction of type C angles (C from +x towards +y, gamma from nadir -z).
glm::dvec3 c_dir(double c, double gamma) {
  return {std::sin(gamma * kDeg) * std::cos(c * kDeg), std::sin(gamma * kDeg) * std::sin(c * kDeg), -std::cos(gamma * kDeg)};
}

std::string header(const std::string& tilt = "TILT=NONE") {
  return "IESNA:LM-63-2002\r\n[TEST] VST synthetic\r\n[MANUFAC] none\r\n" + tilt + "\r\n";
}

vst::Error parse_error(const std::string& text, const std::string& name = "bad.ies") {
  try {
    parse_ies(text, name);
  } catch (const vst::Error& e) { return e; }
  ADD_FAILURE() << "file accepted";
  return vst::Error(vst::ErrorCategory::Internal, "none");
}

std::string without_cr(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '\r'), s.end());
  return s;
}

}  // namespace

TEST(IesReader, DownlightAssetFluxAndIntensities) {
  PhotometricData d = read_ies(kAssets / "downlight_1000lm.ies");
  EXPECT_EQ(d.format, "IESNA:LM-63-2002");
  // Assets README: tabulated data with linear interpolation give 999.37 lm; the file says 1000 lm.
  EXPECT_NEAR(d.web.flux(), 999.37, 0.005);
  EXPECT_NEAR(d.rated_flux, 1000.0, 1e-12);
  EXPECT_LT(std::abs(d.web.flux() / d.rated_flux - 1.0), 0.005);
  // At table nodes I = (1000/pi) cos(gamma) (3 decimals in the file), in every C plane.
  for (double g : {0.0, 25.0, 60.0, 85.0})
    for (double c : {0.0, 77.0, 190.0})
      EXPECT_NEAR(d.web.intensity(c_dir(c, g)), 1000 / std::numbers::pi * std::cos(g * kDeg), 1e-3);
  // Between nodes: linear, e.g. gamma = 47.5 between 45 (225.079) and 50 (204.606) cd.
  EXPECT_NEAR(d.web.intensity(c_dir(10, 47.5)), 0.5 * (225.079 + 204.606), 1e-9);
  EXPECT_EQ(d.web.intensity(c_dir(0, 120)), 0.0);
}

TEST(IesReader, EmergencyAssetIsBilateral) {
  PhotometricData d = read_ies(kAssets / "emergency_200lm.ies");
  EXPECT_NEAR(d.web.flux(), 199.87, 0.005);
  EXPECT_LT(std::abs(d.web.flux() / d.rated_flux - 1.0), 0.005);
  // Nodes: I = (200/pi) cos(gamma)(1 + 0.6 cos C); the C180..C360 half mirrors C0..C180.
  for (double c : {0.0, 45.0, 90.0, 157.5, 180.0}) {
    double exact = 200 / std::numbers::pi * std::cos(30 * kDeg) * (1 + 0.6 * std::cos(c * kDeg));
    EXPECT_NEAR(d.web.intensity(c_dir(c, 30)), exact, 2e-3) << "C = " << c;
    EXPECT_NEAR(d.web.intensity(c_dir(360 - c, 30)), exact, 2e-3) << "C = " << 360 - c;
  }
  // Between planes 22.5 (95.580 at 15 deg) and 45 (87.582): C = 30 is a third of the way.
  EXPECT_NEAR(d.web.intensity(c_dir(30, 15)), 95.580 + (87.582 - 95.580) / 3.0, 1e-9);
}

TEST(IesReader, LineEndsDoNotMatter) {
  const std::string crlf = read_text_file(kAssets / "emergency_200lm.ies");
  ASSERT_NE(crlf.find("\r\n"), std::string::npos);
  PhotometricData a = parse_ies(crlf, "a.ies"), b = parse_ies(without_cr(crlf), "b.ies");
  EXPECT_EQ(a.web.flux(), b.web.flux());
  for (double g = 0; g <= 180; g += 13)
    for (double c = 0; c < 360; c += 17) EXPECT_EQ(a.web.intensity(c_dir(c, g)), b.web.intensity(c_dir(c, g)));
}

TEST(IesReader, TypeCQuadrantSymmetry) {
  std::string f = header() + "1 -1 1 3 3 1 2 0 0 0\r\n1 1 0\r\n0 45 90\r\n0 45 90\r\n100 80 0\r\n100 60 0\r\n100 40 0\r\n";
  PhotometricData d = parse_ies(f, "quadrant.ies");
  EXPECT_LT(d.rated_flux, 0);  // lumens = -1: absolute photometry
  // Hand values: C folds into 0..90 (C -> 180 - C -> 360 - C), linear in C and gamma.
  EXPECT_NEAR(d.web.intensity(c_dir(135, 45)), 60.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(c_dir(200, 45)), 80 + (20.0 / 45) * (60 - 80), 1e-12);  // = I(20)
  EXPECT_NEAR(d.web.intensity(c_dir(300, 45)), 60 + (15.0 / 45) * (40 - 60), 1e-12);  // = I(60)
  EXPECT_NEAR(d.web.intensity(c_dir(0, 22.5)), 90.0, 1e-12);
}

TEST(IesReader, TypeCBilateralAboutC90C270) {
  std::string f = header() + "1 -1 1 3 3 1 2 0 0 0\r\n1 1 0\r\n0 45 90\r\n90 180 270\r\n50 40 0\r\n50 20 0\r\n50 30 0\r\n";
  PhotometricData d = parse_ies(f, "c90.ies");
  // I(C) = I(180 - C).
  EXPECT_NEAR(d.web.intensity(c_dir(0, 45)), 20.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(c_dir(45, 45)), 30.0, 1e-12);   // = I(135), between 40 and 20
  EXPECT_NEAR(d.web.intensity(c_dir(315, 45)), 25.0, 1e-12);  // = I(225), between 20 and 30
}

TEST(IesReader, TypeCNoSymmetryWithAndWithoutC360) {
  std::string body = "1 1 0\r\n0 45 90\r\n";
  std::string f360 = header() + "1 -1 1 3 5 1 2 0 0 0\r\n" + body +
      "0 90 180 270 360\r\n100 80 0\r\n100 60 0\r\n100 40 0\r\n100 20 0\r\n100 80 0\r\n";
  std::string f270 =
      header() + "1 -1 1 3 4 1 2 0 0 0\r\n" + body + "0 90 180 270\r\n100 80 0\r\n100 60 0\r\n100 40 0\r\n100 20 0\r\n";
  for (const std::string& f : {f360, f270}) {
    PhotometricData d = parse_ies(f, "full.ies");
    EXPECT_NEAR(d.web.intensity(c_dir(315, 45)), 50.0, 1e-12);  // between C270 (20) and C360 = C0 (80)
    EXPECT_NEAR(d.web.intensity(c_dir(135, 45)), 50.0, 1e-12);
    EXPECT_NEAR(d.web.intensity(c_dir(45, 45)), 70.0, 1e-12);
  }
}

TEST(IesReader, TypeBHandValues) {
  // Vertical angles V -90, 0, 90 (planes about the width axis y); horizontal H 0, 30, 60,
  // laterally symmetric (H < 0 mirrors). Candela per H over V: H0 10 100 20, H30 5 50 10, H60 1 10 2.
  std::string f = header() + "1 -1 1 3 3 2 2 0 0 0\r\n1 1 0\r\n-90 0 90\r\n0 30 60\r\n10 100 20\r\n5 50 10\r\n1 10 2\r\n";
  PhotometricData d = parse_ies(f, "typeB.ies");
  EXPECT_EQ(d.web.system(), PhotometricSystem::B);
  auto dir = [](double v, double h) {  // d = cos H (cos V (-z) + sin V x) + sin H y
    return glm::dvec3(std::cos(h * kDeg) * std::sin(v * kDeg), std::sin(h * kDeg), -std::cos(h * kDeg) * std::cos(v * kDeg));
  };
  EXPECT_NEAR(d.web.intensity({0, 0, -1}), 100.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(dir(45, 0)), 60.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(dir(0, 30)), 50.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(dir(0, -30)), 50.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(dir(-45, 15)), 0.5 * (0.5 * (10 + 100) + 0.5 * (5 + 50)), 1e-12);
  EXPECT_EQ(d.web.intensity(dir(0, 75)), 0.0);  // beyond the last horizontal angle
}

TEST(IesReader, TypeAHandValues) {
  // Same table as type A: the polar axis is now the length axis x, V turns towards +y.
  std::string f = header() + "1 -1 1 3 3 3 2 0 0 0\r\n1 1 0\r\n-90 0 90\r\n0 30 60\r\n10 100 20\r\n5 50 10\r\n1 10 2\r\n";
  PhotometricData d = parse_ies(f, "typeA.ies");
  EXPECT_EQ(d.web.system(), PhotometricSystem::A);
  auto dir = [](double v, double h) {  // d = cos H (cos V (-z) + sin V y) + sin H x
    return glm::dvec3(std::sin(h * kDeg), std::cos(h * kDeg) * std::sin(v * kDeg), -std::cos(h * kDeg) * std::cos(v * kDeg));
  };
  EXPECT_NEAR(d.web.intensity(dir(45, 0)), 60.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(dir(0, 30)), 50.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(dir(-90, 0)), 10.0, 1e-12);
  // Vertical angles 0..90 mirror to negative V as well.
  std::string half = header() + "1 -1 1 2 2 3 2 0 0 0\r\n1 1 0\r\n0 90\r\n0 60\r\n100 20\r\n10 2\r\n";
  PhotometricData h = parse_ies(half, "typeA_half.ies");
  EXPECT_NEAR(h.web.intensity(dir(-45, 0)), 60.0, 1e-12);
  EXPECT_NEAR(h.web.intensity(dir(45, -30)), 0.5 * (0.5 * (100 + 20) + 0.5 * (10 + 2)), 1e-12);
}

TEST(IesReader, TiltIncludeAndTiltFile) {
  std::string data = "1 1000 1 2 1 1 2 0 0 0\r\n1 1 0\r\n0 90\r\n0\r\n100 0\r\n";
  PhotometricData inc = parse_ies(header("TILT=INCLUDE") + "1\r\n3\r\n0 45 90\r\n1.0 0.8 0.5\r\n" + data, "tilt.ies");
  ASSERT_TRUE(inc.tilt.has_value());
  EXPECT_EQ(inc.tilt->lamp_geometry, 1);
  EXPECT_NEAR(inc.tilt->factor(30), 1.0 - (30.0 / 45) * 0.2, 1e-12);
  EXPECT_NEAR(inc.tilt->factor(60), 0.8 - (15.0 / 45) * 0.3, 1e-12);
  EXPECT_EQ(inc.tilt->factor(120), 0.5);
  auto dir = std::filesystem::temp_directory_path() / "vst_tilt_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream t(dir / "lamp.tlt");
    t << "2\n3\n0 45 90\n1.0 0.8 0.5\n";
    std::ofstream l(dir / "lum.ies");
    l << header("TILT=lamp.tlt") << data;
  }
  PhotometricData file = read_ies(dir / "lum.ies");
  ASSERT_TRUE(file.tilt.has_value());
  EXPECT_EQ(file.tilt->lamp_geometry, 2);
  EXPECT_EQ(file.tilt->factors, inc.tilt->factors);
  std::filesystem::remove_all(dir);
}

TEST(IesReader, LM63_1995BallastLampFactorScales) {
  // 1995: the second ballast value is the ballast-lamp photometric factor and scales candela.
  std::string f =
      "IESNA:LM-63-1995\r\n[TEST] x\r\nTILT=NONE\r\n1 500 2 2 1 1 2 0 0 0\r\n0.9 0.5 10\r\n0 90\r\n0\r\n10 0\r\n";
  PhotometricData d = parse_ies(f, "old.ies");
  EXPECT_NEAR(d.web.intensity({0, 0, -1}), 10 * 2 * 0.9 * 0.5, 1e-12);
  EXPECT_NEAR(d.rated_flux, 500 * 2 * 0.9 * 0.5, 1e-12);
}

TEST(IesReader, RefusesBrokenFilesWithFileAndLine) {
  const std::string good = without_cr(read_text_file(kAssets / "downlight_1000lm.ies"));
  auto lines = split_lines(good);
  auto join = [](const std::vector<TextLine>& ls, std::size_t skip) {
    std::string s;
    for (std::size_t i = 0; i < ls.size(); ++i)
      if (i != skip) s += ls[i].text + "\n";
    return s;
  };
  // Missing TILT (line 8 removed): the next line is data, where TILT= was required.
  vst::Error e = parse_error(join(lines, 7), "no_tilt.ies");
  EXPECT_EQ(e.category(), vst::ErrorCategory::InputFile);
  EXPECT_EQ(e.where().file, "no_tilt.ies");
  EXPECT_EQ(e.where().line, 8);
  EXPECT_NE(std::string(e.what()).find("TILT"), std::string::npos);
  // Truncated: the last candela line removed; reported at the last line there is.
  e = parse_error(join(lines, lines.size() - 1), "short.ies");
  EXPECT_EQ(e.where().line, static_cast<int>(lines.size()) - 1);
  EXPECT_NE(std::string(e.message()).find("truncated"), std::string::npos);
  // Wrong counts: 36 vertical angles announced for 37 given.
  std::string wrong = good;
  wrong.replace(wrong.find("1 1000 1.0 37 1"), 15, "1 1000 1.0 36 1");
  e = parse_error(wrong, "counts.ies");
  EXPECT_GT(e.where().line, 9);
  // Two horizontal angles announced: the table then needs 74 values and the file ends early.
  std::string two = good;
  two.replace(two.find("1 1000 1.0 37 1"), 15, "1 1000 1.0 37 2");
  e = parse_error(two, "two.ies");
  EXPECT_EQ(e.where().line, 19);
  EXPECT_NE(std::string(e.message()).find("truncated"), std::string::npos);
  // Vertical angles that do not increase (a count too large pulls a candela value in).
  std::string order = good;
  order.replace(order.find("150 155 160"), 11, "150 145 160");
  e = parse_error(order, "order.ies");
  EXPECT_EQ(e.where().line, 14);
  // Data left over after the table.
  e = parse_error(good + "5 5\n", "extra.ies");
  EXPECT_EQ(e.where().line, static_cast<int>(lines.size()) + 1);
  EXPECT_NE(std::string(e.message()).find("wrong counts"), std::string::npos);
  // Not a number.
  std::string nan = good;
  nan.replace(nan.find("318.31"), 6, "318,xx");
  e = parse_error(nan, "nan.ies");
  EXPECT_EQ(e.where().line, 16);
  // Horizontal angles 0..120 fit no lateral symmetry.
  std::string f = header() + "1 -1 1 2 2 1 2 0 0 0\r\n1 1 0\r\n0 90\r\n0 120\r\n1 0\r\n1 0\r\n";
  e = parse_error(f, "sym.ies");
  EXPECT_EQ(e.where().line, 8);
  // Unknown photometric type.
  e = parse_error(header() + "1 -1 1 2 1 4 2 0 0 0\r\n1 1 0\r\n0 90\r\n0\r\n1 0\r\n", "type.ies");
  EXPECT_EQ(e.where().line, 5);
}
