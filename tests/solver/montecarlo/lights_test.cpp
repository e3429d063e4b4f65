// Light sources in the path tracer: next-event estimation to point lights (exact shadow
// transmittance) and to area lights (sampled, combined with cosine / phase sampling by MIS),
// and the collided-only split.
#include <cmath>
#include <memory>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mesh/field/tet_walker.h"
#include "solver/direct/scene_lights.h"
#include "solver/lights/point_light.h"
#include "solver/lights/surface_emitter.h"
#include "solver/montecarlo/path_tracer.h"
#include "tests/solver/direct/scenes.h"
#include "tests/solver/montecarlo/mc_scene.h"

using namespace vst;
using namespace vst::montecarlo;
using direct::testing::box_mesh;
namespace mct = vst::montecarlo::testing;

namespace {

TEST(PointLight, WallIrradianceInAbsorbingMediumIsExact) {
  const mesh::TetMesh m = box_mesh({4, 4, 4}, glm::dvec3(0), {1, 1, 1}, {}, 0.25);
  const mesh::TetWalker walker(m);
  const double kappa = 0.7, I = 100;
  const direct::MediumOptics medium = direct::testing::grey_medium(m.num_tets(), kappa, 0.0);
  direct::SceneLights lights;
  const glm::dvec3 pl(0.45, 0.55, 0.8);
  lights.add(std::make_unique<lights::PointLight>("bulb", pl, I, optics::BandSpectrum(1, 1.0)));
  const PathTracer pt(walker, medium, lights, SurfaceProperties::black(m.patches.size(), 1));
  for (const glm::dvec3 x : {glm::dvec3(0.5, 0.5, 0.0), glm::dvec3(0.1, 0.8, 0.0), glm::dvec3(0.9, 0.2, 0.0)}) {
    const std::int32_t face = mct::wall_face(m, x);
    ASSERT_GE(face, 0);
    const double r = glm::length(pl - x), cos = pl.z / r;
    const double exact = I * cos * std::exp(-kappa * r) / (r * r);
    const Estimate e = pt.irradiance({x, -1, face}, {0, 0, 1}, 64, 5);
    // Black walls, no scattering: NEE is the whole answer and it is exact.
    EXPECT_NEAR(e.mean[0], exact, 1e-10 * exact);
    EXPECT_LT(e.std_error[0], 1e-10 * exact);
  }
}

// A vacuum box whose whole ceiling is a Lambertian emitter (an area light of region 0).
struct CeilingScene {
  mesh::TetMesh m;
  std::unique_ptr<mesh::TetWalker> walker;
  direct::MediumOptics vacuum = direct::MediumOptics::vacuum(1);
  direct::SceneLights lights;
  double L = 50;

