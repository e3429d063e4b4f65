// The stage as the CLI calls it: files and names, metrics.json, sensors through the stage,
// filters, and atomicity: no temporary is left, and a failing run writes nothing.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "projection/projection_stage.h"
#include "projection/sensors.h"
#include "tests/projection/scene_fixture.h"

namespace vst::projection {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vst_stage_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> all_files(const fs::path& d) {
  std::vector<fs::path> out;
  if (!fs::exists(d)) return out;
  for (const auto& e : fs::recursive_directory_iterator(d)) out.push_back(e.path());
  return out;
}

testing::BoxScene scene() {
  testing::BoxSceneOptions o;
  o.extinction = 0.3;
  testing::BoxScene s = testing::make_box_scene(o);
  Material lit;
  lit.name = "lit";
  lit.luminance = 20;
  lit.reflectance = Rgb(0.5);
  testing::set_wall_material(s, 0, 1.0, testing::add_material(s, lit));
  s.c.cameras.push_back(testing::pinhole("a", {0.2, 0.5, 0.5}, {1, 0.5, 0.5}, 60, 8, 6, 2));
  s.c.cameras.push_back(testing::pinhole("b", {0.5, 0.2, 0.5}, {0.5, 1, 0.5}, 60, 8, 6, 2));
  Sensor floor;
  floor.name = "floor";
  floor.lo = {0, 0, 0};
  floor.hi = {1, 1, 0};
  floor.resolution = {4, 3};
  s.c.sensors.push_back(floor);
  return s;
}

TEST(Stage, WritesEveryOutputAndNoTemporaries) {
  testing::BoxScene s = scene();
  const fs::path out = fresh_dir("ok");
  ProjectionReport r = run_projection_stage(s.c, s.file, nullptr, out, nullptr);
  EXPECT_EQ(r.images, 2u);
  EXPECT_EQ(r.sensors, 1u);
  EXPECT_EQ(r.rays, 2u * 8 * 6 * 2);
  for (const char* f : {"images/a_f0000.exr", "images/a_f0000.png", "images/a_f0000_false.png", "images/b_f0000.exr",
                        "sensors/floor_f0000.csv", "sensors/floor_f0000.png", "metrics.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const fs::path& p : all_files(out)) EXPECT_NE(p.filename().string()[0], '.') << p;  // no temporaries
  EXPECT_EQ(r.files.size(), 9u);  // 2 cameras x 3 images, CSV + PNG, metrics.json
  const std::string m = read(out / "metrics.json");
  for (const char* key : {"\"format\": \"vst-metrics\"", "\"camera\": \"a\"", "\"rays_per_second\"", "\"E_mean\"",
                          "\"uniformity_min_mean\"", "\"sign_criteria\"", "\"solution\": \"none\""})
    EXPECT_NE(m.find(key), std::string::npos) << key;
  // No lights: the sensor reads 0 lx everywhere.
  SensorCsv csv = parse_sensor_csv(read(out / "sensors/floor_f0000.csv"), "floor");
  ASSERT_EQ(csv.illuminance.size(), 12u);
  for (double e : csv.illuminance) EXPECT_EQ(e, 0.0);
  fs::remove_all(out);
}

TEST(Stage, CameraFilterAndOutputSwitches) {
  testing::BoxScene s = scene();
  s.c.output.png = false;
  s.c.output.false_colour = false;
  const fs::path out = fresh_dir("filter");
  ProjectionReport r = run_projection_stage(s.c, s.file, nullptr, out, nullptr, std::string("b"), 0.0);
  EXPECT_EQ(r.images, 1u);
  EXPECT_EQ(r.sensors, 0u);  // one camera asked for: sensors are left out
  EXPECT_TRUE(fs::exists(out / "images/b_f0000.exr"));
  EXPECT_FALSE(fs::exists(out / "images/a_f0000.exr"));
  EXPECT_FALSE(fs::exists(out / "images/b_f0000.png"));
  try {
    run_projection_stage(s.c, s.file, nullptr, out, nullptr, std::string("nope"));
    FAIL();
  } catch (const Error& e) { EXPECT_EQ(e.category(), ErrorCategory::Usage); }
  fs::remove_all(out);
}

TEST(Stage, NumericalFailureNamesThePixelAndWritesNothing) {
  testing::BoxScene s = scene();
  solver::Solution sol(3, s.file.mesh.patches.size(), s.file.mesh.num_tets(), 0, {0.0}, "test");
  // Finite stored values that overflow in the projection (pi L / rho of the wall's collided
  // irradiance): the radiance becomes infinite in the gather, where the guard must catch it.
  // (Negative stored sources are clamped there: a truncated SH series may dip below zero.)
  s.c.materials[0].reflectance = Rgb(0.5);
  std::fill(sol.frames[0].patch_radiance.begin(), sol.frames[0].patch_radiance.end(), 1e308);
  const fs::path out = fresh_dir("fail");
  try {
    run_projection_stage(s.c, s.file, &sol, out, nullptr);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Numerical);
    EXPECT_NE(e.message().find("camera 'a'"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("pixel (0, 0)"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("frame 0"), std::string::npos) << e.message();
  }
  EXPECT_TRUE(all_files(out).empty());
  fs::remove_all(out);
}

TEST(Stage, CameraOutsideTheDomainIsACaseError) {
  testing::BoxScene s = scene();
  s.c.cameras[0].position = {-1, 0.5, 0.5};
  const fs::path out = fresh_dir("outside");
  EXPECT_THROW(run_projection_stage(s.c, s.file, nullptr, out, nullptr), Error);
  EXPECT_TRUE(all_files(out).empty());
}

}  // namespace
}  // namespace vst::projection
