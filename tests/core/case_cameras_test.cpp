// [[camera_path]] (core/case_cameras.h): a polyline read from the case becomes cameras at
// the right places, looking the right way, named in order; every mistake names its key.
#include "core/case_cameras.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

using namespace vst;

namespace {
const std::string kRoom = R"(schema = 1
[[enclosure]]
min = [0, 0, 0]
max = [6, 4, 3]
[[material]]
name = "exit"
luminance = 200
[[surface]]
name = "exit_sign"
min = [6, 1, 2]
max = [6, 2, 2.5]
material = "exit"
)";

// An L-shaped route at eye height: 4 m along +x, then 2.5 m along +y (6.5 m).
const std::string kPath = R"([[camera_path]]
name = "escape"
points = [[0.5, 0.5, 1.6], [4.5, 0.5, 1.6], [4.5, 3.0, 1.6]]
spacing = 1.0
)";

void expect_case_error(const std::string& text, const std::string& key, const std::string& needle,
                       const std::vector<std::string>& overrides = {}) {
  try {
    parse_case(text, "bad.toml", overrides);
    FAIL() << "accepted: " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::CaseFile);
    EXPECT_EQ(e.where().file, "bad.toml");
    EXPECT_NE(e.where().key.find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

glm::dvec3 direction(const Camera& c) { return glm::normalize(c.look_at - c.position); }
}  // namespace

TEST(CameraPath, ViewsEverySpacingAlongThePolylineLookingAlongIt) {
  const Case c = parse_case(kRoom + kPath, "ok.toml");
  // Arc lengths 0, 1, ..., 6 of a 6.5 m path: seven views, the end point not among them.
  ASSERT_EQ(c.cameras.size(), 7u);
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(c.cameras[k].name, "escape_00" + std::to_string(k));
    EXPECT_EQ(c.cameras[k].path, "escape");
  }
  EXPECT_NEAR(glm::length(c.cameras[0].position - glm::dvec3(0.5, 0.5, 1.6)), 0, 1e-12);
  EXPECT_NEAR(glm::length(c.cameras[3].position - glm::dvec3(3.5, 0.5, 1.6)), 0, 1e-12);
  EXPECT_NEAR(glm::length(c.cameras[4].position - glm::dvec3(4.5, 0.5, 1.6)), 0, 1e-12);  // the corner
  EXPECT_NEAR(glm::length(c.cameras[6].position - glm::dvec3(4.5, 2.5, 1.6)), 0, 1e-12);
  // The tangent: +x on the first segment, +y from the corner on (the segment leaving it).
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(glm::length(direction(c.cameras[k]) - glm::dvec3(1, 0, 0)), 0, 1e-12);
  for (std::size_t k = 4; k < 7; ++k) EXPECT_NEAR(glm::length(direction(c.cameras[k]) - glm::dvec3(0, 1, 0)), 0, 1e-12);
  // The [[camera]] defaults apply to every view.
  EXPECT_EQ(c.cameras[5].fov, 60);
  EXPECT_EQ(c.cameras[5].samples_per_pixel, 4);
  EXPECT_EQ(c.cameras[5].up, glm::dvec3(0, 0, 1));
}

TEST(CameraPath, EndPointIsAViewWhenTheLengthIsAWholeMultiple) {
  const Case c = parse_case(kRoom + kPath, "ok.toml", {"camera_path.escape.spacing=0.65"});
  ASSERT_EQ(c.cameras.size(), 11u);  // 6.5 / 0.65 = 10 steps (to rounding)
  EXPECT_NEAR(glm::length(c.cameras[10].position - glm::dvec3(4.5, 3.0, 1.6)), 0, 1e-9);
  EXPECT_NEAR(glm::length(direction(c.cameras[10]) - glm::dvec3(0, 1, 0)), 0, 1e-12);  // the last segment's
  EXPECT_EQ(c.cameras[10].name, "escape_010");
}

TEST(CameraPath, TargetAsPointOrByNameAndTheSharedCameraKeys) {
  const Case p = parse_case(kRoom + kPath +
                                "target = [5.5, 2, 1.6]\nfov = 75\nresolution = [32, 18]\n"
                                "samples_per_pixel = 2\nexposure = 1.5\n",
                            "ok.toml");
  ASSERT_EQ(p.cameras.size(), 7u);
  for (const Camera& v : p.cameras) {
    EXPECT_EQ(v.look_at, glm::dvec3(5.5, 2, 1.6));
    EXPECT_EQ(v.fov, 75);
    EXPECT_EQ(v.resolution[0], 32);
    EXPECT_EQ(v.resolution[1], 18);
    EXPECT_EQ(v.samples_per_pixel, 2);
    EXPECT_EQ(v.exposure, 1.5);
  }
  const Case n = parse_case(kRoom + kPath + "target = \"exit_sign\"\n", "ok.toml");
  EXPECT_EQ(n.cameras[2].look_at, glm::dvec3(6, 1.5, 2.25));  // the surface's centre
  // Beside [[camera]]s: those first, then the path's views; every name unique.
  const Case both =
      parse_case(kRoom + "[[camera]]\nname = \"door\"\nposition = [1, 1, 1.6]\nlook_at = [2, 1, 1.6]\n" + kPath, "ok.toml");
  ASSERT_EQ(both.cameras.size(), 8u);
  EXPECT_EQ(both.cameras[0].name, "door");
  EXPECT_EQ(both.cameras[1].name, "escape_000");
}

