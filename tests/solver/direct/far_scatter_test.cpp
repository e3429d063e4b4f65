// The far field of single scattering (far_scatter.h): the P2 field against the exact per-node
// field inside far tets, the view integral with the far field against every node exact (a
// point light in a two-valued medium and a spot whose beam edge crosses tets), and the cases
// where it must be off (anisotropic phase function, ratio 0).
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mesh/field/tet_walker.h"
#include "solver/direct/far_scatter.h"
#include "solver/direct/far_surface.h"
#include "solver/direct/light_depth.h"
#include "solver/direct/view_direct.h"
#include "solver/lights/point_light.h"
#include "solver/lights/spot_light.h"
#include "tests/solver/direct/scenes.h"

using namespace vst;
using namespace vst::direct;

namespace {

using direct::testing::walk_path;

MediumOptics two_valued(const mesh::TetMesh& m) {
  std::vector<double> kappa(m.num_tets()), sigma(m.num_tets());
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const bool dense = m.tet_centroid(t).x > 4.0;
    kappa[t] = dense ? 0.2 : 0.05;
    sigma[t] = dense ? 0.5 : 0.2;
  }
  return MediumOptics(1, kappa, sigma, {optics::PhaseFunction()});
}

// An 8 m x 2 m x 2 m box, the two-valued medium, a 100 cd bulb near one end.
struct BulbScene {
  mesh::TetMesh m = direct::testing::box_mesh({24, 6, 6}, {0, 0, 0}, {8, 2, 2});
  mesh::TetWalker walker{m};
  MediumOptics medium = two_valued(m);
  glm::dvec3 c{1.1, 0.9, 1.7};
  SceneLights lights;
  std::unique_ptr<LightDepth> depth;
  BulbScene() {
    lights.add(std::make_unique<lights::PointLight>("bulb", c, 100.0, optics::BandSpectrum(1, 1.0)));
    depth = std::make_unique<LightDepth>(walker, medium, lights);
  }
};

}  // namespace

TEST(FarScatter, P2FieldMatchesTheExactFieldInsideFarTets) {
  const BulbScene sc;
  const mesh::TetMesh& m = sc.m;
  const glm::dvec3 c = sc.c;
  const LightDepth& depth = *sc.depth;
  const FarScatter far(m, sc.medium, sc.lights, depth);
  ASSERT_FALSE(far.empty()) << far.off_reason();
  EXPECT_GT(far.far_pairs(), m.num_tets() / 2);
  EXPECT_GT(far.near_pairs(), 0u);  // the tets around the lamp stay exact
  // Inside each far tet at a few barycentric points: the P2 value against I e^{-g r} / r^2
  // with g interpolated linearly from the vertices (what the exact path uses).
  const double points[3][4] = {{0.25, 0.25, 0.25, 0.25}, {0.7, 0.1, 0.1, 0.1}, {0.05, 0.45, 0.05, 0.45}};
  double worst = 0;
  int checked = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    if (!far.has_field(std::int32_t(t)) || !far.near_nodes(std::int32_t(t)).empty()) continue;
    const auto& tv = m.tets[t];
    for (const auto& l : points) {
      glm::dvec3 x(0);
      double g = 0;
      for (int k = 0; k < 4; ++k) {
        x += l[k] * m.points[std::size_t(tv[std::size_t(k)])];
        g += l[k] * depth.mean_extinction(0, tv[std::size_t(k)])[0];
      }
      const double r = glm::length(c - x);
      const double exact = 100.0 * std::exp(-g * r) / (r * r);
      worst = std::max(worst, std::abs(far.eval(std::int32_t(t), 0, l) / exact - 1));
      ++checked;
    }
  }
  std::printf("P2 far field: %d points in %llu far pairs, worst relative error %.2e\n", checked,
              static_cast<unsigned long long>(far.far_pairs()), worst);
  ASSERT_GT(checked, 1000);
  EXPECT_LT(worst, 3e-3);  // the size rule's delta^3 bound (0.2^3 / 10 ~ 1e-3) with margin
}

