// The deterministic projection (view_direct.h, RenderOptions::fixed_pattern) on a small smoky
// corridor-like box with a lamp in view and grey walls: bit-identical images for 1 and 2
// threads and across runs; two anti-aliasing patterns agree to 0.5 % luminance rRMSE away from
// edges; and the image agrees with the stochastic estimator's high-spp mean.
#include <cmath>
#include <cstdio>

#include <omp.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "projection/render.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/light_depth.h"
#include "solver/direct/view_direct.h"
#include "solver/lights/point_light.h"
#include "tests/projection/scene_fixture.h"

namespace vst::projection {
namespace {

using Scene = testing::LitBoxScene;

std::unique_ptr<Scene> make_scene() {
  testing::BoxSceneOptions o;
  o.cells = {10, 4, 4};
  o.size = {4, 1.2, 1.6};
  o.extinction = 0.4;
  o.albedo = 0.75;
  o.asymmetry = 0.5;
  o.node_jitter = 0.2;  // irregular tets
  testing::BoxScene s = testing::make_box_scene(o);
  Material grey;
  grey.name = "grey";
  grey.reflectance = Rgb(0.5);
  const int m = testing::add_material(s, grey);
  testing::set_wall_material(s, 2, 0.0, m);  // floor
  testing::set_wall_material(s, 1, 1.2, m);  // side wall
  testing::set_wall_material(s, 0, 4.0, m);  // end wall
  return testing::make_lit_box_scene(std::move(s), glm::dvec3(1.6, 0.6, 1.3), 8.0);
}

constexpr int kW = 48, kH = 27;

std::vector<double> render_y(const Scene& sc, bool deterministic, int spp, std::uint32_t pattern = 0) {
  Camera c = testing::pinhole("cam", {0.2, 0.6, 0.8}, {4, 0.6, 1.0}, 60, kW, kH, spp);
  CameraModel cam(c);
  RenderOptions ro;
  ro.frame_label = "frame 0";
  if (deterministic) ro.fixed_pattern = pattern;
  RenderResult r =
      render(cam, deterministic ? *sc.deterministic : *sc.stochastic, sc.walker->locate(c.position), ro, nullptr);
  return r.image.luminance(sc.bands);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

TEST(DeterministicView, BitIdenticalForThreadCountsAndRuns) {
  auto sc = make_scene();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<double> one = render_y(*sc, true, 4);
  omp_set_num_threads(2);
  const std::vector<double> two = render_y(*sc, true, 4);
  const std::vector<double> again = render_y(*sc, true, 4);
  omp_set_num_threads(saved);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i], two[i]) << i;
    ASSERT_EQ(two[i], again[i]) << i;
  }
}

TEST(DeterministicView, AntiAliasingPatternsAgreeAwayFromEdgesAndMatchMonteCarlo) {
  auto sc = make_scene();
  const std::vector<double> a = render_y(*sc, true, 4, 0), b = render_y(*sc, true, 4, 1);
  // Away from edges: pixels whose 3 x 3 neighbourhood varies by under 30 % (not a wall edge and
  // not the lamp's core, where the radiance is a steep 1/D peak inside one pixel).
  const std::vector<double> mc = render_y(*sc, false, 64);  // the stochastic estimator's 64-spp image
  double se = 0, sy = 0, smc = 0;
  int n = 0;
  for (int y = 1; y + 1 < kH; ++y)
    for (int x = 1; x + 1 < kW; ++x) {
      const double v = a[std::size_t(y * kW + x)];
      double lo = v, hi = v;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const double u = a[std::size_t((y + dy) * kW + x + dx)];
          lo = std::min(lo, u);
          hi = std::max(hi, u);
        }
      if (hi - lo > 0.3 * v) continue;
      const double e = v - b[std::size_t(y * kW + x)];
      se += e * e;
      sy += v;
      smc += mc[std::size_t(y * kW + x)];
      ++n;
    }
  ASSERT_GT(n, kW * kH / 4);
  const double rrmse = std::sqrt(se / n) / (sy / n);
  // The deterministic image agrees with the stochastic estimator's mean over the same pixels (the
  // lamp's core pixels left out: a 1/D peak inside one pixel is 4 fixed samples' AA error there).
  const double m_det = sy / n, m_mc = smc / n;
  std::printf("whole image: mean Y deterministic %.6g, Monte Carlo %.6g\n", mean(a), mean(mc));
  std::printf("AA patterns 0/1: rRMSE %.3e over %d smooth pixels; mean Y deterministic %.6g, Monte Carlo %.6g (%+.3f %%)\n",
              rrmse, n, m_det, m_mc, 100 * (m_det / m_mc - 1));
  EXPECT_LT(rrmse, 5e-3);
  EXPECT_LT(std::abs(m_det / m_mc - 1), 1e-2);
}

}  // namespace
}  // namespace vst::projection