TEST(CameraPath, MistakesNameTheirKey) {
  expect_case_error(kRoom + kPath + "spacng = 2\n", "camera_path[0].spacng", "unknown key 'spacng'");
  expect_case_error(kRoom + kPath + "position = [1, 1, 1]\n", "position", "unknown key 'position'");
  expect_case_error(kRoom + "[[camera_path]]\nname = \"p\"\nspacing = 1\n", "camera_path[0]", "'points'");
  expect_case_error(kRoom + "[[camera_path]]\nname = \"p\"\npoints = [[1, 1, 1], [2, 1, 1]]\n", "camera_path[0]",
                    "'spacing'");
  expect_case_error(kRoom + "[[camera_path]]\npoints = [[1, 1, 1], [2, 1, 1]]\nspacing = 1\n", "camera_path[0]", "'name'");
  expect_case_error(kRoom + kPath, "spacing", "must be > 0", {"camera_path.escape.spacing=0"});
  expect_case_error(kRoom + kPath, "spacing", "at most 10000", {"camera_path.escape.spacing=1e-4"});
  expect_case_error(kRoom + "[[camera_path]]\nname = \"p\"\npoints = [[1, 1, 1]]\nspacing = 1\n", "points",
                    "at least two points");
  expect_case_error(kRoom + "[[camera_path]]\nname = \"p\"\npoints = [[1, 1, 1], [1, 1, 1], [2, 1, 1]]\nspacing = 1\n",
                    "points", "points 1 and 2 coincide");
  expect_case_error(kRoom + "[[camera_path]]\nname = \"p\"\npoints = [[1, 1], [2, 1, 1]]\nspacing = 1\n", "points",
                    "[x, y, z]");
  expect_case_error(kRoom + "[[camera_path]]\nname = \"p\"\npoints = [[1, 1, nan], [2, 1, 1]]\nspacing = 1\n", "points",
                    "finite");
  expect_case_error(kRoom + kPath + "look = \"ahead\"\n", "look", "\"ahead\" is not one of \"along\"");
  expect_case_error(kRoom + kPath + "look = \"along\"\ntarget = [1, 1, 1]\n", "look", "not both");
  expect_case_error(kRoom + kPath + "target = \"nowhere\"\n", "target", "no [[surface]], [[sensor]] or [[light]]");
  // A view standing on its target, and a vertical climb looking along 'up'.
  expect_case_error(kRoom + kPath + "target = [3.5, 0.5, 1.6]\n", "target", "escape_003");
  expect_case_error(kRoom + "[[camera_path]]\nname = \"stair\"\npoints = [[1, 1, 0.5], [1, 1, 2.5]]\nspacing = 1\n", "up",
                    "view stair_000");
  expect_case_error(kRoom + kPath + "fov = 0\n", "fov", "must lie in");
  // Its views' names clash with a [[camera]]'s.
  expect_case_error(kRoom + "[[camera]]\nname = \"escape_002\"\nposition = [1, 1, 1.6]\nlook_at = [2, 1, 1.6]\n" + kPath,
                    "camera_path[0]", "duplicate camera name 'escape_002'");
}

TEST(CameraPath, ViewsOfALongPathGetWiderNumbers) {
  CameraPath p;
  p.name = "long";
  p.points = {{0, 0, 1}, {1200, 0, 1}};
  p.spacing = 1;
  const std::vector<Camera> v = camera_path_views(p);
  ASSERT_EQ(v.size(), 1201u);
  EXPECT_EQ(v.front().name, "long_0000");
  EXPECT_EQ(v.back().name, "long_1200");
  EXPECT_EQ(v.back().position, glm::dvec3(1200, 0, 1));
}

TEST(CameraPath, ViewGeometryProblems) {
  EXPECT_EQ(view_geometry_problem({0, 0, 0}, {1, 0, 0}, {0, 0, 1}), "");
  EXPECT_NE(view_geometry_problem({0, 0, 0}, {0, 0, 0}, {0, 0, 1}), "");
  EXPECT_NE(view_geometry_problem({0, 0, 0}, {0, 0, 2}, {0, 0, 1}), "");
  EXPECT_NE(view_geometry_problem({0, 0, 0}, {1, 0, 0}, {0, 0, 0}), "");
}
