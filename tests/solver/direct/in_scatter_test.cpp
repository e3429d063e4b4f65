// Single scattering of direct light along view rays against a 1-D quadrature, and the variance
// advantage of equiangular sampling (Kulla & Fajardo 2012).
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mesh/field/tet_walker.h"
#include "solver/direct/direct_light.h"
#include "solver/lights/make_light.h"
#include "solver/lights/point_light.h"
#include "solver/lights/spot_light.h"
#include "solver/optics/phase.h"
#include "tests/solver/direct/scenes.h"

using namespace vst;
using namespace vst::direct;

namespace {

const optics::BandSpectrum kWhite(1, 1.0);

// L = ∫_0^t_end e^{-beta s} sigma_s p(wi . d) I(-wi) e^{-beta r} / r^2 ds, in the variable
// theta (s = Delta + D tan theta), where the integrand is smooth; composite Simpson, 2e5 steps.
double single_scatter_reference(const glm::dvec3& o, const glm::dvec3& d, double t_end, const glm::dvec3& c, double beta,
                                double sigma_s, const optics::PhaseFunction& phase,
                                const std::function<double(const glm::dvec3&)>& intensity) {
  const double delta = glm::dot(c - o, d), dist = glm::length(c - (o + delta * d));
  const double ta = std::atan2(-delta, dist), tb = std::atan2(t_end - delta, dist);
  auto f = [&](double theta) {
    const double s = delta + dist * std::tan(theta);
    const glm::dvec3 x = o + s * d, v = c - x;
    const double r = glm::length(v);
    const glm::dvec3 wi = v / r;
    // ds / r^2 = dtheta / D
    return std::exp(-beta * (s + r)) * sigma_s * phase.eval(glm::dot(wi, d)) * intensity(-wi) / dist;
  };
  const int n = 200000;
  const double h = (tb - ta) / n;
  double sum = f(ta) + f(tb);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(ta + i * h);
  return sum * h / 3.0;
}

struct Stats {
  double mean = 0, variance = 0, stderr_ = 0;
};

Stats estimate(const DirectLight& direct, const glm::dvec3& o, const glm::dvec3& d, int n) {
  double sum = 0, sq = 0;
  for (int i = 0; i < n; ++i) {
    const double v = direct.in_scatter_ray(o, d, 1e9, -1, std::uint64_t(i) * 7919 + 1).in_scatter[0];
    sum += v;
    sq += v * v;
  }
  Stats s;
  s.mean = sum / n;
  s.variance = std::max(0.0, sq / n - s.mean * s.mean) * n / (n - 1);
  s.stderr_ = std::sqrt(s.variance / n);
  return s;
}

struct Chamber {
  mesh::TetMesh mesh = direct::testing::box_mesh({8, 8, 6}, {0, 0, 0}, {4, 4, 3});
  mesh::TetWalker walker{mesh};
};

}  // namespace

class SingleScatter : public ::testing::TestWithParam<double> {};

TEST_P(SingleScatter, PointLightMatchesQuadratureAndEquiangularBeatsUniform) {
  const double g = GetParam(), beta = 0.5, sigma_s = 0.35, intensity = 200.0;
  Chamber ch;
  const MediumOptics medium = direct::testing::grey_medium(ch.mesh.num_tets(), beta - sigma_s, sigma_s, g);
  const glm::dvec3 c(2.1, 1.9, 1.6);
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", c, intensity, kWhite));
  // A ray passing 5 cm from the light: the 1/r^2 peak is narrow.
  const glm::dvec3 o(0.3, 0.1, 1.55), d = glm::normalize(glm::dvec3(1, 1, 0));
  const double t_wall = std::min((4.0 - o.x) / d.x, (4.0 - o.y) / d.y);  // where it leaves the box
  const double ref = single_scatter_reference(o, d, t_wall, c, beta, sigma_s, medium.phase(0),
                                              [&](const glm::dvec3&) { return intensity; });
  DirectSettings equi, uniform;
  uniform.scatter_sampling = ScatterSampling::Uniform;
  const DirectLight de(ch.walker, medium, lights, equi), du(ch.walker, medium, lights, uniform);
  const Stats se = estimate(de, o, d, 4000), su = estimate(du, o, d, 4000);
  EXPECT_LT(std::abs(se.mean - ref), 0.005 * ref) << "equiangular " << se.mean << " reference " << ref;
  EXPECT_LT(std::abs(se.mean - ref), 4 * se.stderr_ + 1e-9 * ref);
  EXPECT_LT(std::abs(su.mean - ref), 5 * su.stderr_);  // unbiased too, only noisier
  const double ratio = su.variance / se.variance;
  RecordProperty("variance_ratio_uniform_over_equiangular", std::to_string(ratio));
  RecordProperty("equiangular_rel_stderr_per_ray", std::to_string(std::sqrt(se.variance) / ref));
  std::printf(
      "g = %.1f: reference %.6g, equiangular %.6g +- %.2g (rel. sd per ray %.3g), uniform %.6g, "
      "variance ratio %.1f\n",
      g, ref, se.mean, se.stderr_, std::sqrt(se.variance) / ref, su.mean, ratio);
  EXPECT_GT(ratio, 30.0);
}

INSTANTIATE_TEST_SUITE_P(IsotropicAndHg, SingleScatter, ::testing::Values(0.0, 0.7),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return std::string(info.param == 0 ? "Isotropic" : "Hg07");
                         });

