// EULUMDAT reader: the shared downlight against its IES twin, synthetic files for every
// symmetry code, refusal of broken files with file and line.
#include "solver/lights/eulumdat_reader.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "solver/lights/ies_reader.h"
#include "solver/lights/photometric_text.h"

using namespace vst::lights;

namespace {

const std::filesystem::path kAssets = std::filesystem::path(VST_SHARED_DIR) / "assets";
constexpr double kDeg = std::numbers::pi / 180.0;

glm::dvec3 c_dir(double c, double gamma) {
  return {std::sin(gamma * kDeg) * std::cos(c * kDeg), std::sin(gamma * kDeg) * std::sin(c * kDeg), -std::cos(gamma * kDeg)};
}

// A complete EULUMDAT text (CR+LF), one field per line as the format has it.
std::string ldt(int isym, int mc, double dc, const std::vector<double>& gammas,
                const std::vector<std::vector<double>>& planes, double lamp_flux = 2000, double lorl = 80,
                const std::string& eol = "\r\n") {
  std::ostringstream s;
  auto line = [&](const auto& v) { s << v << eol; };
  line("VST synthetic");
  line(1);
  line(isym);
  line(mc);
  line(dc);
  line(gammas.size());
  line(gammas.size() > 1 ? gammas[1] - gammas[0] : 0);
  for (const char* t : {"report", "name", "number", "file.ldt", "date"}) line(t);
  for (int i = 0; i < 9; ++i) line(100);  // dimensions
  line(100);                              // DFF
  line(lorl);
  line(1.0);  // conversion factor
  line(0);    // tilt
  line(1);    // lamp sets
  line(1);
  line("LED");
  line(lamp_flux);
  line("3000");
  line("1B");
  line(20);
  for (int i = 0; i < 10; ++i) line(0.5);  // direct ratios
  for (int i = 0; i < mc; ++i) line(i * dc);
  for (double g : gammas) line(g);
  for (const auto& p : planes)
    for (double v : p) line(v);
  return s.str();
}

const std::vector<double> kGammas = {0, 45, 90};

vst::Error parse_error(const std::string& text) {
  try {
    parse_eulumdat(text, "bad.ldt");
  } catch (const vst::Error& e) { return e; }
  ADD_FAILURE() << "file accepted";
  return vst::Error(vst::ErrorCategory::Internal, "none");
}

}  // namespace

TEST(EulumdatReader, DownlightAgreesWithItsIesTwinEverywhere) {
  PhotometricData l = read_eulumdat(kAssets / "downlight_1000lm.ldt");
  PhotometricData i = read_ies(kAssets / "downlight_1000lm.ies");
  EXPECT_NEAR(l.web.flux(), 999.37, 0.005);
  EXPECT_NEAR(l.rated_flux, 1000.0, 1e-12);  // lamp flux 1000 lm x LORL 100 %
  for (double g = 0; g <= 180; g += 2.5)
    for (double c = 0; c < 360; c += 7.5) EXPECT_NEAR(l.web.intensity(c_dir(c, g)), i.web.intensity(c_dir(c, g)), 1e-9);
}

TEST(EulumdatReader, Isym0NoSymmetry) {
  PhotometricData d =
      parse_eulumdat(ldt(0, 4, 90, kGammas, {{100, 80, 0}, {100, 60, 0}, {100, 40, 0}, {100, 20, 0}}), "s0.ldt");
  // cd/klm x 2000 lm / 1000: hand values between planes, wrapping from C270 to C360 = C0.
  EXPECT_NEAR(d.web.intensity(c_dir(45, 45)), 2 * 70.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(c_dir(135, 45)), 2 * 50.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(c_dir(315, 45)), 2 * 50.0, 1e-12);
  EXPECT_NEAR(d.rated_flux, 2000 * 0.8, 1e-12);
}

TEST(EulumdatReader, Isym1Rotational) {
  PhotometricData d = parse_eulumdat(ldt(1, 24, 15, kGammas, {{100, 50, 0}}), "s1.ldt");
  for (double c : {0.0, 100.0, 250.0}) EXPECT_NEAR(d.web.intensity(c_dir(c, 22.5)), 2 * 75.0, 1e-12);
}

