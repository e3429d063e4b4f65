// [[route]], [[area]] and [rules] (core/case_routes.cpp, issue 18): read with their defaults,
// and every mistake refused at its file, line and column, naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/case.h"
#include "core/error.h"

using namespace vst;

namespace {
const std::string kRoom = R"(schema = 1
[[enclosure]]
min = [0, 0, 0]
max = [6, 4, 3]
[[light]]
name = "mains"
position = [3, 2, 2.9]
intensity = 100
[[light]]
name = "battery"
position = [1, 2, 2.9]
intensity = 20
emergency = true
)";

const std::string kRoute = R"([[route]]
name = "main"
points = [[0.5, 2, 0], [4, 2, 0], [4, 3.5, 0]]
exit = "door_east"
)";

void expect_case_error(const std::string& text, const std::string& key, const std::string& needle, int line) {
  try {
    parse_case(text, "bad.toml");
    FAIL() << "accepted: " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::CaseFile);
    EXPECT_EQ(e.where().file, "bad.toml");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_GT(e.where().column, 0) << e.what();
    EXPECT_NE(e.where().key.find(key), std::string::npos) << e.where().key << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// The same for a case file on disk with -D overrides (the line is the override's: not checked).
void expect_case_error_in_file(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                               const std::string& key, const std::string& needle) {
  try {
    load_case(file, overrides);
    FAIL() << "accepted: " << file;
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::CaseFile);
    EXPECT_NE(e.where().key.find(key), std::string::npos) << e.where().key << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// Line numbers: kRoom has 13 lines, so a table appended after it starts on line 14.
constexpr int kFirst = 14;
}  // namespace

TEST(CaseRoutes, DefaultsAndValues) {
  const Case c = parse_case(kRoom + kRoute + R"([[area]]
name = "hall"
min = [1, 0.5, 0]
max = [5, 3.5, 0]
kind = "open"
[[area]]
name = "press"
min = [0, 0, 0.9]
max = [1, 1, 0.9]
kind = "high_risk"
task_illuminance = 500
spacing = 0.25
height = 0.85
)",
                            "ok.toml");
  ASSERT_EQ(c.routes.size(), 1u);
  const Route& r = c.routes[0];
  EXPECT_EQ(r.name, "main");
  EXPECT_EQ(r.exit, "door_east");
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.points[2], glm::dvec3(4, 3.5, 0));
  EXPECT_EQ(r.width, 2.0);  // EN 1838:2013 4.2: the widest route its rule covers
  EXPECT_EQ(r.spacing, 0.5);
  EXPECT_EQ(r.height, 0.0);  // on the floor
  ASSERT_EQ(c.areas.size(), 2u);
  EXPECT_EQ(c.areas[0].kind, Area::Kind::Open);
  EXPECT_EQ(c.areas[1].kind, Area::Kind::HighRisk);
  EXPECT_EQ(c.areas[1].task_illuminance, 500.0);
  EXPECT_EQ(c.areas[1].spacing, 0.25);
  EXPECT_EQ(c.areas[1].height, 0.85);
  EXPECT_TRUE(c.rules.en1838);
  EXPECT_TRUE(c.rules.nfpa101);
  EXPECT_EQ(c.rules.mode, RuleSettings::Mode::All);
  EXPECT_EQ(c.rules.indirect_grid, 16);
  EXPECT_FALSE(c.lights[0].emergency);
  EXPECT_TRUE(c.lights[1].emergency);
}

TEST(CaseRoutes, RuleSetsAndModeFromTheFileAndTheCommandLine) {
  const Case c = parse_case(kRoom + kRoute + "[rules]\nsets = [\"NFPA101\"]\nindirect_grid = 8\n", "ok.toml",
                            {"rules.mode=\"emergency\""});
  EXPECT_FALSE(c.rules.en1838);
  EXPECT_TRUE(c.rules.nfpa101);
  EXPECT_EQ(c.rules.mode, RuleSettings::Mode::Emergency);
  EXPECT_EQ(c.rules.indirect_grid, 8);
}

