// Direct irradiance: point, spot, IES and emitting-rectangle sources, shadows and media.
#include "solver/direct/direct_light.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mesh/field/tet_walker.h"
#include "solver/lights/make_light.h"
#include "solver/lights/point_light.h"
#include "solver/lights/spot_light.h"
#include "tests/solver/direct/scenes.h"

using namespace vst;
using namespace vst::direct;
using direct::testing::box_mesh;
using direct::testing::grey_medium;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const optics::BandSpectrum kWhite(1, 1.0);

// Does the open segment p -> q pass through the open box? (slab test)
bool segment_hits_box(const glm::dvec3& p, const glm::dvec3& q, const mesh::testing::Box& b) {
  double t0 = 0, t1 = 1;
  for (int a = 0; a < 3; ++a) {
    const double d = q[a] - p[a];
    if (std::abs(d) < 1e-300) {
      if (p[a] <= b.lo[a] || p[a] >= b.hi[a]) return false;
      continue;
    }
    double ta = (b.lo[a] - p[a]) / d, tb = (b.hi[a] - p[a]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0 + 1e-9;
}

// The boundary face that contains p (a point on a wall), -1 if none.
std::int32_t boundary_face_at(const mesh::TetMesh& m, const glm::dvec3& p) {
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const auto& f = m.boundary_faces[b];
    const glm::dvec3 a = m.points[std::size_t(f[0])], bb = m.points[std::size_t(f[1])], c = m.points[std::size_t(f[2])];
    const glm::dvec3 n = glm::cross(bb - a, c - a);
    if (std::abs(glm::dot(n, p - a)) > 1e-12 * glm::dot(n, n)) continue;
    if (glm::dot(glm::cross(bb - a, p - a), n) >= 0 && glm::dot(glm::cross(c - bb, p - bb), n) >= 0 &&
        glm::dot(glm::cross(a - c, p - c), n) >= 0)
      return std::int32_t(b);
  }
  return -1;
}

struct Room {
  mesh::testing::Box pillar{{1.5, 1.5, 0.0}, {2.5, 2.5, 1.5}};
  mesh::TetMesh mesh;
  std::unique_ptr<mesh::TetWalker> walker;
  explicit Room(bool with_pillar) {
    mesh = box_mesh({8, 8, 6}, {0, 0, 0}, {4, 4, 3},
                    with_pillar ? std::vector<mesh::testing::Box>{pillar} : std::vector<mesh::testing::Box>{});
    walker = std::make_unique<mesh::TetWalker>(mesh);
  }
};

}  // namespace

TEST(DirectIrradiance, PointLightVacuumIsExactAndPillarBlocks) {
  Room room(true);
  const glm::dvec3 c(2.1, 1.9, 2.7);
  const double intensity = 100.0;
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", c, intensity, kWhite));
  const MediumOptics vacuum = MediumOptics::vacuum(1);
  const DirectLight direct(*room.walker, vacuum, lights);
  mesh::testing::Random rng(11);
  int lit = 0, dark = 0;
  for (int i = 0; i < 400; ++i) {
    const glm::dvec3 p = rng.point_in({{0, 0, 0}, {4, 4, 3}});
    if (p.x > 1.5 && p.x < 2.5 && p.y > 1.5 && p.y < 2.5 && p.z < 1.5) continue;  // inside the pillar
    const glm::dvec3 n = rng.direction();
    const double e = direct.irradiance(ScenePoint{p, -1, -1}, n, 0)[0];
    const glm::dvec3 v = c - p;
    const double r = glm::length(v), cos_t = std::max(0.0, glm::dot(n, v / r));
    if (segment_hits_box(p, c, room.pillar)) {
      EXPECT_EQ(e, 0.0) << "shadowed point " << p.x << " " << p.y << " " << p.z;
      ++dark;
    } else {
      EXPECT_NEAR(e, intensity * cos_t / (r * r), 1e-12 * intensity / (r * r));
      lit += cos_t > 0;
    }
  }
  EXPECT_GT(lit, 100);
  EXPECT_GT(dark, 10);
}

TEST(DirectIrradiance, ShadowEdgeOfThePillarIsSharp) {
  Room room(true);
  const glm::dvec3 c(2.0, 2.0, 2.7);
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", c, 100.0, kWhite));
  const MediumOptics vacuum = MediumOptics::vacuum(1);
  const DirectLight direct(*room.walker, vacuum, lights);
  // The pillar's top edge x = 2.5, z = 1.5 casts its shadow edge on the floor at
  // x = 2 + 0.5 * 2.7 / 1.2 = 3.125.
  const double edge = 2.0 + 0.5 * 2.7 / 1.2;
  for (double dx : {1e-6, 1e-4, 1e-2}) {
    const glm::dvec3 beside(edge + dx, 2.0, 0.0), inside(edge - dx, 2.0, 0.0);
    const std::int32_t fb = boundary_face_at(room.mesh, beside), fi = boundary_face_at(room.mesh, inside);
    ASSERT_GE(fb, 0);
    ASSERT_GE(fi, 0);
    const glm::dvec3 up(0, 0, 1);
    const double r = glm::length(c - beside);
    // Surface points (walks start on their boundary face) and the same points located.
    EXPECT_NEAR(direct.irradiance(ScenePoint{beside, -1, fb}, up, 0)[0], 100.0 * 2.7 / (r * r * r), 1e-12);
    EXPECT_NEAR(direct.irradiance(ScenePoint{beside, -1, -1}, up, 0)[0], 100.0 * 2.7 / (r * r * r), 1e-12);
    EXPECT_EQ(direct.irradiance(ScenePoint{inside, -1, fi}, up, 0)[0], 0.0);
    EXPECT_EQ(direct.irradiance(ScenePoint{inside, -1, -1}, up, 0)[0], 0.0);
  }
}

