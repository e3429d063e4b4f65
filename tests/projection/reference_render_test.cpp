// The Monte Carlo reference of the projection (projection/reference_render.h) against exact
// answers and against the deterministic Gatherer:
// - isothermal grey enclosure (walls eps = 0.5, emitting and scattering gas, one temperature):
//   every pixel is sigma T^4 / pi (Kirchhoff), whatever the walls and the gas do;
// - single scattering of a point light: the path tracer cut at one scattering vertex and, at a
//   small albedo, the full path tracer agree with the Gatherer's single scattering;
// - a textured self-luminous sign seen directly: the same radiance per ray as the Gatherer
//   (area light radiance from the light, texture coordinates from its frame);
// - sensors: black walls, vacuum, a point light: the reference illuminance is the direct one;
// - the image does not depend on the thread count.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <omp.h>

#include "projection/camera.h"
#include "projection/gather.h"
#include "projection/reference_render.h"
#include "projection/sampling.h"
#include "projection/sensors.h"
#include "solver/optics/thermal.h"
#include "tests/projection/scene_fixture.h"

namespace vst::projection {
namespace {

using testing::BoxScene;

struct Built {
  optics::BandSet bands;
  mesh::TetWalker walker;
  direct::MediumOptics medium;
  SurfaceShading surfaces;
  direct::SceneLights lights;
  montecarlo::PathTracer tracer;
  Built(const BoxScene& s, montecarlo::PathTracerSettings settings = {})
      : bands(optics::BandSet::from_settings(s.c.solver)),
        walker(s.file.mesh),
        medium(direct::MediumOptics::from_mesh_file(s.file, 0, s.c.medium, bands)),
        surfaces(s.c, s.file, bands),
        lights(direct::SceneLights::from_case(s.c, bands, s.file.mesh)),
        tracer(walker, medium, lights, reference_surfaces(surfaces, s.file.mesh, lights), settings) {}
};

Light point_light(glm::dvec3 p, double I) {
  Light l;
  l.name = "bulb";
  l.type = Light::Type::Point;
  l.position = p;
  l.intensity = I;
  return l;
}

TEST(ReferenceRender, IsothermalGreyEnclosureIsBlackBodyEverywhere) {
  testing::BoxSceneOptions o;
  o.bands = BandMode::Grey;
  o.extinction = 1.5;
  o.albedo = 0.5;
  o.asymmetry = 0.6;
  o.gas_temperature = 600;
  o.node_jitter = 0.25;
  BoxScene s = testing::make_box_scene(o);
  s.c.materials[0].emissivity = 0.5;
  s.c.materials[0].temperature = 600;
  s.c.cameras.push_back(testing::pinhole("cam", {0.2, 0.5, 0.5}, {1, 0.6, 0.4}, 60, 8, 6, 64));
  const Built b(s);
  const CameraModel cam(s.c.cameras[0]);
  ReferenceOptions ro;
  ro.frame_label = "frame 0";
  const ReferenceImage img = render_reference(cam, b.tracer, b.bands, b.walker.locate(cam.settings().position), ro, nullptr);
  const double B = optics::grey_surface_radiance(1.0, 600);  // sigma T^4 / pi
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x) {
      const double v = img.image.pixel(x, y)[0], se = img.std_error.pixel(x, y)[0];
      EXPECT_NEAR(v, B, 4.5 * se) << "pixel " << x << ", " << y << ": " << v << " +- " << se;
      EXPECT_LT(se, 0.05 * B);
    }
  std::printf("reference render: %llu paths in %.3f s = %.3g paths/s (%d threads)\n", (unsigned long long)img.stats.paths,
              img.seconds, img.paths_per_second(), img.threads);
}

// Mean and standard error of the Gatherer over n seeds of one ray.
std::pair<double, double> gather_estimate(const Gatherer& g, const glm::dvec3& o, const glm::dvec3& d, std::int32_t tet,
                                          int n) {
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = g.trace(o, d, tet, mix_seed(4242, std::uint64_t(i))).radiance[1];
    s += v;
    s2 += v * v;
  }
  const double m = s / n;
  return {m, std::sqrt(std::max(s2 / n - m * m, 0.0) / (n - 1))};
}

void single_scatter_case(double albedo, int max_depth) {
  testing::BoxSceneOptions o;
  o.extinction = 1.5;
  o.albedo = albedo;
  o.asymmetry = 0.5;
  o.node_jitter = 0.2;
  BoxScene s = testing::make_box_scene(o);
  s.c.lights.push_back(point_light({0.6, 0.35, 0.75}, 100));
  montecarlo::PathTracerSettings ps;
  ps.max_depth = max_depth;
  const Built b(s, ps);
  const direct::DirectLight direct(b.walker, b.medium, b.lights);
  GatherScene gs;
  gs.walker = &b.walker;
  gs.medium = &b.medium;
  gs.surfaces = &b.surfaces;
  gs.direct = &direct;
  const Gatherer gatherer(gs);
  const glm::dvec3 origin(0.1, 0.5, 0.4);
  const std::int32_t tet = b.walker.locate(origin);
  for (const glm::dvec3 d : {glm::dvec3(1, 0, 0), glm::normalize(glm::dvec3(1, -0.3, 0.4))}) {
    const auto [gm, gse] = gather_estimate(gatherer, origin, d, tet, 4000);
    const montecarlo::Estimate e = b.tracer.radiance(origin, d, tet, 8000, 99);
    const double se = std::hypot(gse, e.std_error[1]);
    EXPECT_NEAR(e.mean[1], gm, 4.5 * se) << "albedo " << albedo << ", max depth " << max_depth << ": path tracer "
                                         << e.mean[1] << " +- " << e.std_error[1] << ", gather " << gm << " +- " << gse;
    EXPECT_LT(se, 0.03 * gm);
  }
}