TEST(EulumdatReader, Isym2AboutC0C180) {
  PhotometricData d = parse_eulumdat(ldt(2, 4, 90, kGammas, {{100, 80, 0}, {100, 60, 0}, {100, 40, 0}}), "s2.ldt");
  EXPECT_NEAR(d.web.intensity(c_dir(270, 45)), 2 * 60.0, 1e-12);  // = I(90)
  EXPECT_NEAR(d.web.intensity(c_dir(225, 45)), 2 * 50.0, 1e-12);  // = I(135)
}

TEST(EulumdatReader, Isym3AboutC90C270StoredFromC270) {
  // Stored planes C270, C0, C90 (Mc1 = 3 Mc/4 + 1): I(C) = I(180 - C).
  PhotometricData d = parse_eulumdat(ldt(3, 4, 90, kGammas, {{100, 20, 0}, {100, 80, 0}, {100, 60, 0}}), "s3.ldt");
  EXPECT_NEAR(d.web.intensity(c_dir(180, 45)), 2 * 80.0, 1e-12);  // = I(0)
  EXPECT_NEAR(d.web.intensity(c_dir(135, 45)), 2 * 70.0, 1e-12);  // = I(45)
  EXPECT_NEAR(d.web.intensity(c_dir(225, 45)), 2 * 50.0, 1e-12);  // = I(315)
  EXPECT_NEAR(d.web.intensity(c_dir(270, 45)), 2 * 20.0, 1e-12);
}

TEST(EulumdatReader, Isym4BothPlanes) {
  PhotometricData d = parse_eulumdat(ldt(4, 8, 45, kGammas, {{100, 80, 0}, {100, 70, 0}, {100, 60, 0}}), "s4.ldt");
  EXPECT_NEAR(d.web.intensity(c_dir(135, 45)), 2 * 70.0, 1e-12);
  EXPECT_NEAR(d.web.intensity(c_dir(200, 45)), 2 * (80 + (20.0 / 45) * (70 - 80)), 1e-12);  // = I(20)
  EXPECT_NEAR(d.web.intensity(c_dir(300, 45)), 2 * (70 + (15.0 / 45) * (60 - 70)), 1e-12);  // = I(60)
}

TEST(EulumdatReader, AcceptsLfAndDecimalComma) {
  std::string text = ldt(1, 1, 0, kGammas, {{100, 50, 0}}, 2000, 80, "\n");
  text.replace(text.rfind("\n50\n"), 4, "\n50,5\n");
  PhotometricData d = parse_eulumdat(text, "comma.ldt");
  EXPECT_NEAR(d.web.intensity(c_dir(0, 45)), 2 * 50.5, 1e-12);
}

TEST(EulumdatReader, RefusesBrokenFilesWithFileAndLine) {
  std::string good = ldt(2, 4, 90, kGammas, {{100, 80, 0}, {100, 60, 0}, {100, 40, 0}});
  const int n_lines = static_cast<int>(split_lines(good).size());
  // Truncated: last intensity missing.
  std::string truncated = good.substr(0, good.rfind("0\r\n"));
  truncated = truncated.substr(0, truncated.rfind("\r\n") + 2);
  vst::Error e = parse_error(truncated);
  EXPECT_EQ(e.category(), vst::ErrorCategory::InputFile);
  EXPECT_EQ(e.where().file, "bad.ldt");
  EXPECT_EQ(e.where().line, n_lines - 1);
  EXPECT_NE(std::string(e.message()).find("truncated"), std::string::npos);
  // A value too many.
  e = parse_error(good + "7\r\n");
  EXPECT_EQ(e.where().line, n_lines + 1);
  EXPECT_NE(std::string(e.message()).find("wrong counts"), std::string::npos);
  // Symmetry code out of range (line 3) and Mc that Isym 3 cannot split (line 4).
  std::string bad_sym = good;
  bad_sym.replace(bad_sym.find("\r\n2\r\n4\r\n"), 8, "\r\n5\r\n4\r\n");
  EXPECT_EQ(parse_error(bad_sym).where().line, 3);
  EXPECT_EQ(parse_error(ldt(3, 6, 60, kGammas, {{1, 1, 0}, {1, 1, 0}, {1, 1, 0}, {1, 1, 0}})).where().line, 4);
  // A header that ends early.
  EXPECT_NE(std::string(parse_error("VST\r\n1\r\n2\r\n").message()).find("truncated"), std::string::npos);
  // Not a number in the lamp flux.
  std::string nan = good;
  nan.replace(nan.find("2000"), 4, "lots");
  EXPECT_EQ(parse_error(nan).where().line, 29);
}
