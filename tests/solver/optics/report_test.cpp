// The `vst optics` report.
#include "solver/optics/report.h"

#include <sstream>

#include <gtest/gtest.h>

#include "solver/optics/soot_optics.h"

using namespace vst::optics;

namespace {

// Numbers on the report line that starts with `label`.
std::vector<double> row(const std::string& report, const std::string& label) {
  std::istringstream in(report);
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string first;
    s >> first;
    if (first != label) continue;
    std::vector<double> v;
    for (double x; s >> x;) v.push_back(x);
    if (!v.empty()) return v;
  }
  return {};
}

}  // namespace

TEST(OpticsReport, TableMatchesSootOptics) {
  vst::MediumSettings m;
  m.optics.model = vst::SootOpticsSettings::Model::Rdg;
  vst::SolverSettings s;
  std::string report = optics_report(m, s);
  SootOptics o(m, BandSet::rgb());
  const char* names[3] = {"R", "G", "B"};
  for (int i = 0; i < 3; ++i) {
    std::vector<double> v = row(report, names[i]);
    ASSERT_EQ(v.size(), 6u) << report;
    EXPECT_NEAR(v[0], BandSet::rgb()[i].wavelength * 1e9, 0.05);
    EXPECT_NEAR(v[1], o.band(i).bulk.mass_extinction, 0.05);
    EXPECT_NEAR(v[2], o.band(i).bulk.mass_absorption, 0.05);
    EXPECT_NEAR(v[3], o.band(i).bulk.mass_scattering, 0.05);
    EXPECT_NEAR(v[4], o.band(i).bulk.albedo, 5e-5);
    EXPECT_NEAR(v[5], o.band(i).bulk.g, 5e-5);
  }
  EXPECT_NE(report.find("RDG-FA"), std::string::npos);
  EXPECT_NE(report.find("FDS default K_m = 8700"), std::string::npos);
}

TEST(OpticsReport, HomogeneousMediumGivesExtinctionAndVisibility) {
  vst::MediumSettings m;
  m.type = vst::MediumSettings::Type::Homogeneous;
  m.value = 2e-4;  // kg/m^3
  vst::SolverSettings s;
  s.bands = vst::BandMode::Grey;
  std::string report = optics_report(m, s);
  // The medium table follows its "kappa[1/m]" header: kappa, sigma_s, K, S_emitting, S_reflecting.
  std::istringstream in(report);
  int found = 0;
  bool medium = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("kappa[1/m]") != std::string::npos) medium = true;
    if (!medium || line.rfind("grey", 0) != 0) continue;
    ++found;
    std::istringstream ls(line.substr(4));
    double kappa = 0, sigma = 0, k = 0, s8 = 0, s3 = 0;
    ls >> kappa >> sigma >> k >> s8 >> s3;
    EXPECT_NEAR(k, 8700 * 2e-4, 1e-6);
    EXPECT_NEAR(kappa, 0.7 * 1.74, 1e-6);
    EXPECT_NEAR(sigma, 0.3 * 1.74, 1e-6);
    EXPECT_NEAR(s8, 8 / 1.74, 1e-3);  // Jin: S = 8/K for light-emitting signs
    EXPECT_NEAR(s3, 3 / 1.74, 1e-3);  // and 3/K for light-reflecting ones
  }
  EXPECT_EQ(found, 1) << report;
}