TEST(FarScatter, ViewIntegralAgreesWithEveryNodeExact) {
  const mesh::TetMesh m = direct::testing::box_mesh({24, 6, 6}, {0, 0, 0}, {8, 2, 2});
  const mesh::TetWalker walker(m);
  const MediumOptics medium = two_valued(m);
  for (const bool spot : {false, true}) {
    SceneLights lights;
    const glm::dvec3 c(1.1, 0.9, 1.7);
    if (spot)
      lights.add(std::make_unique<lights::SpotLight>("spot", c, glm::normalize(glm::dvec3(1, 0, -0.6)), 300.0, 25.0, 20.0,
                                                     optics::BandSpectrum(1, 1.0)),
                 std::cos(25.0 * 3.14159265358979 / 180.0));
    else
      lights.add(std::make_unique<lights::PointLight>("bulb", c, 100.0, optics::BandSpectrum(1, 1.0)));
    const LightDepth depth(walker, medium, lights);
    const ViewDirect with_far(walker, medium, lights, depth);
    ViewDirectSettings exact_settings;
    exact_settings.far.max_size_ratio = 0;
    const ViewDirect exact(walker, medium, lights, depth, exact_settings);
    ASSERT_TRUE(exact.far_field().empty());
    EXPECT_EQ(exact.far_field().off_reason(), "far_size_ratio = 0");
    ASSERT_FALSE(with_far.far_field().empty());
    double worst = 0;
    for (int i = 0; i < 40; ++i) {
      // Rays from one end down the box, fanned over height and width (some through the beam
      // edge, some close to the lamp).
      const glm::dvec3 o(0.2, 0.2 + 1.6 * (i % 5) / 4.0, 0.2 + 1.6 * (i / 5) / 7.0);
      const glm::dvec3 d = glm::normalize(glm::dvec3(7.6, 1.0 - o.y + 0.3 * std::sin(i), 1.0 - o.z));
      const std::vector<PathSegment> path = walk_path(walker, o, d);
      const double a = with_far.in_scatter_path(o, d, path)[0], b = exact.in_scatter_path(o, d, path)[0];
      if (b > 0) worst = std::max(worst, std::abs(a / b - 1));
    }
    std::printf("%s: far field vs every node exact, worst relative difference over 40 rays %.2e (%llu far, %llu exact pairs)\n",
                spot ? "spot" : "point", worst, static_cast<unsigned long long>(with_far.far_field().far_pairs()),
                static_cast<unsigned long long>(with_far.far_field().near_pairs()));
    // The point light's field is smooth: the P2 error (<= 1e-3 at a point, of either sign
    // along a ray) averages out (measured 1e-5). The spot's smoothstep falloff between 20 and
    // 25 degrees is only C1: tets it crosses pass the centroid check with up to ~1e-3 off
    // elsewhere (measured 1.03e-3 on the worst ray).
    EXPECT_LT(worst, spot ? 2e-3 : 1e-4);
  }
}