TEST(CaseRoutes, BadRoutesAreRefusedAtTheirKey) {
  const std::string head = kRoom + "[[route]]\nname = \"r\"\nexit = \"e\"\n";  // key lines kFirst + 3 on
  const int at = kFirst + 3;
  expect_case_error(head + "points = [[0, 1, 0], [3, 1, 0]]\nwidth = -1\n", "route[0].width", "must be > 0", at + 1);
  expect_case_error(head + "points = [[0, 1, 0], [3, 1, 0]]\nwidth = 0\n", "route[0].width", "must be > 0", at + 1);
  expect_case_error(head + "points = [[0, 1, 0]]\n", "route[0].points", "at least two points", at);
  expect_case_error(head + "points = [[0, 1, 0], [2, 1, 0], [2, 1, 0]]\n", "route[0].points", "points 2 and 3 coincide", at);
  expect_case_error(head + "points = [[0, 1, 0], [0, 1, 2]]\n", "route[0].points", "one above the other", at);
  expect_case_error(head + "points = [[0, 1], [2, 1]]\n", "route[0].points", "[x, y, z]", at);
  expect_case_error(head + "points = [[0, 1, 0], [3, 1, 0]]\nspacing = 0\n", "route[0].spacing", "must be > 0", at + 1);
  expect_case_error(head + "points = [[0, 1, 0], [3, 1, 0]]\nheight = -0.1\n", "route[0].height", "must be >= 0", at + 1);
  expect_case_error(head + "points = [[0, 1, 0], [3, 1, 0]]\nwidht = 1\n", "route[0].widht", "unknown key", at + 1);
  expect_case_error(kRoom + "[[route]]\nname = \"r\"\npoints = [[0, 1, 0], [3, 1, 0]]\n", "route[0]",
                    "missing required key 'exit'", kFirst);
  expect_case_error(kRoom + "[[route]]\nname = \"r\"\nexit = \"e\"\n", "route[0]", "missing required key 'points'", kFirst);
}

TEST(CaseRoutes, BadAreasAreRefusedAtTheirKey) {
  const std::string head = kRoom + "[[area]]\nname = \"a\"\nmin = [0, 0, 0]\n";  // max on kFirst + 3
  const int at = kFirst + 3;
  expect_case_error(head + "max = [3, 3, 0.5]\nkind = \"open\"\n", "area[0].max", "same z", at);
  expect_case_error(head + "max = [3, 0, 0]\nkind = \"open\"\n", "area[0].max", "exceed min", at);
  expect_case_error(head + "max = [3, 3, 0]\nkind = \"lobby\"\n", "area[0].kind", "is not one of", at + 1);
  expect_case_error(head + "max = [3, 3, 0]\nkind = \"high_risk\"\n", "area[0]", "'task_illuminance'", kFirst);
  expect_case_error(head + "max = [3, 3, 0]\nkind = \"high_risk\"\ntask_illuminance = -5\n", "area[0].task_illuminance",
                    "must be > 0", at + 2);
  expect_case_error(head + "max = [3, 3, 0]\nkind = \"open\"\ntask_illuminance = 300\n", "area[0].task_illuminance",
                    "high_risk", at + 2);
  // An open area leaves out a 0.5 m border: 1 m wide leaves nothing to judge.
  expect_case_error(head + "max = [1, 3, 0]\nkind = \"open\"\n", "area[0].max", "wider than 1 m", at);
  expect_case_error(head + "max = [3, 3, 0]\n", "area[0]", "missing required key 'kind'", kFirst);
}

TEST(CaseRoutes, DuplicateNamesAndRuleMistakes) {
  // A second route named like the first, and an area named like a route (the outputs share names).
  expect_case_error(kRoom + kRoute + kRoute, "route[1].name", "duplicate route name 'main'", kFirst + 4);
  expect_case_error(kRoom + kRoute + "[[area]]\nname = \"main\"\nmin = [1, 1, 0]\nmax = [3, 3, 0]\nkind = \"open\"\n",
                    "area[0].name", "duplicate area name 'main'", kFirst + 4);
  expect_case_error(kRoom + kRoute + "[rules]\nsets = [\"EN1838\", \"BS5266\"]\n", "rules.sets", "is not one of",
                    kFirst + 5);
  expect_case_error(kRoom + kRoute + "[rules]\nsets = [\"EN1838\", \"EN1838\"]\n", "rules.sets", "named twice", kFirst + 5);
  expect_case_error(kRoom + kRoute + "[rules]\nsets = []\n", "rules.sets", "non-empty", kFirst + 5);
  expect_case_error(kRoom + kRoute + "[rules]\nmode = \"night\"\n", "rules.mode", "is not one of", kFirst + 5);
  expect_case_error(kRoom + kRoute + "[rules]\nindirect_grid = 1\n", "rules.indirect_grid", "must lie in", kFirst + 5);
  expect_case_error(kRoom + kRoute + "[rules]\nlux = 1\n", "rules.lux", "unknown key", kFirst + 5);
  expect_case_error(kRoom + "[[light]]\nposition = [1, 1, 1]\nintensity = 1\nemergency = \"yes\"\n", "light[2].emergency",
                    "true or false", kFirst + 3);
}

