// The per-ray single-scatter estimator (DirectLight::in_scatter_path: stratified equiangular
// distances over the whole ray, Kulla & Fajardo 2012) against a 1-D quadrature through a
// two-valued medium, and against the per-segment estimator it replaces (same expectation).
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "mesh/field/tet_walker.h"
#include "solver/direct/direct_light.h"
#include "solver/lights/point_light.h"
#include "solver/optics/phase.h"
#include "tests/solver/direct/scenes.h"

using namespace vst;
using namespace vst::direct;

namespace {

struct Mean {
  double mean = 0, stderr_ = 0;
};
template <class F>
Mean mean_of(int n, F&& f) {
  double sum = 0, sq = 0;
  for (int i = 0; i < n; ++i) {
    const double v = f(std::uint64_t(i) * 7919 + 11);
    sum += v;
    sq += v * v;
  }
  Mean m;
  m.mean = sum / n;
  m.stderr_ = std::sqrt(std::max(0.0, sq / n - m.mean * m.mean) / (n - 1));
  return m;
}

}  // namespace

TEST(ScatterPath, TwoValuedMediumMatchesQuadratureAndPerSegmentSum) {
  const mesh::TetMesh mesh = direct::testing::box_mesh({8, 8, 6}, {0, 0, 0}, {4, 4, 3});
  const mesh::TetWalker walker(mesh);
  // Two media: thin smoke for x < 2, denser and more absorbing beyond (tet centroids).
  const std::size_t nt = mesh.num_tets();
  std::vector<double> kappa(nt), sigma(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    glm::dvec3 c(0);
    for (int i = 0; i < 4; ++i) c += 0.25 * mesh.points[std::size_t(mesh.tets[t][std::size_t(i)])];
    const bool dense = c.x > 2.0;
    kappa[t] = dense ? 0.3 : 0.05;
    sigma[t] = dense ? 0.6 : 0.2;
  }
  const MediumOptics medium(1, kappa, sigma, {optics::PhaseFunction(optics::HenyeyGreensteinPhase(0.5))});
  const glm::dvec3 c(2.1, 1.9, 1.6);
  const double intensity = 200.0;
  SceneLights lights;
  lights.add(std::make_unique<lights::PointLight>("bulb", c, intensity, optics::BandSpectrum(1, 1.0)));
  DirectSettings settings;
  settings.scatter_samples = 4;
  const DirectLight direct(walker, medium, lights, settings);

  const glm::dvec3 o(0.3, 0.1, 1.55), d = glm::normalize(glm::dvec3(1, 1, 0));
  std::vector<PathSegment> path;
  walker.walk(o, d, 1e9, -1, [&](const mesh::RaySegment& s) {
    if (s.t1 > s.t0) path.push_back({s.tet, s.t0, s.t1});
    return true;
  });
  ASSERT_GT(path.size(), 20u);
  const double t_end = path.back().t1;

  // Reference: Simpson in theta (s = Delta + D tan theta, ds / r^2 = dtheta / D), eye
  // transmittance from the walked segments, shadow transmittance by an exact walk.
  std::vector<double> tau0(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    tau0[i] = tau0[i - 1] + medium.extinction(path[i - 1].tet, 0) * (path[i - 1].t1 - path[i - 1].t0);
  const double delta = glm::dot(c - o, d), dist = glm::length(c - (o + delta * d));
  const double ta = std::atan2(-delta, dist), tb = std::atan2(t_end - delta, dist);
  auto f = [&](double theta) {
    const double s = std::clamp(delta + dist * std::tan(theta), 0.0, t_end);
    std::size_t i = 0;
    while (i + 1 < path.size() && path[i].t1 < s) ++i;
    const PathSegment& g = path[i];
    const glm::dvec3 x = o + s * d, v = c - x;
    const double r = glm::length(v);
    const glm::dvec3 wi = v / r;
    const double t_eye = std::exp(-(tau0[i] + medium.extinction(g.tet, 0) * (s - g.t0)));
    const double t_light = direct.transmittance().along(ScenePoint{x, g.tet, -1}, wi, r)[0];
    return t_eye * medium.sigma_s(g.tet, 0) * medium.phase(0).eval(glm::dot(wi, d)) * intensity * t_light / dist;
  };
  const int n = 40000;
  const double h = (tb - ta) / n;
  double ref = f(ta) + f(tb);
  for (int i = 1; i < n; ++i) ref += (i % 2 ? 4.0 : 2.0) * f(ta + i * h);
  ref *= h / 3.0;

  const Mean per_ray = mean_of(4000, [&](std::uint64_t seed) { return direct.in_scatter_path(o, d, path, seed)[0]; });
  const Mean per_seg =
      mean_of(4000, [&](std::uint64_t seed) { return direct.in_scatter_ray(o, d, 1e9, -1, seed).in_scatter[0]; });
  std::printf("reference %.6g, per ray %.6g +- %.2g, per segment %.6g +- %.2g (%zu segments)\n", ref, per_ray.mean,
              per_ray.stderr_, per_seg.mean, per_seg.stderr_, path.size());
  EXPECT_LT(std::abs(per_ray.mean - ref), 0.01 * ref);
  EXPECT_LT(std::abs(per_ray.mean - ref), 4 * per_ray.stderr_ + 1e-3 * ref);
  EXPECT_LT(std::abs(per_ray.mean - per_seg.mean), 4 * std::hypot(per_ray.stderr_, per_seg.stderr_) + 1e-3 * ref);
  // Deterministic in the seed.
  EXPECT_EQ(direct.in_scatter_path(o, d, path, 42)[0], direct.in_scatter_path(o, d, path, 42)[0]);
  // Nothing without scattering, and nothing from an empty path.
  EXPECT_EQ(direct.in_scatter_path(o, d, {}, 1)[0], 0.0);
}