TEST(ReferenceRender, SingleScatteringMatchesTheGatherer) { single_scatter_case(0.3, 1); }
TEST(ReferenceRender, SmallAlbedoMatchesTheGatherer) { single_scatter_case(0.002, 100000); }

TEST(ReferenceRender, TexturedSignRadianceMatchesTheGatherer) {
  const std::filesystem::path tex = std::filesystem::path(VST_SHARED_DIR) / "assets" / "exit_sign.png";
  if (!std::filesystem::exists(tex)) GTEST_SKIP() << tex << " missing";
  testing::BoxSceneOptions o;
  o.cells = {8, 4, 4};
  o.size = {4, 1, 1};
  BoxScene s = testing::make_box_scene(o);
  Material sign;
  sign.name = "sign";
  sign.reflectance = Rgb(0.0);
  sign.luminance = 100;
  sign.texture = tex;
  testing::add_region(s, "exit", {4, 0.25, 0.25}, {4, 0.75, 0.75}, testing::add_material(s, sign));
  const Built b(s);
  ASSERT_EQ(b.lights.size(), 1u);
  GatherScene gs;
  gs.walker = &b.walker;
  gs.medium = &b.medium;
  gs.surfaces = &b.surfaces;
  const Gatherer gatherer(gs);
  const glm::dvec3 eye(0.5, 0.5, 0.5);
  const std::int32_t tet = b.walker.locate(eye);
  montecarlo::PathStats stats;
  for (int i = 0; i < 49; ++i) {
    const glm::dvec3 target(4, 0.27 + 0.46 * (i % 7) / 6.0, 0.27 + 0.46 * (i / 7) / 6.0);
    const glm::dvec3 d = glm::normalize(target - eye);
    const optics::BandSpectrum g = gatherer.trace(eye, d, tet, 1).radiance;
    const optics::BandSpectrum p = b.tracer.sample_radiance(eye, d, tet, 1, stats);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], g[k], 1e-9 * (1 + g[k])) << "ray " << i << " band " << k;
  }
}

TEST(ReferenceRender, SensorIlluminanceInVacuumIsTheDirectOne) {
  BoxScene s = testing::make_box_scene({});
  s.c.lights.push_back(point_light({0.4, 0.6, 0.9}, 50));
  Sensor sensor;
  sensor.name = "floor";
  sensor.lo = {0.1, 0.1, 0.05};
  sensor.hi = {0.9, 0.9, 0.05};
  sensor.resolution = {3, 2};
  const Built b(s);
  const direct::DirectLight direct(b.walker, b.medium, b.lights);
  const SensorResult exact = measure_sensor(sensor, b.walker, &direct, b.bands, 1);
  const ReferenceSensor r = measure_sensor_reference(sensor, b.tracer, b.bands, 32, 7);
  ASSERT_EQ(r.illuminance.size(), exact.illuminance.size());
  for (std::size_t i = 0; i < r.illuminance.size(); ++i) {
    EXPECT_NEAR(r.illuminance[i], exact.illuminance[i], 1e-9 * exact.illuminance[i]) << "point " << i;
    EXPECT_LT(r.std_error[i], 1e-9 * exact.illuminance[i]);
  }
}

TEST(ReferenceRender, ImageDoesNotDependOnThreadCount) {
  testing::BoxSceneOptions o;
  o.extinction = 0.8;
  o.albedo = 0.7;
  o.asymmetry = 0.4;
  BoxScene s = testing::make_box_scene(o);
  s.c.materials[0].reflectance = Rgb(0.5, 0.4, 0.3);
  s.c.lights.push_back(point_light({0.5, 0.5, 0.9}, 30));
  s.c.cameras.push_back(testing::pinhole("cam", {0.1, 0.5, 0.5}, {1, 0.5, 0.5}, 50, 6, 4, 8));
  const Built b(s);
  const CameraModel cam(s.c.cameras[0]);
  const std::int32_t tet = b.walker.locate(cam.settings().position);
  ReferenceOptions ro;
  ro.frame_label = "frame 0";
  omp_set_num_threads(1);
  const ReferenceImage one = render_reference(cam, b.tracer, b.bands, tet, ro, nullptr);
  omp_set_num_threads(2);
  const ReferenceImage two = render_reference(cam, b.tracer, b.bands, tet, ro, nullptr);
  EXPECT_EQ(two.threads, 2);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(one.image.pixel(x, y)[k], two.image.pixel(x, y)[k]);
        EXPECT_EQ(one.std_error.pixel(x, y)[k], two.std_error.pixel(x, y)[k]);
        EXPECT_GT(one.image.pixel(x, y)[k], 0.0);
      }
  EXPECT_EQ(one.stats.vertices, two.stats.vertices);
}

}  // namespace
}  // namespace vst::projection