TEST(CaseRoutes, EmergencyModeNeedsAnEmergencyLuminaire) {
  const std::string no_emergency = R"(schema = 1
[[enclosure]]
min = [0, 0, 0]
max = [6, 4, 3]
[[light]]
position = [3, 2, 2.9]
intensity = 100
[rules]
mode = "emergency"
)";
  expect_case_error(no_emergency, "rules.mode", "no [[light]] has emergency = true", 8);
}

TEST(CaseRoutes, TheCorridorCasesCarryARouteAndAnArea) {
  const std::filesystem::path dir = std::filesystem::path(VST_SOURCE_DIR) / "cases/corridor";
  const Case c = load_case(dir / "case.toml");
  ASSERT_EQ(c.routes.size(), 1u);
  EXPECT_EQ(c.routes[0].exit, "doorway");
  EXPECT_EQ(c.routes[0].width, 1.2);
  ASSERT_EQ(c.areas.size(), 1u);
  EXPECT_EQ(c.areas[0].kind, Area::Kind::Open);
  EXPECT_EQ(c.rules.mode, RuleSettings::Mode::All);
  ASSERT_EQ(c.signs.size(), 1u);  // the EXIT sign guides the route to the doorway
  EXPECT_EQ(c.signs[0].region, "exit_sign_face");
  EXPECT_EQ(c.signs[0].exit, "doorway");
  const Case e = load_case(dir / "emergency.toml");
  EXPECT_EQ(e.rules.mode, RuleSettings::Mode::Emergency);
  EXPECT_EQ(e.signs.size(), 1u);
  ASSERT_EQ(e.lights.size(), 2u);
  EXPECT_FALSE(e.lights[0].emergency);
  EXPECT_TRUE(e.lights[1].emergency);
  for (const auto& f : e.input_files()) EXPECT_TRUE(std::filesystem::exists(f)) << f;
}

// [[sign]] (core/case_signs.cpp): which routes a sign guides; every mistake refused at its key.
namespace {
const std::string kSignRoom = kRoom + kRoute + R"([[route]]
name = "side"
points = [[1, 1, 0], [1, 3, 0]]
exit = "door_west"
[[material]]
name = "exit_green"
luminance = 200
[[material]]
name = "paint"
[[surface]]
name = "exit_face"
min = [6, 1.5, 2.2]
max = [6, 2.5, 2.5]
material = "exit_green"
[[surface]]
name = "plain"
min = [0, 1.5, 2.2]
max = [0, 2.5, 2.5]
material = "paint"
)";
// The line the next appended line gets.
int next_line(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')) + 1; }
}  // namespace

TEST(CaseRoutes, SignsSayWhichRoutesTheyGuide) {
  const Case c = parse_case(kSignRoom + R"([[sign]]
name = "east"
region = "exit_face"
exit = "door_east"
[[sign]]
name = "east_too"
region = "exit_face"
lighting = "external"
height = 0.15
routes = ["side", "main"]
[rules]
eye_height = 1.7
)",
                            "ok.toml");
  ASSERT_EQ(c.signs.size(), 2u);
  EXPECT_EQ(c.signs[0].region, "exit_face");
  EXPECT_EQ(c.signs[0].exit, "door_east");
  EXPECT_EQ(c.signs[0].lighting, Sign::Lighting::Internal);
  EXPECT_EQ(c.signs[0].height, 0.0);  // the region's smaller side, taken on the mesh
  EXPECT_TRUE(c.signs[0].routes.empty());
  EXPECT_EQ(c.signs[1].lighting, Sign::Lighting::External);
  EXPECT_EQ(c.signs[1].height, 0.15);
  EXPECT_EQ(c.signs[1].routes, (std::vector<std::string>{"side", "main"}));
  EXPECT_EQ(c.rules.eye_height, 1.7);
  EXPECT_EQ(parse_case(kSignRoom, "ok.toml").rules.eye_height, 1.6);  // default
}

