// First-collision source per tet, patch irradiance, energy balance and thread-count independence.
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <omp.h>

#include "mesh/field/tet_walker.h"
#include "solver/direct/direct_light.h"
#include "solver/lights/make_light.h"
#include "solver/lights/point_light.h"
#include "solver/lights/spot_light.h"
#include "tests/solver/direct/scenes.h"

using namespace vst;
using namespace vst::direct;
using direct::testing::box_mesh;
using direct::testing::grey_medium;

namespace {

const optics::BandSpectrum kWhite(1, 1.0);

// F(y) = ∫_0^L T dr along the ray c -> y (L = |y - c|).
using RadialIntegral = std::function<double(const glm::dvec3& c, const glm::dvec3& y)>;

RadialIntegral homogeneous(double beta) {
  return [beta](const glm::dvec3& c, const glm::dvec3& y) {
    const double l = glm::length(y - c), bl = beta * l;
    return bl > 1e-8 ? -std::expm1(-bl) / beta : l;
  };
}

// ∫ over the triangle of F(y) / L^3 dA, adaptive 4-split with a collapsed 5 x 5 Gauss-Legendre
// rule on each piece.
double triangle_integral(const glm::dvec3& c, const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                         const RadialIntegral& f, int depth = 0) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  auto g = [&](const glm::dvec3& y) {
    const double l = glm::length(y - c);
    return f(c, y) / (l * l * l);
  };
  auto rule = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& d) {
    const double area = 0.5 * glm::length(glm::cross(b - a, d - a));
    double s = 0;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        const double u = 0.5 * (1 + x[i]), v = (1 - u) * 0.5 * (1 + x[j]);
        s += w[i] * w[j] * 0.25 * (1 - u) * g(a + u * (b - a) + v * (d - a));
      }
    return 2 * area * s;
  };
  const glm::dvec3 m01 = 0.5 * (p0 + p1), m12 = 0.5 * (p1 + p2), m20 = 0.5 * (p2 + p0);
  const double whole = rule(p0, p1, p2);
  const double parts = rule(p0, m01, m20) + rule(m01, p1, m12) + rule(m20, m12, p2) + rule(m01, m12, m20);
  if (depth >= 10 || std::abs(whole - parts) <= 1e-11 * std::abs(parts)) return parts;
  return triangle_integral(c, p0, m01, m20, f, depth + 1) + triangle_integral(c, m01, p1, m12, f, depth + 1) +
      triangle_integral(c, m20, m12, p2, f, depth + 1) + triangle_integral(c, m01, m12, m20, f, depth + 1);
}

// Reference ∫_tet T / r^2 dV about c: signed cones from c over the four faces (the radial
// integral F analytic), cone(face) = delta ∫_face F / L^3 dA. An independent construction from
// the library's (planar adaptive cubature of the exact F, no interpolation, no polar map).
double tet_reference(const mesh::TetMesh& m, std::size_t t, const glm::dvec3& c, const RadialIntegral& f) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const auto fv = m.tet_face(t, i);
    const glm::dvec3 a = m.points[std::size_t(fv[0])], b = m.points[std::size_t(fv[1])], d = m.points[std::size_t(fv[2])];
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, d - a));  // out of the tet
    const double delta = glm::dot(n, a - c);                        // > 0: c on the inner side
    if (std::abs(delta) < 1e-14) continue;
    sum += delta * triangle_integral(c, a, b, d, f);  // signed: delta carries the sign
  }
  return sum;
}

struct Cube {
  mesh::TetMesh mesh;
  std::unique_ptr<mesh::TetWalker> walker;
  Cube(int cells, double jitter) {
    mesh = box_mesh({cells, cells, cells}, {0, 0, 0}, {1.2, 1.2, 1.2}, {}, jitter, 3);
    walker = std::make_unique<mesh::TetWalker>(mesh);
  }
};

}  // namespace

struct SourceCase {
  glm::dvec3 light;
  double jitter;
};

class FirstCollision : public ::testing::TestWithParam<SourceCase> {};

std::string source_case_name(const ::testing::TestParamInfo<SourceCase>& info) {
  static const char* names[] = {"InsideATet", "OnAVertex", "OnAnEdge"};
  return names[info.index];
}