TEST(SingleScatter, TorchBeamIsClippedToItsCone) {
  const double beta = 0.3, sigma_s = 0.25;
  Chamber ch;
  const MediumOptics medium = direct::testing::grey_medium(ch.mesh.num_tets(), beta - sigma_s, sigma_s, 0.5);
  const glm::dvec3 c(0.5, 2.0, 1.5), axis(1, 0, 0);
  auto spot = [&] { return std::make_unique<lights::SpotLight>("torch", c, axis, 3000.0, 12.0, 8.0, kWhite); };
  const lights::SpotLight probe("probe", c, axis, 3000.0, 12.0, 8.0, kWhite);
  SceneLights clipped, unclipped;
  clipped.add(spot(), std::cos(12.0 * std::numbers::pi / 180));
  unclipped.add(spot());
  const DirectLight dc(ch.walker, medium, clipped), du(ch.walker, medium, unclipped);
  // Seen from the side, the ray crosses the beam 2 m ahead of the torch.
  const glm::dvec3 o(2.5, 0.05, 1.45), d(0, 1, 0);
  const double ref = single_scatter_reference(o, d, 3.95, c, beta, sigma_s, medium.phase(0),
                                              [&](const glm::dvec3& w) { return probe.luminous_intensity(w); });
  const Stats sc = estimate(dc, o, d, 4000), su = estimate(du, o, d, 4000);
  EXPECT_LT(std::abs(sc.mean - ref), 0.005 * ref) << sc.mean << " vs " << ref;
  EXPECT_LT(std::abs(su.mean - ref), 5 * su.stderr_);
  EXPECT_GT(su.variance / sc.variance, 1.5);  // measured 2.2: only the tets the beam's edge crosses gain
  std::printf("torch: reference %.6g, clipped %.6g +- %.2g, unclipped %.6g +- %.2g\n", ref, sc.mean, sc.stderr_, su.mean,
              su.stderr_);
  // A ray that misses the cone sees nothing, exactly.
  EXPECT_EQ(estimate(dc, {2.5, 0.05, 2.9}, d, 50).mean, 0.0);
}

TEST(SingleScatter, EmittingPanelMatchesNestedQuadrature) {
  const double beta = 0.4, sigma_s = 0.3, lum = 500.0, g = 0.4;
  Chamber ch;
  const MediumOptics medium = direct::testing::grey_medium(ch.mesh.num_tets(), beta - sigma_s, sigma_s, g);
  SurfaceRegion region{"panel", {1.5, 1.5, 3.0}, {2.5, 2.0, 3.0}, "glow", {}};
  Material glow;
  glow.luminance = lum;
  SceneLights lights;
  lights.add(lights::make_surface_emitter(region, glow, {0, 0, -1}, optics::BandSet::grey()));
  // A horizontal ray 0.6 m under the panel.
  const glm::dvec3 o(0.2, 1.8, 2.4), d(1, 0, 0);
  const double t_end = 3.8;
  // Reference: Simpson in s (2000 steps) x midpoint 60 x 30 over the panel.
  const optics::PhaseFunction& phase = medium.phase(0);
  auto inner = [&](double s) {
    const glm::dvec3 x = o + s * d;
    double sum = 0;
    const int nu = 60, nv = 30;
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const glm::dvec3 q(1.5 + (i + 0.5) / nu, 1.5 + 0.5 * (j + 0.5) / nv, 3.0), v = q - x;
        const double r = glm::length(v);
        const glm::dvec3 wi = v / r;
        sum += phase.eval(glm::dot(wi, d)) * lum * wi.z * std::exp(-beta * r) / (r * r);
      }
    return sum * 0.5 / (nu * nv) * sigma_s * std::exp(-beta * s);
  };
  const int n = 2000;
  double ref = inner(0) + inner(t_end);
  for (int i = 1; i < n; ++i) ref += (i % 2 ? 4.0 : 2.0) * inner(t_end * i / n);
  ref *= t_end / n / 3.0;
  DirectSettings equi, uniform;
  uniform.scatter_sampling = ScatterSampling::Uniform;
  const DirectLight de(ch.walker, medium, lights, equi), du(ch.walker, medium, lights, uniform);
  const Stats se = estimate(de, o, d, 3000), su = estimate(du, o, d, 3000);
  std::printf("panel: reference %.6g, equiangular %.6g +- %.2g, uniform %.6g +- %.2g\n", ref, se.mean, se.stderr_, su.mean,
              su.stderr_);
  EXPECT_LT(std::abs(se.mean - ref), 0.005 * ref);
  EXPECT_LT(std::abs(se.mean - ref), 4 * se.stderr_ + 1e-4 * ref);
  EXPECT_LT(std::abs(su.mean - ref), 5 * su.stderr_ + 1e-4 * ref);
}

TEST(SingleScatter, VacuumAndNonScatteringMediaGiveZero) {
  Chamber ch;
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", glm::dvec3(2, 2, 1.5), 100.0, kWhite));
  const MediumOptics vacuum = MediumOptics::vacuum(1);
  const MediumOptics absorbing = direct::testing::grey_medium(ch.mesh.num_tets(), 1.0, 0.0);
  for (const MediumOptics* m : {&vacuum, &absorbing}) {
    const DirectLight direct(ch.walker, *m, lights);
    const ViewRay r = direct.in_scatter_ray({0.1, 0.1, 0.1}, {1, 1, 1}, 1e9, -1, 3);
    EXPECT_EQ(r.in_scatter[0], 0.0);
    EXPECT_EQ(r.walk.end, mesh::WalkEnd::Boundary);
  }
  // The ray's transmittance is Beer-Lambert over its chord.
  const DirectLight direct(ch.walker, absorbing, lights);
  const ViewRay r = direct.in_scatter_ray({0.1, 0.1, 0.1}, {1, 1, 1}, 1e9, -1, 3);
  EXPECT_NEAR(r.transmittance[0], std::exp(-2.9 * std::sqrt(3.0)), 1e-12);
}