TEST(DirectIrradiance, AbsorbingMediumMultipliesByBeerLambert) {
  Room room(false);
  const glm::dvec3 c(1.3, 2.2, 2.5);
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", c, 50.0, kWhite));
  const double kappa = 0.6, sigma = 0.3;
  const MediumOptics medium = grey_medium(room.mesh.num_tets(), kappa, sigma);
  const DirectLight direct(*room.walker, medium, lights);
  mesh::testing::Random rng(5);
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 p = rng.point_in({{0, 0, 0}, {4, 4, 3}}), n = rng.direction();
    const glm::dvec3 v = c - p;
    const double r = glm::length(v), cos_t = std::max(0.0, glm::dot(n, v / r));
    const double exact = 50.0 * cos_t * std::exp(-(kappa + sigma) * r) / (r * r);
    EXPECT_NEAR(direct.irradiance(ScenePoint{p, -1, -1}, n, 0)[0], exact, 1e-12 * 50.0 / (r * r));
    // fluence and flux: G = I T / r^2, q = G (p - c) / r
    const IncidentDirect in = direct.incident(ScenePoint{p, -1, -1}, n, 0);
    const double g = 50.0 * std::exp(-(kappa + sigma) * r) / (r * r);
    EXPECT_NEAR(in.fluence[0], g, 1e-12 * g);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(in.flux[std::size_t(a)][0], -g * v[a] / r, 1e-12 * g);
  }
}

TEST(DirectIrradiance, SpotLightCoreAndOutside) {
  Room room(false);
  const glm::dvec3 c(2.0, 2.0, 2.9);
  SceneLights lights;
  lights.add(std::make_unique<lights::SpotLight>("torch", c, glm::dvec3(0, 0, -1), 500.0, 30.0, 20.0, kWhite),
             std::cos(30 * kDeg));
  const MediumOptics vacuum = MediumOptics::vacuum(1);
  const DirectLight direct(*room.walker, vacuum, lights);
  const glm::dvec3 up(0, 0, 1);
  for (double angle : {0.0, 10.0, 19.0, 31.0, 45.0}) {
    const glm::dvec3 p(2.0 + 2.9 * std::tan(angle * kDeg), 2.0, 0.0);
    const double r = glm::length(c - p), cos_t = 2.9 / r;
    const double e = direct.irradiance(ScenePoint{p, -1, boundary_face_at(room.mesh, p)}, up, 0)[0];
    if (angle < 20) {
      EXPECT_NEAR(e, 500.0 * cos_t / (r * r), 1e-12 * 500.0);
    } else {
      EXPECT_EQ(e, 0.0) << angle;
    }
  }
}

TEST(DirectIrradiance, IesDownlightUnderItIsIOverHSquared) {
  Room room(false);
  Light l;
  l.name = "downlight";
  l.type = Light::Type::Ies;
  l.position = {2.0, 2.0, 3.0};  // mounted in the ceiling plane: on the boundary
  l.direction = {0, 0, -1};
  l.up = {1, 0, 0};
  l.file = std::string(VST_SHARED_DIR) + "/assets/downlight_1000lm.ies";
  const optics::BandSet grey = optics::BandSet::grey();
  SceneLights lights;
  lights.add(lights::make_light(l, grey));
  const MediumOptics vacuum = MediumOptics::vacuum(1);
  const DirectLight direct(*room.walker, vacuum, lights);
  const double i0 = 1000.0 / std::numbers::pi;  // file: I(gamma) = (1000/pi) cos gamma, 5 digits
  for (double h : {0.5, 1.5, 3.0}) {
    const glm::dvec3 p(2.0, 2.0, 3.0 - h);
    const ScenePoint x{p, -1, h == 3.0 ? boundary_face_at(room.mesh, p) : -1};
    EXPECT_NEAR(direct.irradiance(x, {0, 0, 1}, 0)[0], i0 / (h * h), 2e-5 * i0 / (h * h)) << h;
  }
  // At a tabulated angle (30 deg) on the floor: E = I(30) cos 30 / r^2.
  const double g = 30 * kDeg, r = 3.0 / std::cos(g);
  const glm::dvec3 p(2.0 + 3.0 * std::tan(g), 2.0, 0.0);
  EXPECT_NEAR(direct.irradiance(ScenePoint{p, -1, boundary_face_at(room.mesh, p)}, {0, 0, 1}, 0)[0],
              i0 * std::cos(g) * std::cos(g) / (r * r), 2e-5 * i0 / (r * r));
}