TEST_P(FirstCollision, TetMeansMatchTheExactVolumeIntegral) {
  const auto [c, jitter] = GetParam();
  Cube box(6, jitter);
  const double kappa = 0.8, sigma_s = 0.4, beta = kappa + sigma_s, intensity = 10.0;
  const MediumOptics medium = grey_medium(box.mesh.num_tets(), kappa, sigma_s);
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", c, intensity, kWhite));
  const DirectLight direct(*box.walker, medium, lights);
  const TetDirect src = direct.tet_source();
  double worst_near = 0, worst_far = 0, sum_sq = 0, sum_ref = 0, sum_got = 0;
  for (std::size_t t = 0; t < box.mesh.num_tets(); ++t) {
    const double v = box.mesh.tet_volume(t);
    const double ref = sigma_s * intensity * tet_reference(box.mesh, t, c, homogeneous(beta)) / v;
    const double got = src.source(t, 0);
    const double err = std::abs(got - ref) / ref;
    glm::dvec3 centroid = box.mesh.tet_centroid(t);
    double radius = 0;
    for (int i = 0; i < 4; ++i)
      radius = std::max(radius, glm::length(box.mesh.points[std::size_t(box.mesh.tets[t][i])] - centroid));
    (glm::length(c - centroid) < 3 * radius ? worst_near : worst_far) =
        std::max(glm::length(c - centroid) < 3 * radius ? worst_near : worst_far, err);
    sum_sq += (got - ref) * (got - ref) * v;
    sum_ref += ref * v;
    sum_got += got * v;
    EXPECT_NEAR(src.fluence(t, 0) * sigma_s, got, 1e-12 * got);
    EXPECT_NEAR(src.absorbed(t, 0), beta * src.fluence(t, 0) * v, 1e-12 * src.absorbed(t, 0));
  }
  std::printf("light (%.2f %.2f %.2f): worst rel. error near-field tets %.2e, far tets %.2e, total %.2e\n", c.x, c.y, c.z,
              worst_near, worst_far, std::abs(sum_got - sum_ref) / sum_ref);
  RecordProperty("worst_near", std::to_string(worst_near));
  RecordProperty("worst_far", std::to_string(worst_far));
  // Stated errors: near-field rule (cones in polar form, homogeneous medium exact) 1e-7; far
  // tets (4-point degree-2 rule, centroid beyond 3 radii) 3e-3; the domain total 1e-4.
  EXPECT_LT(worst_near, 1e-7);
  EXPECT_LT(worst_far, 3e-3);
  EXPECT_LT(std::abs(sum_got - sum_ref), 1e-4 * sum_ref);
}

INSTANTIATE_TEST_SUITE_P(Lights, FirstCollision,
                         ::testing::Values(SourceCase{{0.53, 0.47, 0.61}, 0.2},  // inside a jittered tet
                                           SourceCase{{0.6, 0.6, 0.6}, 0.0},     // on a mesh vertex
                                           SourceCase{{0.5, 0.3, 0.4}, 0.0}),    // on an edge / face
                         source_case_name);

TEST(FirstCollision, TwoMediaAcrossThePlaneNearTheLight) {
  // beta1 for x < 0.6, beta2 beyond (a node plane); the light 7 cm from it.
  Cube box(6, 0.0);
  const double b1 = 0.5, b2 = 3.0, x0 = 0.6, intensity = 10.0;
  std::vector<double> k(box.mesh.num_tets()), sg(box.mesh.num_tets(), 0.0);
  for (std::size_t t = 0; t < k.size(); ++t) k[t] = box.mesh.tet_centroid(t).x < x0 ? b1 : b2;
  const MediumOptics medium(1, k, sg, {optics::PhaseFunction()});
  const glm::dvec3 c(0.53, 0.47, 0.61);
  const RadialIntegral two = [&](const glm::dvec3& from, const glm::dvec3& y) {
    const glm::dvec3 v = y - from;
    const double l = glm::length(v), rx = v.x > 0 ? (x0 - from.x) / v.x * l : 1e300;
    auto part = [](double beta, double len) { return -std::expm1(-beta * len) / beta; };
    if (rx >= l) return part(b1, l);
    return part(b1, rx) + std::exp(-b1 * rx) * part(b2, l - rx);
  };
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", c, intensity, kWhite));
  const TetDirect src = DirectLight(*box.walker, medium, lights).tet_source();
  double worst_near = 0, worst_far = 0, worst_same_medium = 0;
  for (std::size_t t = 0; t < box.mesh.num_tets(); ++t) {
    const double ref = intensity * tet_reference(box.mesh, t, c, two) / box.mesh.tet_volume(t);
    const double err = std::abs(src.fluence(t, 0) - ref) / ref;
    const glm::dvec3 centroid = box.mesh.tet_centroid(t);
    double radius = 0;
    for (int i = 0; i < 4; ++i)
      radius = std::max(radius, glm::length(box.mesh.points[std::size_t(box.mesh.tets[t][i])] - centroid));
    const bool near = glm::length(c - centroid) < 3 * radius;
    double& worst = near ? worst_near : worst_far;
    worst = std::max(worst, err);
    // Near tets whose every vertex lies at x <= 0.6 - 0.2: rays from the light stay in beta1.
    bool same = near;
    for (int i = 0; i < 4; ++i) same = same && box.mesh.points[std::size_t(box.mesh.tets[t][i])].x <= x0 - 0.2 + 1e-12;
    if (same) worst_same_medium = std::max(worst_same_medium, err);
  }
  std::printf("two media: worst rel. error near-field tets %.2e (in the light's medium %.2e), far tets %.2e\n", worst_near,
              worst_same_medium, worst_far);
  // Stated for this extreme jump (beta x6 at 7 cm from the light, tets up to tau ~ 1): 5e-2 in
  // the near-field tets across the jump (the quadratic fit of the transmittance ratio over a
  // face), 1e-2 in the far tets (degree-5 rule where tau > 0.5); the tets in the light's own
  // medium stay exact (1e-7).
  EXPECT_LT(worst_near, 5e-2);
  EXPECT_LT(worst_far, 1e-2);
  EXPECT_LT(worst_same_medium, 1e-7);
}

