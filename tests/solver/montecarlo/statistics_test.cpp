// The estimators' statistics: honest standard errors (z-scores of a known answer over many
// independent seeds have mean ~0 and variance ~1), results independent of the thread count,
// and the throughput figure (paths/s) for the report.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <omp.h>

#include "core/error.h"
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

SurfaceProperties furnace_walls(const mesh::TetMesh& m, double rho, double Le) {
  SurfaceProperties s = SurfaceProperties::black(m.patches.size(), 1);
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    s.reflectance[p] = rho;
    s.emission[p] = Le;
  }
  return s;
}

TEST(Statistics, StandardErrorsAreHonest) {
  // A furnace with an absorbing-scattering medium whose walls and gas are in equilibrium:
  // walls rho = 0.5 emit (1 - rho) B, the gas emits kappa B: L = B everywhere (Kirchhoff).
  const mesh::TetMesh m = box_mesh({3, 3, 3}, glm::dvec3(0), {1, 1, 1}, {}, 0.2);
  const mesh::TetWalker walker(m);
  const double B = 1.0, kappa = 0.8, sigma = 1.2;
  const direct::MediumOptics medium = mct::band_medium(m.num_tets(), {kappa}, {sigma}, {0.5}, {kappa * B});
  const direct::SceneLights lights;
  const PathTracer pt(walker, medium, lights, furnace_walls(m, 0.5, 0.5 * B));
  const int runs = 200, n = 256;
  const double exact = 4 * std::numbers::pi * B;
  double sum = 0, sum2 = 0, m1 = 0, m2 = 0, se2 = 0;
  for (int i = 0; i < runs; ++i) {
    const Estimate e = pt.fluence({{0.4, 0.5, 0.6}, -1, -1}, n, 1000 + std::uint64_t(i));
    ASSERT_GT(e.std_error[0], 0);
    const double z = (e.mean[0] - exact) / e.std_error[0];
    sum += z;
    sum2 += z * z;
    m1 += e.mean[0] - exact;
    m2 += (e.mean[0] - exact) * (e.mean[0] - exact);
    se2 += e.std_error[0] * e.std_error[0];
  }
  const double mean = sum / runs, var = sum2 / runs - mean * mean;
  // The spread of the run means against the mean reported variance: the direct statement that
  // s / sqrt(N) is the error of a mean (relative s.d. of this ratio ~ sqrt(2 / runs) = 0.08).
  const double ratio = (m2 / runs) / (se2 / runs);
  std::printf("z-scores over %d runs of %d samples: mean %.3f, variance %.3f; var(means) / mean(se^2) = %.3f\n", runs, n,
              mean, var, ratio);
  EXPECT_LT(std::abs(mean), 0.25);
  EXPECT_GT(var, 0.75);
  EXPECT_LT(var, 1.3);
  EXPECT_GT(ratio, 0.75);
  EXPECT_LT(ratio, 1.3);
  EXPECT_LT(std::abs(m1 / runs), 3 * std::sqrt(se2 / runs / runs));
}

TEST(Statistics, StandardErrorsAreHonestForLightSampling) {
  // Irradiance under an emitting ceiling (black walls, vacuum): the variance comes from area
  // light sampling and its MIS with cosine sampling; the answer is the exact view factor.
  mesh::TetMesh m = box_mesh({3, 3, 3}, glm::dvec3(0), {1, 1, 1}, {}, 0.2);
  m.patches[std::size_t(mct::patch_with_normal(m, {0, 0, 1}))].region = 0;
  const mesh::TetWalker walker(m);
  const direct::MediumOptics vacuum = direct::MediumOptics::vacuum(1);
  direct::SceneLights lights;
  auto emission = std::make_shared<const lights::SurfaceEmission>(10.0, Rgb(1.0), nullptr, optics::BandSet::grey());
  lights.add(std::make_unique<lights::RectangleEmitter>("ceiling", lights::upright_frame({0, 0, 1}, {1, 1, 1}, {0, 0, -1}),
                                                        emission),
             -1, 0);
  const PathTracer pt(walker, vacuum, lights, SurfaceProperties::black(m.patches.size(), 1));
  const glm::dvec3 x(0.3, 0.6, 0.2);
  const double h = 0.8,
               exact = 10.0 *
      (mct::corner_rectangle_irradiance(0.3, 0.6, h) + mct::corner_rectangle_irradiance(0.7, 0.6, h) +
       mct::corner_rectangle_irradiance(0.3, 0.4, h) + mct::corner_rectangle_irradiance(0.7, 0.4, h));
  const int runs = 300, n = 64;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < runs; ++i) {
    const Estimate e = pt.irradiance({x, -1, -1}, {0, 0, 1}, n, 500 + std::uint64_t(i));
    const double z = (e.mean[0] - exact) / e.std_error[0];
    sum += z;
    sum2 += z * z;
  }
  const double mean = sum / runs, var = sum2 / runs - mean * mean;
  std::printf("light sampling z-scores over %d runs of %d samples: mean %.3f, variance %.3f\n", runs, n, mean, var);
  EXPECT_LT(std::abs(mean), 0.2);
  EXPECT_GT(var, 0.8);
  EXPECT_LT(var, 1.25);
}