TEST(FarScatter, AWeakLightsShadowEdgeJoinsWithinItsShare) {
  // A 1 m block; a 2000 cd lamp above it lights the room, a 5 cd bulb beside it casts the
  // block's shadow across the room. Where the bulb's light is under shadow_share of the
  // tet's total, its shadow edge joins the far field (smooth over the tet): the rays then err
  // by at most that share of their single scattering; alone, the bulb keeps every edge exact.
  const std::vector<direct::testing::Box> block{{{1.5, 1.5, 0.0}, {2.5, 2.5, 1.5}}};
  const mesh::TetMesh m = direct::testing::box_mesh({8, 8, 6}, {0, 0, 0}, {4, 4, 3}, block);
  const mesh::TetWalker walker(m);
  const MediumOptics medium = direct::testing::grey_medium(m.num_tets(), 0.1, 0.3);  // isotropic
  for (const bool with_lamp : {true, false}) {
    SceneLights lights;
    lights.add(std::make_unique<lights::PointLight>("bulb", glm::dvec3(2.0, 3.4, 1.0), 5.0, optics::BandSpectrum(1, 1.0)));
    if (with_lamp)
      lights.add(std::make_unique<lights::PointLight>("lamp", glm::dvec3(0.6, 0.7, 2.6), 2000.0, optics::BandSpectrum(1, 1.0)));
    const LightDepth depth(walker, medium, lights);
    ViewDirectSettings strict, exact_settings;
    strict.far.shadow_share = 0;
    exact_settings.far.max_size_ratio = 0;
    const ViewDirect shared(walker, medium, lights, depth), sharp(walker, medium, lights, depth, strict),
        exact(walker, medium, lights, depth, exact_settings);
    const std::uint64_t joined = shared.far_field().far_pairs() - sharp.far_field().far_pairs();
    double worst = 0;
    for (int i = 0; i < 40; ++i) {
      // Rays across the room behind the block, through the bulb's shadow edges.
      const glm::dvec3 o(0.2 + 3.6 * (i % 8) / 7.0, 0.2, 0.2 + 2.6 * (i / 8) / 4.0);
      const glm::dvec3 d = glm::normalize(glm::dvec3(2.0 - o.x + 0.4 * std::sin(i), 3.6, 1.4 - o.z));
      const std::vector<PathSegment> path = walk_path(walker, o, d);
      const double a = shared.in_scatter_path(o, d, path)[0], b = exact.in_scatter_path(o, d, path)[0];
      if (b > 0) worst = std::max(worst, std::abs(a / b - 1));
    }
    std::printf("%s: %llu weak shadow-edge pairs joined; worst ray vs every node exact %.2e\n",
                with_lamp ? "bulb + lamp" : "bulb alone", static_cast<unsigned long long>(joined), worst);
    if (with_lamp) {
      EXPECT_GT(joined, 0u);
      EXPECT_LT(worst, strict.far.check_tolerance + ViewDirectSettings{}.far.shadow_share);
    } else {
      EXPECT_EQ(joined, 0u);  // the bulb is all the light there is: never weak
      EXPECT_LT(worst, 2e-3);
    }
  }
}

TEST(FarScatter, OffForAnAnisotropicPhaseFunction) {
  const mesh::TetMesh m = direct::testing::box_mesh({8, 4, 4}, {0, 0, 0}, {4, 2, 2});
  const mesh::TetWalker walker(m);
  const MediumOptics medium = direct::testing::grey_medium(m.num_tets(), 0.1, 0.2, 0.6);
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", glm::dvec3(1, 1, 1), 100.0, optics::BandSpectrum(1, 1.0)));
  const LightDepth depth(walker, medium, lights);
  const FarScatter far(m, medium, lights, depth);
  EXPECT_TRUE(far.empty());
  EXPECT_NE(far.off_reason().find("anisotropic"), std::string::npos);
}

TEST(FarSurface, P2WallFieldMatchesTheExactIrradianceOnFarFaces) {
  const BulbScene sc;
  const mesh::TetMesh& m = sc.m;
  const glm::dvec3 c = sc.c;
  const LightDepth& depth = *sc.depth;
  const FarSurface far(m, sc.lights, depth);
  ASSERT_FALSE(far.empty());
  EXPECT_GT(far.far_pairs(), m.boundary_faces.size() / 2);
  const double points[3][3] = {{0.6, 0.2, 0.2}, {0.1, 0.45, 0.45}, {1.0, 0.0, 0.0}};
  double worst = 0;
  int checked = 0;
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    if (!far.has_field(std::int32_t(b)) || !far.near_nodes(std::int32_t(b)).empty()) continue;
    const auto& fv = m.boundary_faces[b];
    const glm::dvec3 n = -m.boundary_face_normal(b);
    for (const auto& mu : points) {
      glm::dvec3 x(0);
      double g = 0;
      for (int k = 0; k < 3; ++k) {
        x += mu[k] * m.points[std::size_t(fv[std::size_t(k)])];
        g += mu[k] * depth.mean_extinction(0, fv[std::size_t(k)])[0];
      }
      const double r = glm::length(c - x);
      const double exact = 100.0 * std::exp(-g * r) * glm::dot(n, (c - x) / r) / (r * r);
      worst = std::max(worst, std::abs(far.eval(std::int32_t(b), 0, mu) / exact - 1));
      ++checked;
    }
  }
  std::printf("P2 wall field: %d points on %llu far (node, face) pairs, worst relative error %.2e\n", checked,
              static_cast<unsigned long long>(far.far_pairs()), worst);
  ASSERT_GT(checked, 300);
  EXPECT_LT(worst, 3e-3);
}
