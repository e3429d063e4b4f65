// Furnace tests of the path tracer: closed boxes whose exact radiance field is known.
// - vacuum white furnace: every wall emits L_e and reflects rho: L = L_e / (1 - rho) everywhere;
// - medium furnace: black walls emitting L_e around a purely scattering medium (any g, per-band
//   extinction and phase): scattering conserves the isotropic field, L = L_e exactly;
// - absorbing medium, no emission: L(x, -d) = L_e e^{-beta s}, s the wall distance along d.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "mesh/field/tet_walker.h"
#include "solver/direct/scene_lights.h"
#include "solver/montecarlo/path_tracer.h"
#include "tests/solver/direct/scenes.h"
#include "tests/solver/montecarlo/mc_scene.h"

using namespace vst;
using namespace vst::montecarlo;
using direct::testing::box_mesh;
namespace mct = vst::montecarlo::testing;

namespace {

constexpr double kPi = std::numbers::pi;

SurfaceProperties uniform_walls(const mesh::TetMesh& m, const std::vector<double>& rho, const std::vector<double>& Le) {
  const int nb = int(rho.size());
  SurfaceProperties s = SurfaceProperties::black(m.patches.size(), nb);
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    for (int b = 0; b < nb; ++b) {
      s.reflectance[p * std::size_t(nb) + std::size_t(b)] = rho[std::size_t(b)];
      s.emission[p * std::size_t(nb) + std::size_t(b)] = Le[std::size_t(b)];
    }
  return s;
}

void expect_within(const Estimate& e, int b, double exact, double sigmas, const char* what) {
  EXPECT_NEAR(e.mean[b], exact, sigmas * e.std_error[b] + 1e-12 * exact)
      << what << " band " << b << ": " << e.mean[b] << " +- " << e.std_error[b] << " vs " << exact;
}

class WhiteFurnace : public ::testing::TestWithParam<double> {};

TEST_P(WhiteFurnace, VacuumRadianceIsEmissionOverOneMinusRho) {
  const double rho = GetParam(), Le = 2.0;
  const mesh::TetMesh m = box_mesh({3, 3, 3}, glm::dvec3(0), {1, 1.5, 0.8}, {}, 0.2);
  const mesh::TetWalker walker(m);
  const direct::MediumOptics vacuum = direct::MediumOptics::vacuum(1);
  const direct::SceneLights lights;
  const PathTracer pt(walker, vacuum, lights, uniform_walls(m, {rho}, {Le}));
  const double L = Le / (1 - rho);

  const Estimate r = pt.radiance({0.3, 0.4, 0.5}, glm::normalize(glm::dvec3(1, 0.3, -0.2)), -1, 4000, 11);
  expect_within(r, 0, L, 4.5, "radiance");
  EXPECT_LT(r.std_error[0], 0.02 * L);
  const Estimate g = pt.fluence({{0.6, 1.0, 0.2}, -1, -1}, 4000, 12);
  expect_within(g, 0, 4 * kPi * L, 4.5, "fluence");
  const std::int32_t floor = mct::patch_with_normal(m, {0, 0, -1});
  const Estimate e = pt.patch_irradiance(floor, 4000, 13);
  expect_within(e, 0, kPi * L, 4.5, "patch irradiance");
  // A wall point: irradiance from the half space in front of it.
  const glm::dvec3 wp(1.0, 0.7, 0.3);
  const std::int32_t face = mct::wall_face(m, wp);
  ASSERT_GE(face, 0);
  const Estimate ew = pt.irradiance({wp, -1, face}, {-1, 0, 0}, 4000, 14);
  expect_within(ew, 0, kPi * L, 4.5, "wall irradiance");
}

INSTANTIATE_TEST_SUITE_P(Rho, WhiteFurnace, ::testing::Values(0.5, 0.9));

TEST(MediumFurnace, PureScatteringConservesTheIsotropicField) {
  const mesh::TetMesh m = box_mesh({4, 4, 4}, glm::dvec3(0), {1, 1, 1}, {}, 0.3);
  const mesh::TetWalker walker(m);
  const direct::SceneLights lights;
  // Three bands with different extinction and phase: the spectral MIS weights are not 1, the
  // answer is L_e in every band regardless.
  const std::vector<double> Le{1.0, 2.0, 0.5};
  const direct::MediumOptics medium = mct::band_medium(m.num_tets(), {0, 0, 0}, {0.5, 3.0, 8.0}, {0.0, 0.6, -0.4});
  const PathTracer pt(walker, medium, lights, uniform_walls(m, {0, 0, 0}, Le));
  const Estimate r = pt.radiance({0.2, 0.5, 0.5}, {1, 0, 0}, -1, 3000, 21);
  const Estimate g = pt.fluence({{0.7, 0.3, 0.6}, -1, -1}, 3000, 22);
  for (int b = 0; b < 3; ++b) {
    expect_within(r, b, Le[std::size_t(b)], 4.5, "radiance");
    expect_within(g, b, 4 * kPi * Le[std::size_t(b)], 4.5, "fluence");
    EXPECT_LT(r.std_error[b], 0.03 * Le[std::size_t(b)]);
  }
  // One band: every sample is L_e exactly (the collision weight sigma_s / beta is 1).
  const direct::MediumOptics grey = mct::band_medium(m.num_tets(), {0}, {4.0}, {0.85});
  const PathTracer pt1(walker, grey, lights, uniform_walls(m, {0}, {3.0}));
  const Estimate r1 = pt1.radiance({0.5, 0.5, 0.5}, glm::normalize(glm::dvec3(1, 1, 1)), -1, 500, 23);
  EXPECT_NEAR(r1.mean[0], 3.0, 1e-10);
  EXPECT_LT(r1.std_error[0], 1e-10);
}

TEST(MediumFurnace, AbsorbingMediumAttenuatesTheWall) {
  const mesh::TetMesh m = box_mesh({4, 4, 4}, glm::dvec3(0), {1, 1, 1}, {}, 0.3);
  const mesh::TetWalker walker(m);
  const direct::SceneLights lights;
  const std::vector<double> Le{1.0, 1.0, 1.0}, kappa{0.5, 2.0, 6.0};
  const direct::MediumOptics medium = mct::band_medium(m.num_tets(), kappa, {0, 0, 0}, {0, 0, 0});
  const PathTracer pt(walker, medium, lights, uniform_walls(m, {0, 0, 0}, Le));
  const glm::dvec3 x(0.25, 0.5, 0.5), d = glm::normalize(glm::dvec3(1, 0.2, 0.1));
  const double s = 0.75 / d.x;  // distance to the wall x = 1
  const Estimate r = pt.radiance(x, d, -1, 6000, 31);
  for (int b = 0; b < 3; ++b) expect_within(r, b, std::exp(-kappa[std::size_t(b)] * s), 4.5, "attenuated wall");
}

}  // namespace