TEST(Statistics, ResultsDoNotDependOnThreadCount) {
  const mesh::TetMesh m = box_mesh({4, 4, 4}, glm::dvec3(0), {1, 1, 1}, {}, 0.3);
  const mesh::TetWalker walker(m);
  const direct::MediumOptics medium = mct::band_medium(m.num_tets(), {0.2, 0.4, 0.3}, {1.0, 0.7, 2.0}, {0.3, 0.5, 0.7});
  direct::SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", glm::dvec3(0.5, 0.5, 0.9), 20.0,
                                                  optics::BandSpectrum::from(std::vector<double>{1.0, 0.8, 0.5})));
  SurfaceProperties walls = SurfaceProperties::black(m.patches.size(), 3);
  for (double& r : walls.reflectance) r = 0.5;
  const PathTracer pt(walker, medium, lights, walls);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    std::vector<double> v;
    const Estimate g = pt.fluence({{0.3, 0.3, 0.3}, -1, -1}, 1000, 77);
    const Estimate r = pt.radiance({0.5, 0.2, 0.5}, {0, 1, 0}, -1, 1000, 78);
    for (int b = 0; b < 3; ++b) v.insert(v.end(), {g.mean[b], g.std_error[b], r.mean[b], r.std_error[b]});
    for (const Estimate& e : pt.all_patch_irradiance(64, 79))
      for (int b = 0; b < 3; ++b) v.push_back(e.mean[b]);
    return v;
  };
  const std::vector<double> one = run(1), two = run(2);
  omp_set_num_threads(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i], two[i]) << "value " << i;
}

TEST(Statistics, NonFiniteSampleIsANumericalErrorNamingThePoint) {
  const mesh::TetMesh m = box_mesh({2, 2, 2}, glm::dvec3(0), {1, 1, 1});
  const mesh::TetWalker walker(m);
  const direct::MediumOptics vacuum = direct::MediumOptics::vacuum(1);
  const direct::SceneLights lights;
  SurfaceProperties walls = SurfaceProperties::black(m.patches.size(), 1);
  walls.emission_at = [](std::int32_t, const glm::dvec3&, double* L) { L[0] = std::nan(""); };
  const PathTracer pt(walker, vacuum, lights, walls);
  try {
    pt.fluence({{0.5, 0.5, 0.5}, -1, -1}, 8, 1);
    FAIL() << "expected vst::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Numerical);
    EXPECT_NE(e.message().find("(0.5, 0.5, 0.5)"), std::string::npos) << e.message();
  }
}

TEST(Statistics, Throughput) {
  // A smoky box with a point light and grey walls: the paths/s figure of the report.
  const mesh::TetMesh m = box_mesh({8, 8, 8}, glm::dvec3(0), {4, 4, 3}, {}, 0.2);
  const mesh::TetWalker walker(m);
  const direct::MediumOptics medium = direct::testing::grey_medium(m.num_tets(), 0.3, 0.7, 0.6);
  direct::SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", glm::dvec3(2, 2, 2.8), 100.0, optics::BandSpectrum(1, 1.0)));
  SurfaceProperties walls = SurfaceProperties::black(m.patches.size(), 1);
  for (double& r : walls.reflectance) r = 0.5;
  const PathTracer pt(walker, medium, lights, walls);
  PathStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  const Estimate g = pt.fluence({{1, 1, 1}, -1, -1}, 40000, 5, &stats);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "throughput: %llu paths in %.3f s = %.3g paths/s, %.2f vertices/path, %.3g tet steps/s, "
      "%.3g shadow rays/s, %d threads (G = %.4g +- %.2g lx, %llu capped, %llu lost)\n",
      (unsigned long long)stats.paths, s, double(stats.paths) / s, double(stats.vertices) / double(stats.paths),
      double(stats.tet_steps) / s, double(stats.shadow_rays) / s, omp_get_max_threads(), g.mean[0], g.std_error[0],
      (unsigned long long)stats.capped, (unsigned long long)stats.lost);
  EXPECT_EQ(stats.paths, 40000u);
  EXPECT_EQ(stats.capped, 0u);
  EXPECT_EQ(stats.lost, 0u);
}

}  // namespace