namespace {
// Siegel & Howell (Thermal Radiation Heat Transfer, view factor catalogue; Howell's C-11):
// differential element parallel to a rectangle a x b at distance c, on the normal through one
// corner: F = 1/(2 pi) [A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + B/sqrt(1+B^2) atan(A/sqrt(1+B^2))].
}  // namespace

TEST(DirectIrradiance, EmittingRectangleMatchesViewFactorAndConverges) {
  Room room(false);
  const optics::BandSet grey = optics::BandSet::grey();
  const SceneLights lights = direct::testing::panel_lights({1.5, 1.7, 3.0}, {2.5, 2.2, 3.0}, 800.0, {0, 0, -1}, grey);
  const MediumOptics vacuum = MediumOptics::vacuum(1);
  const double h = 2.2;
  const glm::dvec3 p(2.0, 1.95, 3.0 - h);
  const double exact = std::numbers::pi * 800.0 * 4 * direct::testing::corner_view_factor(0.5, 0.25, h);
  double previous = 1e300;
  for (int n : {16, 64, 256, 1024}) {
    DirectSettings s;
    s.area_samples = n;
    const DirectLight direct(*room.walker, vacuum, lights, s);
    const double e = direct.irradiance(ScenePoint{p, -1, -1}, {0, 0, 1}, 0)[0];
    // Deterministic cells (emitter_cells.h): the seed changes nothing.
    EXPECT_EQ(direct.irradiance(ScenePoint{p, -1, -1}, {0, 0, 1}, 12345)[0], e);
    const double err = std::abs(e - exact) / exact;
    // The midpoint rule over the cells: error ~ (cell / distance)^2, so ~ 1/n; measured
    // 2.4e-3 at 16 cells, falling 4x per 4x cells.
    EXPECT_LT(err, 0.05 / n) << n;
    EXPECT_LT(err, 0.3 * previous) << n;
    previous = err;
    std::printf("emitting rectangle: %4d cells, relative error %.2e\n", n, err);
  }
}

TEST(DirectIrradiance, EmittingRectangleRefinesNearAReceiver) {
  // A point 2 cm under the middle of a 1 m x 0.5 m panel: E tends to pi L (the panel fills
  // the hemisphere) and 4 x 4 plain nodes would be far off (the nearest 8 cm away gives
  // L A_c / r^2 = 4.9 L); the refined cells stay within 1 %.
  Room room(false);
  const optics::BandSet grey = optics::BandSet::grey();
  const SceneLights lights = direct::testing::panel_lights({1.5, 1.7, 3.0}, {2.5, 2.2, 3.0}, 800.0, {0, 0, -1}, grey);
  const MediumOptics vacuum = MediumOptics::vacuum(1);
  const double h = 0.02;
  const double exact = std::numbers::pi * 800.0 * 4 * direct::testing::corner_view_factor(0.5, 0.25, h);
  const DirectLight direct(*room.walker, vacuum, lights, DirectSettings{});
  const double e = direct.irradiance(ScenePoint{glm::dvec3(2.0, 1.95, 3.0 - h), -1, -1}, {0, 0, 1}, 0)[0];
  EXPECT_NEAR(e / exact, 1.0, 1e-2);
}

TEST(SceneLights, FromCaseTakesEmitterSideFromPatches) {
  Room room(false);
  Case c;
  Light bulb;
  bulb.name = "bulb";
  bulb.position = {1, 1, 1};
  bulb.intensity = 10;
  c.lights.push_back(bulb);
  Material glow;
  glow.name = "glow";
  glow.luminance = 100;
  Material dull;
  dull.name = "dull";
  c.materials = {glow, dull};
  SurfaceRegion on_ceiling{"sign", {1, 1, 3}, {2, 1.5, 3}, "glow", {}};
  SurfaceRegion nowhere{"ghost", {1, 1, 7}, {2, 1.5, 7}, "glow", {}};
  SurfaceRegion dark{"door", {0, 1, 0}, {0, 2, 2}, "dull", {}};
  c.surfaces = {on_ceiling, nowhere, dark};
  for (auto& p : room.mesh.patches)
    if (p.normal.z > 0.5) p.region = 0;  // the ceiling patch holds the sign
  const SceneLights lights = SceneLights::from_case(c, optics::BandSet::grey(), room.mesh);
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0].kind, SceneLight::Kind::Point);
  ASSERT_EQ(lights[1].kind, SceneLight::Kind::Area);
  EXPECT_EQ(lights[1].area->normal(), glm::dvec3(0, 0, -1));
  EXPECT_EQ(lights[1].region, 0);
  ASSERT_EQ(lights.left_out().size(), 1u);
  EXPECT_NE(lights.left_out()[0].find("ghost"), std::string::npos);
  EXPECT_NEAR(lights.luminous_flux(), 4 * std::numbers::pi * 10 + std::numbers::pi * 100 * 0.5, 1e-9);
}
