// Illuminance sensors: a point light over a floor grid gives E = I cos(theta) / r^2 per point
// (times e^{-kappa r} in an absorbing medium), the CSV parses back, the statistics are right.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "projection/sensors.h"
#include "solver/direct/direct_light.h"
#include "solver/lights/point_light.h"
#include "tests/projection/scene_fixture.h"

namespace vst::projection {
namespace {

struct Floor {
  testing::BoxScene scene;
  optics::BandSet bands = optics::BandSet::rgb();
  Sensor sensor;
  glm::dvec3 light{0.4, 0.55, 0.9};
  double intensity = 250;  // cd
};

Floor make_floor(double extinction) {
  Floor f;
  testing::BoxSceneOptions o;
  o.cells = {5, 4, 3};
  o.extinction = extinction;
  o.node_jitter = 0.2;
  f.scene = testing::make_box_scene(o);
  f.sensor.name = "floor";
  f.sensor.lo = {0, 0, 0};
  f.sensor.hi = {1, 1, 0};
  f.sensor.resolution = {7, 5};
  return f;
}

void check_floor(double extinction) {
  Floor f = make_floor(extinction);
  mesh::TetWalker walker(f.scene.file.mesh);
  direct::MediumOptics medium = direct::MediumOptics::from_mesh_file(f.scene.file, 0, f.scene.c.medium, f.bands);
  direct::SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", f.light, f.intensity, f.bands.emission(Rgb(1.0), 1.0)));
  direct::DirectLight engine(walker, medium, lights);
  SensorResult r = measure_sensor(f.sensor, walker, &engine, f.bands, 7);
  ASSERT_EQ(r.grid.points.size(), 35u);
  ASSERT_EQ(r.stats.points, 35u);
  std::vector<double> expect;
  for (std::size_t i = 0; i < r.grid.points.size(); ++i) {
    const glm::dvec3 p = r.grid.points[i];
    const int iu = int(i % 7), iv = int(i / 7);
    EXPECT_NEAR(p.x, (iu + 0.5) / 7, 1e-15);  // cell-centred, u (x) fastest
    EXPECT_NEAR(p.y, (iv + 0.5) / 5, 1e-15);
    EXPECT_EQ(p.z, 0.0);
    const glm::dvec3 d = f.light - p;
    const double dist = glm::length(d), cos_t = d.z / dist;
    const double e = f.intensity * cos_t / (dist * dist) * std::exp(-std::max(0.0, extinction) * dist);
    EXPECT_NEAR(r.illuminance[i], e, 1e-9 * e) << i;
    expect.push_back(e);
  }
  SensorStats st = sensor_statistics(expect);
  EXPECT_NEAR(r.stats.min, st.min, 1e-9 * st.min);
  EXPECT_NEAR(r.stats.uniformity, r.stats.min / r.stats.mean, 1e-15);

  // The CSV parses back to the same points and values (9 significant digits).
  const std::string csv = sensor_csv(f.sensor, r, f.bands, "frame 0 (t = 0 s)");
  EXPECT_NE(csv.find("lx"), std::string::npos);
  EXPECT_NE(csv.find("x,y,z,E_lux"), std::string::npos);
  SensorCsv back = parse_sensor_csv(csv, "floor.csv");
  ASSERT_EQ(back.points.size(), r.grid.points.size());
  for (std::size_t i = 0; i < back.points.size(); ++i) {
    EXPECT_LT(glm::length(back.points[i] - r.grid.points[i]), 1e-9);
    EXPECT_NEAR(back.illuminance[i], r.illuminance[i], 1e-8 * r.illuminance[i]);
  }
}

TEST(Sensors, PointLightOverFloorGridInVacuum) { check_floor(-1); }
TEST(Sensors, PointLightOverFloorGridThroughAbsorbingMedium) { check_floor(0.8); }

TEST(Sensors, StatisticsAndUniformity) {
  SensorStats s = sensor_statistics({2, 4, 6, std::nan(""), 8});
  EXPECT_EQ(s.points, 4u);
  EXPECT_EQ(s.points_outside, 1u);
  EXPECT_DOUBLE_EQ(s.min, 2);
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_DOUBLE_EQ(s.max, 8);
  EXPECT_DOUBLE_EQ(s.uniformity, 0.4);
  SensorStats none = sensor_statistics({std::nan("")});
  EXPECT_TRUE(std::isnan(none.mean));
}

TEST(Sensors, PointsOutsideTheFluidHaveNoValue) {
  Floor f = make_floor(-1);
  f.sensor.lo = f.sensor.hi = {0.5, 0.5, -0.5};  // a point sensor below the floor
  f.sensor.resolution = {1, 1};
  mesh::TetWalker walker(f.scene.file.mesh);
  SensorResult r = measure_sensor(f.sensor, walker, nullptr, f.bands, 1);
  ASSERT_EQ(r.illuminance.size(), 1u);
  EXPECT_TRUE(std::isnan(r.illuminance[0]));
  EXPECT_EQ(r.stats.points_outside, 1u);
  SensorCsv back = parse_sensor_csv(sensor_csv(f.sensor, r, f.bands, "frame 0"), "x");
  EXPECT_TRUE(std::isnan(back.illuminance[0]));
}

TEST(Sensors, InvalidShapesAreCaseFileErrors) {
  Sensor s;
  s.name = "bad";
  s.lo = {0, 0, 0};
  s.hi = {1, 1, 1};  // a box, not a rectangle
  EXPECT_THROW(sensor_points(s), Error);
  s.hi = {1, 1, 0};
  s.normal = {0, 0, 0};
  EXPECT_THROW(sensor_points(s), Error);
  s.normal = {0, 0, 1};
  s.resolution = {0, 3};
  EXPECT_THROW(sensor_points(s), Error);
  EXPECT_THROW(parse_sensor_csv("x,y,z,E_lux\n1,2,3\n", "t"), Error);
  EXPECT_THROW(parse_sensor_csv("1,2,3,4\n", "t"), Error);
}

}  // namespace
}  // namespace vst::projection