  explicit CeilingScene(double rho) : m(box_mesh({4, 4, 4}, glm::dvec3(0), {1, 1, 1}, {}, 0.2)) {
    const std::int32_t ceiling = mct::patch_with_normal(m, {0, 0, 1});
    m.patches[std::size_t(ceiling)].region = 0;
    walker = std::make_unique<mesh::TetWalker>(m);
    const optics::BandSet bands = optics::BandSet::grey();
    auto emission = std::make_shared<const lights::SurfaceEmission>(L, Rgb(1.0), nullptr, bands);
    const lights::RectangleFrame frame = lights::upright_frame({0, 0, 1}, {1, 1, 1}, {0, 0, -1});
    lights.add(std::make_unique<lights::RectangleEmitter>("ceiling", frame, emission), -1, 0);
    surfaces = SurfaceProperties::black(m.patches.size(), 1);
    for (std::size_t p = 0; p < m.patches.size(); ++p) surfaces.reflectance[p] = rho;
  }
  SurfaceProperties surfaces;
};

TEST(AreaLight, IrradianceBelowAnEmittingCeilingMatchesTheViewFactor) {
  CeilingScene s(0.0);
  const PathTracer pt(*s.walker, s.vacuum, s.lights, s.surfaces);
  const glm::dvec3 x(0.5, 0.5, 0.0);
  const double exact = 4 * s.L * mct::corner_rectangle_irradiance(0.5, 0.5, 1.0);
  const Estimate e = pt.irradiance({x, -1, mct::wall_face(s.m, x)}, {0, 0, 1}, 20000, 7);
  EXPECT_NEAR(e.mean[0], exact, 4.5 * e.std_error[0]) << e.mean[0] << " +- " << e.std_error[0];
  EXPECT_LT(e.std_error[0], 0.01 * exact);
  // Off centre, from an interior point (a sensor): the sum of four corner rectangles.
  const glm::dvec3 y(0.2, 0.7, 0.4);
  const double h = 0.6,
               exact_y = s.L *
      (mct::corner_rectangle_irradiance(0.2, 0.7, h) + mct::corner_rectangle_irradiance(0.8, 0.7, h) +
       mct::corner_rectangle_irradiance(0.2, 0.3, h) + mct::corner_rectangle_irradiance(0.8, 0.3, h));
  const Estimate ey = pt.irradiance({y, -1, -1}, {0, 0, 1}, 20000, 8);
  EXPECT_NEAR(ey.mean[0], exact_y, 4.5 * ey.std_error[0]) << ey.mean[0] << " +- " << ey.std_error[0];
  // Seen directly, the ceiling has its radiance (no light sampling competes at the eye).
  const Estimate r = pt.radiance(y, {0, 0, 1}, -1, 16, 9);
  EXPECT_NEAR(r.mean[0], s.L, 1e-12 * s.L);
}

TEST(AreaLight, CollidedOnlyDropsExactlyTheUncollidedLight) {
  CeilingScene black(0.0);
  PathTracerSettings collided;
  collided.collided_only = true;
  const PathTracer none(*black.walker, black.vacuum, black.lights, black.surfaces, collided);
  const glm::dvec3 x(0.5, 0.5, 0.3);
  // Black walls in vacuum: nothing is ever collided.
  EXPECT_EQ(none.fluence({x, -1, -1}, 256, 3).mean[0], 0.0);
  EXPECT_EQ(none.radiance(x, {0, 0, 1}, -1, 16, 3).mean[0], 0.0);

  // Grey walls: full - collided = the direct irradiance of the ceiling (exact view factor).
  CeilingScene grey(0.6);
  const PathTracer full(*grey.walker, grey.vacuum, grey.lights, grey.surfaces);
  const PathTracer coll(*grey.walker, grey.vacuum, grey.lights, grey.surfaces, collided);
  const glm::dvec3 f(0.5, 0.5, 0.0);
  const direct::ScenePoint p{f, -1, mct::wall_face(grey.m, f)};
  const Estimate ef = full.irradiance(p, {0, 0, 1}, 20000, 4), ec = coll.irradiance(p, {0, 0, 1}, 20000, 5);
  const double direct = 4 * grey.L * mct::corner_rectangle_irradiance(0.5, 0.5, 1.0);
  const double se = std::hypot(ef.std_error[0], ec.std_error[0]);
  EXPECT_NEAR(ef.mean[0] - ec.mean[0], direct, 4.5 * se) << ef.mean[0] << " - " << ec.mean[0] << " +- " << se;
  EXPECT_GT(ec.mean[0], 0.1 * direct);  // interreflection is there
}

TEST(PointLight, FluenceInScatteringMediumHasTheUncollidedPartExactly) {
  // In an infinite-like thin medium the uncollided fluence I T / r^2 is known; collided_only
  // removes it, so full - collided must equal it within the standard errors.
  const mesh::TetMesh m = box_mesh({4, 4, 4}, glm::dvec3(0), {1, 1, 1}, {}, 0.2);
  const mesh::TetWalker walker(m);
  const double kappa = 0.3, sigma = 0.9, I = 10;
  const direct::MediumOptics medium = direct::testing::grey_medium(m.num_tets(), kappa, sigma, 0.7);
  direct::SceneLights lights;
  const glm::dvec3 pl(0.3, 0.4, 0.6), x(0.7, 0.6, 0.4);
  lights.add(std::make_unique<lights::PointLight>("bulb", pl, I, optics::BandSpectrum(1, 1.0)));
  SurfaceProperties walls = SurfaceProperties::black(m.patches.size(), 1);
  for (double& r : walls.reflectance) r = 0.4;
  PathTracerSettings collided;
  collided.collided_only = true;
  const PathTracer full(walker, medium, lights, walls), coll(walker, medium, lights, walls, collided);
  const Estimate gf = full.fluence({x, -1, -1}, 8000, 1), gc = coll.fluence({x, -1, -1}, 8000, 2);
  const double r = glm::length(pl - x), uncollided = I * std::exp(-(kappa + sigma) * r) / (r * r);
  const double se = std::hypot(gf.std_error[0], gc.std_error[0]);
  EXPECT_NEAR(gf.mean[0] - gc.mean[0], uncollided, 4.5 * se);
  EXPECT_GT(gc.mean[0], 0.0);
}

}  // namespace