TEST(CaseRoutes, BadSignsAreRefusedAtTheirKey) {
  const std::string head = kSignRoom + "[[sign]]\nname = \"s\"\n";
  const int at = next_line(head);  // the first key after name
  const int table = at - 2;
  expect_case_error(head + "region = \"nowhere\"\nexit = \"door_east\"\n", "sign[0].region", "no sign region 'nowhere'",
                    at);
  expect_case_error(head + "region = \"plain\"\nexit = \"door_east\"\n", "sign[0].region", "not a sign", at);
  expect_case_error(head + "region = \"exit_face\"\nexit = \"door_north\"\n", "sign[0].exit",
                    "no [[route]] has exit = \"door_north\"", at + 1);
  expect_case_error(head + "region = \"exit_face\"\nroutes = [\"main\", \"back\"]\n", "sign[0].routes",
                    "no [[route]] named 'back'", at + 1);
  expect_case_error(head + "region = \"exit_face\"\nroutes = [\"main\", \"main\"]\n", "sign[0].routes", "named twice",
                    at + 1);
  expect_case_error(head + "region = \"exit_face\"\nroutes = []\n", "sign[0].routes", "non-empty", at + 1);
  expect_case_error(head + "region = \"exit_face\"\nroutes = [3]\n", "sign[0].routes", "expected strings", at + 1);
  expect_case_error(head + "region = \"exit_face\"\nexit = \"door_east\"\nlighting = \"neon\"\n", "sign[0].lighting",
                    "is not one of", at + 2);
  expect_case_error(head + "region = \"exit_face\"\nexit = \"door_east\"\nheight = 0\n", "sign[0].height",
                    "must be > 0", at + 2);
  expect_case_error(head + "region = \"exit_face\"\nexit = \"door_east\"\nhieght = 0.2\n", "sign[0].hieght",
                    "unknown key", at + 2);
  expect_case_error(head + "region = \"exit_face\"\nexit = 5\n", "sign[0].exit", "", at + 1);
  expect_case_error(head + "region = \"exit_face\"\n", "sign[0]", "needs 'exit'", table);
  expect_case_error(head + "exit = \"door_east\"\n", "sign[0]", "missing required key 'region'", table);
  expect_case_error(kSignRoom + "[[sign]]\nregion = \"exit_face\"\nexit = \"door_east\"\n", "sign[0]",
                    "missing required key 'name'", table);
  const std::string ok = "[[sign]]\nname = \"s\"\nregion = \"exit_face\"\nexit = \"door_east\"\n";
  expect_case_error(kSignRoom + ok + ok, "sign[1].name", "duplicate sign name", next_line(kSignRoom + ok));
  expect_case_error(kSignRoom + "[rules]\neye_height = 0\n", "rules.eye_height", "must be > 0", next_line(kSignRoom) + 1);
}

// The office floor's EXIT sign faces name FDS rule faces ("<OBST> <face>") and the exits of its
// routes (../shared/fds/README.md).
TEST(CaseRoutes, TheOfficeFloorSignsGuideItsRoutes) {
  const std::filesystem::path file = std::filesystem::path(VST_SOURCE_DIR) / "cases/office_floor/case.toml";
  if (!std::filesystem::exists(std::filesystem::path(VST_SHARED_DIR) / "fds/office_floor/office_floor.smv"))
    GTEST_SKIP() << "no office floor FDS run";
  const Case c = load_case(file);
  ASSERT_EQ(c.signs.size(), 6u);  // four signs, six lit faces
  EXPECT_EQ(c.signs[0].region, "EXIT_SIGN_WEST +x");
  EXPECT_EQ(c.signs[0].exit, "EXIT_WEST");
  EXPECT_EQ(c.signs[2].routes, std::vector<std::string>{"office_S2"});
  EXPECT_EQ(c.signs[5].region, "EXIT_SIGN_STAIR_INSIDE -y");
  EXPECT_EQ(c.signs[5].exit, "EXIT_STAIR");
  // An FDS rule face that is not a sign's: refused.
  expect_case_error_in_file(file, {"sign.0.region=\"LUMINAIRE_1 -z\""}, "sign[0].region", "not a sign");
}