TEST(FirstCollision, FluxPointsAwayFromTheLight) {
  Cube box(6, 0.2);
  const MediumOptics medium = grey_medium(box.mesh.num_tets(), 0.3, 0.3);
  const glm::dvec3 c(0.31, 0.52, 0.77);
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", c, 10.0, kWhite));
  const TetDirect src = DirectLight(*box.walker, medium, lights).tet_source();
  for (std::size_t t = 0; t < box.mesh.num_tets(); t += 7) {
    const glm::dvec3 q(src.flux[t * 3], src.flux[t * 3 + 1], src.flux[t * 3 + 2]);
    const glm::dvec3 away = glm::normalize(box.mesh.tet_centroid(t) - c);
    const double dist = glm::length(box.mesh.tet_centroid(t) - c);
    if (dist < 0.3) continue;
    // The mean of radial vectors: along the mean radial direction, |q| <= G (to the 3e-3 of the
    // far-tet rule), close to G away from the light.
    EXPECT_GT(glm::dot(q, away), 0.99 * glm::length(q));
    EXPECT_LE(glm::length(q), src.fluence(t, 0) * (1 + 3e-3));
    EXPECT_GT(glm::length(q), 0.95 * src.fluence(t, 0));
  }
}

TEST(EnergyBalance, ClosedBlackBoxWithIsotropicPointLight) {
  Cube box(6, 0.2);
  const double intensity = 25.0, flux = 4 * std::numbers::pi * intensity;
  for (double beta : {0.0, 1.0, 4.0, 20.0, 200.0}) {
    const MediumOptics medium =
        beta == 0 ? MediumOptics::vacuum(1) : grey_medium(box.mesh.num_tets(), 0.5 * beta, 0.5 * beta);
    SceneLights lights;
    lights.add(std::make_unique<lights::PointLight>("bulb", glm::dvec3(0.43, 0.52, 0.55), intensity, kWhite));
    const DirectLight direct(*box.walker, medium, lights);
    const PatchDirect walls = direct.patch_irradiance();
    const TetDirect tets = direct.tet_source();
    double on_walls = 0, in_medium = 0;
    for (std::size_t p = 0; p < box.mesh.patches.size(); ++p) on_walls += walls.irradiance(p, 0) * box.mesh.patches[p].area;
    for (std::size_t t = 0; t < box.mesh.num_tets(); ++t) in_medium += tets.absorbed(t, 0);
    const double imbalance = (on_walls + in_medium - flux) / flux;
    std::printf("beta %.1f: walls %.6f, medium %.6f of the flux, imbalance %.2e\n", beta, on_walls / flux, in_medium / flux,
                imbalance);
    // Stated: |imbalance| < 1e-3 (measured 3.4e-4: the jittered 4-point patch quadrature; the
    // tet integrals are exact to 1e-10 near the light and ~1e-3 per tet far from it).
    EXPECT_LT(std::abs(imbalance), 1e-3) << beta;
  }
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalResults) {
  Cube box(5, 0.2);
  const MediumOptics medium = grey_medium(box.mesh.num_tets(), 0.4, 0.6, 0.5);
  const optics::BandSet grey = optics::BandSet::grey();
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", glm::dvec3(0.4, 0.5, 0.6), 10.0, kWhite));
  lights.add(std::make_unique<lights::SpotLight>("torch", glm::dvec3(0.1, 0.6, 0.6), glm::dvec3(1, 0, 0), 300.0, 20.0, 15.0,
                                                 kWhite),
             std::cos(20 * std::numbers::pi / 180));
  SurfaceRegion region{"panel", {0.3, 0.3, 1.2}, {0.9, 0.7, 1.2}, "glow", {}};
  Material glow;
  glow.luminance = 300;
  lights.add(lights::make_surface_emitter(region, glow, {0, 0, -1}, grey));
  const DirectLight direct(*box.walker, medium, lights);
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const TetDirect t1 = direct.tet_source();
  const PatchDirect p1 = direct.patch_irradiance();
  omp_set_num_threads(2);
  const TetDirect t2 = direct.tet_source();
  const PatchDirect p2 = direct.patch_irradiance();
  omp_set_num_threads(before);
  EXPECT_EQ(t1.fluence.values, t2.fluence.values);
  EXPECT_EQ(t1.flux, t2.flux);
  EXPECT_EQ(p1.irradiance.values, p2.irradiance.values);
  double total = 0;
  for (double v : p1.irradiance.values) total += v;
  EXPECT_GT(total, 0.0);
}
