// The emergency-lighting study through the projection stage (issue 18): a case with a route
// and an area gets lighting/points_f<NNNN>.csv per frame, lighting/rules.csv and a "lighting"
// record in metrics.json; without a solution the total is NaN and a note says so; emergency
// mode counts only the emergency luminaires' direct light and, with mains lights in the case,
// leaves the indirect part out instead of taking it from a solution solved with them on.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "projection/json.h"
#include "projection/projection_stage.h"
#include "tests/projection/scene_fixture.h"
#include "tests/projection/test_files.h"

namespace vst::projection {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) { return testing::fresh_dir("vst_lighting_test", name); }

std::string read(const fs::path& p) { return testing::read_text(p); }

// Rows of a CSV after its '#' comments and header: fields by column name.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& text) {
  std::vector<std::map<std::string, std::string>> rows;
  std::istringstream in(text);
  std::vector<std::string> header;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    if (line.back() == ',') f.push_back("");
    if (header.empty()) {
      header = f;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

const glm::dvec3 kMains(2, 1, 2.9), kBattery(1, 1, 2.9);

// A 4 x 2 x 3 m black room, 50 cd mains and 8 cd emergency point lights, a route along
// y = 1 and an open area.
testing::BoxScene room() {
  testing::BoxSceneOptions o;
  o.cells = {8, 4, 6};
  o.size = {4, 2, 3};
  testing::BoxScene s = testing::make_box_scene(o);
  Light mains;
  mains.name = "mains";
  mains.position = kMains;
  mains.intensity = 50;
  Light battery = mains;
  battery.name = "battery";
  battery.position = kBattery;
  battery.intensity = 8;
  battery.emergency = true;
  s.c.lights = {mains, battery};
  Route r;
  r.name = "corridor";
  r.exit = "east";
  r.points = {{0.5, 1, 0}, {3.5, 1, 0}};
  r.width = 1;
  s.c.routes.push_back(r);
  Area a;
  a.name = "hall";
  a.lo = {0, 0, 0};
  a.hi = {4, 2, 0};
  s.c.areas.push_back(a);
  return s;
}

double floor_lux(const glm::dvec3& lamp, double I, const glm::dvec3& x) {
  const glm::dvec3 d = lamp - x;
  const double r = glm::length(d);
  return I * d.z / (r * r * r);
}

TEST(LightingStudy, StageWritesPointsRulesAndMetrics) {
  testing::BoxScene s = room();
  const fs::path out = fresh_dir("all");
  const ProjectionReport rep = run_projection_stage(s.c, s.file, nullptr, out, nullptr);
  ASSERT_TRUE(fs::exists(out / "lighting/points_f0000.csv"));
  ASSERT_TRUE(fs::exists(out / "lighting/rules.csv"));
  bool noted = false;
  for (const std::string& n : rep.notes) noted = noted || n.find("E_total is not available") != std::string::npos;
  EXPECT_TRUE(noted);
  const auto points = csv_rows(read(out / "lighting/points_f0000.csv"));
  // Route: 6 intervals x 3 lines = 21 points; area: core 3 x 1 m at 0.5 m = 6 x 2.
  ASSERT_EQ(points.size(), 21u + 12u);
  for (const auto& p : points) {
    const glm::dvec3 x(std::stod(p.at("x")), std::stod(p.at("y")), std::stod(p.at("z")));
    const double e = floor_lux(kMains, 50, x) + floor_lux(kBattery, 8, x);
    EXPECT_NEAR(std::stod(p.at("E_direct_lux")), e, 1e-7 * e);
    EXPECT_EQ(p.at("E_total_lux"), "nan");
  }
  const auto rules = csv_rows(read(out / "lighting/rules.csv"));
  // Route: (segment 0 and whole route) x 6 rules; area: 5 rules; direct light only.
  ASSERT_EQ(rules.size(), 2u * 6u + 5u);
  for (const auto& r : rules) EXPECT_EQ(r.at("light"), "direct");
  const Json m = parse_json(read(out / "metrics.json"), "metrics.json");
  const Json* l = m.find("lighting");
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(*l->find("mode")->text(), "all");
  EXPECT_EQ(l->find("rules")->items()->size(), rules.size());
  EXPECT_EQ(l->find("lights_on")->items()->size(), 2u);
  EXPECT_EQ(*l->find("rules_csv")->text(), "lighting/rules.csv");
}

TEST(LightingStudy, EmergencyModeCountsTheEmergencyLuminairesOnly) {
  testing::BoxScene s = room();
  s.c.rules.mode = RuleSettings::Mode::Emergency;
  // A solution exists (zero-filled), but solved with the mains light on: no total from it.
  const solver::Solution sol(3, s.file.mesh.patches.size(), s.file.mesh.num_tets(), 0, {0.0}, "zone");
  const fs::path out = fresh_dir("emergency");
  const ProjectionReport rep = run_projection_stage(s.c, s.file, &sol, out, nullptr);
  bool noted = false;
  for (const std::string& n : rep.notes) noted = noted || n.find("mains lights off") != std::string::npos;
  EXPECT_TRUE(noted);
  for (const auto& p : csv_rows(read(out / "lighting/points_f0000.csv"))) {
    const glm::dvec3 x(std::stod(p.at("x")), std::stod(p.at("y")), std::stod(p.at("z")));
    const double e = floor_lux(kBattery, 8, x);
    EXPECT_NEAR(std::stod(p.at("E_direct_lux")), e, 1e-7 * e);
    EXPECT_EQ(p.at("E_total_lux"), "nan");
  }
  // Under the 8 cd battery light at 2.9 m the route's far end x = 3.5 gets
  // 8 x 2.9 / (2.5^2 + 2.9^2)^1.5 = 0.4132 lx < 1 lx: the centre line fails, margin 0.413.
  for (const auto& r : csv_rows(read(out / "lighting/rules.csv")))
    if (r.at("rule") == "centre_line_min" && r.at("segment") == "-1") {
      EXPECT_NEAR(std::stod(r.at("value")), 8 * 2.9 / std::pow(2.5 * 2.5 + 2.9 * 2.9, 1.5), 1e-5);
      EXPECT_EQ(r.at("pass"), "fail");
      EXPECT_EQ(r.at("first_fail_time_s"), "0");
    }
}

TEST(LightingStudy, WithASolutionTheTotalSitsBesideTheDirect) {
  testing::BoxScene s = room();
  // Grey walls reflecting 4 lx of collided light everywhere (hand-made solution): E_indirect
  // = rho E_c = 2 lx plus the directly lit walls' rho/pi E_direct, so total > direct + 2.
  s.c.materials[0].reflectance = Rgb(0.5);
  solver::Solution sol(3, s.file.mesh.patches.size(), s.file.mesh.num_tets(), 0, {0.0}, "zone");
  for (double& L : sol.frames[0].patch_radiance) L = 0.5 * 4 / std::numbers::pi;
  const fs::path out = fresh_dir("total");
  run_projection_stage(s.c, s.file, &sol, out, nullptr);
  for (const auto& p : csv_rows(read(out / "lighting/points_f0000.csv"))) {
    const double d = std::stod(p.at("E_direct_lux")), t = std::stod(p.at("E_total_lux"));
    EXPECT_GT(t, d + 2.0);
  }
  const auto rules = csv_rows(read(out / "lighting/rules.csv"));
  ASSERT_EQ(rules.size(), 2u * (2u * 6u + 5u));  // each rule on direct and on total light
  for (const auto& r : rules) {
    const bool en = r.at("set") == "EN1838";
    EXPECT_EQ(r.at("of_record"), (en ? r.at("light") == "direct" : r.at("light") == "total") ? "true" : "false");
  }
}

// Emergency mode in a case whose only [[light]] is an emergency luminaire: the solution was
// solved with exactly the lights the mode keeps on, so the total is given.
TEST(LightingStudy, EmergencyModeWithOnlyEmergencyLightsHasATotal) {
  testing::BoxScene s = room();
  s.c.lights.erase(s.c.lights.begin());  // the mains light
  s.c.rules.mode = RuleSettings::Mode::Emergency;
  const solver::Solution sol(3, s.file.mesh.patches.size(), s.file.mesh.num_tets(), 0, {0.0}, "zone");
  const fs::path out = fresh_dir("emergency_only");
  run_projection_stage(s.c, s.file, &sol, out, nullptr);
  for (const auto& p : csv_rows(read(out / "lighting/points_f0000.csv"))) {
    const glm::dvec3 x(std::stod(p.at("x")), std::stod(p.at("y")), std::stod(p.at("z")));
    EXPECT_NEAR(std::stod(p.at("E_direct_lux")), floor_lux(kBattery, 8, x), 1e-7 * floor_lux(kBattery, 8, x));
    // Black walls, zero solution: the total is the direct light.
    EXPECT_EQ(std::stod(p.at("E_total_lux")), std::stod(p.at("E_direct_lux")));
  }
}

// A later `vst project --camera` (merge, no sensors, no rules) keeps the earlier study.
TEST(LightingStudy, ASingleCameraMergeKeepsTheStudy) {
  testing::BoxScene s = room();
  s.c.cameras.push_back(testing::pinhole("a", {0.5, 1, 1.5}, {3.5, 1, 1.5}, 60, 8, 6, 1));
  const fs::path out = fresh_dir("merge");
  run_projection_stage(s.c, s.file, nullptr, out, nullptr);
  ProjectionOptions merge;
  merge.merge = true;
  const ProjectionReport r = run_projection_stage(s.c, s.file, nullptr, out, nullptr, {"a"}, std::nullopt, merge);
  bool noted = false;
  for (const std::string& n : r.notes) noted = noted || n.find("rules left out: a single camera") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_TRUE(r.lighting.empty());
  const Json m = parse_json(read(out / "metrics.json"), "metrics.json");
  ASSERT_NE(m.find("lighting"), nullptr);
  ASSERT_NE(m.find("lighting")->find("rules"), nullptr);
  EXPECT_EQ(m.find("lighting")->find("rules")->items()->size(), 2u * 6u + 5u);
  // The earlier study report stays in the folder and in metrics.json "report".
  EXPECT_TRUE(fs::exists(out / "report/report.md"));
  ASSERT_NE(m.find("report"), nullptr);
  ASSERT_NE(m.find("report")->find("files"), nullptr);
  EXPECT_EQ(m.find("report")->find("files")->items()->size(), 4u);
}

// The study report (issue 18, item 5) through the stage: report/ with the plan of the frame,
// the failure plan and the history, listed in metrics.json "report"; its rule table names the
// route's EN 1838 failure under the 8 cd battery light (emergency mode, as above).
TEST(LightingStudy, TheStageWritesTheStudyReport) {
  testing::BoxScene s = room();
  s.c.title = "report room";
  s.c.rules.mode = RuleSettings::Mode::Emergency;
  const fs::path out = fresh_dir("report");
  run_projection_stage(s.c, s.file, nullptr, out, nullptr);
  const Json m = parse_json(read(out / "metrics.json"), "metrics.json");
  const Json* files = m.find("report") ? m.find("report")->find("files") : nullptr;
  ASSERT_NE(files, nullptr);
  std::vector<std::string> names;
  for (const Json& f : *files->items()) names.push_back(*f.text());
  EXPECT_EQ(names, (std::vector<std::string>{"report/report.md", "report/plan_f0000.svg", "report/plan_failure.svg",
                                             "report/history.svg"}));
  for (const std::string& n : names) EXPECT_TRUE(fs::exists(out / n)) << n;
  const std::string md = read(out / "report/report.md");
  EXPECT_NE(md.find("# Emergency-lighting study: report room"), std::string::npos);
  EXPECT_NE(md.find("| route corridor | EN1838 | centre_line_min | EN 1838:2013 4.2 | direct | **FAIL** |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("[lighting/rules.csv](../lighting/rules.csv)"), std::string::npos);
  EXPECT_NE(md.find("[lighting/points_f0000.csv](../lighting/points_f0000.csv)"), std::string::npos);
  EXPECT_NE(md.find("E_total is not available"), std::string::npos);  // the run's notes
  // The plan holds the room's four walls, cut 1 m above the floor points.
  const std::string plan = read(out / "report/plan_f0000.svg");
  EXPECT_NE(plan.find("walls cut at z = 1 m"), std::string::npos);
  std::size_t walls = 0;
  for (std::size_t at = plan.find("stroke=\"#333333\""); at != std::string::npos; at = plan.find("stroke=\"#333333\"", at + 1))
    ++walls;
  EXPECT_EQ(walls, 4u);
}

// No route or area: no report, and a note says why.
TEST(LightingStudy, ACaseWithoutRoutesWritesNoReport) {
  testing::BoxScene s = room();
  s.c.routes.clear();
  s.c.areas.clear();
  const fs::path out = fresh_dir("no_report");
  const ProjectionReport rep = run_projection_stage(s.c, s.file, nullptr, out, nullptr);
  EXPECT_FALSE(fs::exists(out / "report"));
  bool noted = false;
  for (const std::string& n : rep.notes)
    noted = noted || n == "study report (report/) left out: the case has no [[route]] or [[area]]";
  EXPECT_TRUE(noted);
  const Json m = parse_json(read(out / "metrics.json"), "metrics.json");
  ASSERT_NE(m.find("report"), nullptr);
  EXPECT_TRUE(m.find("report")->is_null());
}

// A run that fails writes no report (nor anything else): the report is staged like every file.
TEST(LightingStudy, AFailedRunLeavesNoReport) {
  testing::BoxScene s = room();
  s.c.cameras.push_back(testing::pinhole("a", {0.5, 1, 1.5}, {3.5, 1, 1.5}, 60, 8, 6, 1));
  s.c.materials[0].reflectance = Rgb(0.5);
  solver::Solution sol(3, s.file.mesh.patches.size(), s.file.mesh.num_tets(), 0, {0.0}, "zone");
  // Finite stored radiance that overflows in the gather (as in stage_test.cpp): a Numerical error.
  std::fill(sol.frames[0].patch_radiance.begin(), sol.frames[0].patch_radiance.end(), 1e308);
  const fs::path out = fresh_dir("failed");
  EXPECT_THROW(run_projection_stage(s.c, s.file, &sol, out, nullptr), Error);
  EXPECT_FALSE(fs::exists(out / "report"));
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
}

}  // namespace
}  // namespace vst::projection
