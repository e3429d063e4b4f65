// Convergence: the pixel error of single scattering of a point light (the equiangular
// estimator of the direct-light engine, fresh random numbers per sample) falls as spp^-1/2,
// measured over three spp levels against a 1024-spp reference; and thread count does not
// change a single bit of the image.
#include <cmath>
#include <cstdio>

#include <omp.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "projection/render.h"
#include "solver/direct/direct_light.h"
#include "solver/lights/point_light.h"
#include "tests/projection/scene_fixture.h"

namespace vst::projection {
namespace {

using ScatterScene = testing::LitBoxScene;

std::unique_ptr<ScatterScene> make_scene() {
  testing::BoxSceneOptions o;
  o.cells = {6, 3, 3};
  o.size = {2, 1, 1};
  o.extinction = 0.6;
  o.albedo = 0.8;
  // Black walls: the image is the single-scattered beam. The lamp is out of the camera's view:
  // a point light seen through a scattering medium makes the pixel around it an estimator of
  // infinite variance (the in-scatter integral ~ 1/D, D the distance of the ray from the
  // light), which no estimator converges as spp^-1/2 for.
  return testing::make_lit_box_scene(testing::make_box_scene(o), glm::dvec3(0.35, 0.45, 0.9), 100.0);
}

std::vector<double> render_y(const ScatterScene& sc, int spp, std::uint64_t frame_seed = 0) {
  // A narrow view (0.02 deg pixels): the radiance hardly varies inside a pixel, so the error is
  // the single-scatter estimator's own, not that of the (stratified, faster) pixel integral.
  Camera c = testing::pinhole("cam", {0.1, 0.5, 0.5}, {2, 0.5, 0.6}, 0.16, 8, 8, spp);
  CameraModel cam(c);
  RenderOptions ro;
  ro.frame_seed = frame_seed;
  ro.frame_label = "frame 0";
  RenderResult r = render(cam, *sc.stochastic, sc.walker->locate(c.position), ro, nullptr);
  return r.image.luminance(sc.bands);
}

TEST(Convergence, SingleScatteringErrorFallsAsInverseSquareRootOfSamples) {
  auto sc = make_scene();
  const std::vector<double> ref = render_y(*sc, 1024, 99);
  double mean_ref = 0;
  for (double v : ref) mean_ref += v / double(ref.size());
  ASSERT_GT(mean_ref, 0);
  std::vector<double> log_n, log_e;
  for (int spp : {4, 16, 64}) {
    // Average the squared error over the pixels and three independent frames.
    double se = 0;
    int count = 0;
    for (std::uint64_t f = 0; f < 3; ++f) {
      const std::vector<double> y = render_y(*sc, spp, f);
      for (std::size_t i = 0; i < y.size(); ++i, ++count) se += (y[i] - ref[i]) * (y[i] - ref[i]);
    }
    const double rmse = std::sqrt(se / count);
    log_n.push_back(std::log(double(spp)));
    log_e.push_back(std::log(rmse));
  }
  const double slope = (log_e[2] - log_e[0]) / (log_n[2] - log_n[0]);
  std::printf("single-scatter RMSE at 4/16/64 spp: %.4g %.4g %.4g cd/m^2 (mean %.4g), slope %.3f\n", std::exp(log_e[0]),
              std::exp(log_e[1]), std::exp(log_e[2]), mean_ref, slope);
  EXPECT_NEAR(slope, -0.5, 0.12) << "rmse " << std::exp(log_e[0]) << " " << std::exp(log_e[1]) << " " << std::exp(log_e[2])
                                 << " (mean " << mean_ref << ")";
  EXPECT_LT(log_e[1], log_e[0]);
  EXPECT_LT(log_e[2], log_e[1]);
}

// Area of the part of the unit pixel square at (x, y) where g0 + gx px + gy py > 0
// (Sutherland-Hodgman against one half-plane, then the shoelace formula).
double covered_fraction(int x, int y, double g0, double gx, double gy) {
  const glm::dvec2 sq[4] = {{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}};
  std::vector<glm::dvec2> poly;
  auto g = [&](glm::dvec2 p) { return g0 + gx * p.x + gy * p.y; };
  for (int i = 0; i < 4; ++i) {
    const glm::dvec2 a = sq[i], b = sq[(i + 1) % 4];
    const double ga = g(a), gb = g(b);
    if (ga > 0) poly.push_back(a);
    if ((ga > 0) != (gb > 0)) poly.push_back(a + (b - a) * (ga / (ga - gb)));
  }
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    area += a.x * b.y - a.y * b.x;
  }
  return 0.5 * std::abs(area);
}

TEST(Convergence, EdgePixelErrorFallsFasterThanIndependentSampling) {
  // Vacuum, an emitting half-wall (y > 0.5 on x = 1) seen by a rolled camera: the edge crosses
  // the image obliquely. A pixel's exact value is L times the area of the pixel on the lit side
  // of the projected edge (a straight line: rays hit y > 0.5 where d.y - k d.x > 0, linear on
  // the image plane). Stratified (CMJ) samples make the error fall about as spp^-3/4
  // (Mitchell 1996), faster than the spp^-1/2 of independent samples.
  testing::BoxScene s = testing::make_box_scene({});
  Material lit;
  lit.name = "lit";
  lit.luminance = 1.0;
  lit.reflectance = Rgb(0.0);
  testing::add_region(s, "half", {1, 0.5, 0}, {1, 1, 1}, testing::add_material(s, lit));
  const optics::BandSet bands = optics::BandSet::rgb();
  mesh::TetWalker walker(s.file.mesh);
  direct::MediumOptics vacuum = direct::MediumOptics::vacuum(3);
  SurfaceShading surfaces(s.c, s.file, bands);
  GatherScene g;
  g.walker = &walker;
  g.medium = &vacuum;
  g.surfaces = &surfaces;
  Gatherer gatherer(g);
  const glm::dvec3 eye{0.2, 0.43, 0.5};
  const double k = (0.5 - eye.y) / (1 - eye.x);
  std::vector<double> log_n, log_e;
  for (int spp : {4, 16, 64, 256}) {
    Camera c = testing::pinhole("cam", eye, {1, 0.5, 0.5}, 30, 24, 24, spp);
    c.up = {0, 0.35, 1};
    CameraModel cam(c);
    auto gfun = [&](double px, double py) {
      const glm::dvec3 d = cam.ray(px, py).dir;
      return (d.y - k * d.x) / glm::dot(d, cam.forward());
    };
    const double g0 = gfun(0, 0), gx = gfun(1, 0) - g0, gy = gfun(0, 1) - g0;
    double se = 0;
    int count = 0;
    for (std::uint64_t f = 0; f < 4; ++f) {
      RenderOptions ro;
      ro.frame_seed = f;
      ro.frame_label = "frame 0";
      const std::vector<double> y = render(cam, gatherer, walker.locate(eye), ro, nullptr).image.luminance(bands);
      for (int py = 0; py < 24; ++py)
        for (int px = 0; px < 24; ++px) {
          const double exact = covered_fraction(px, py, g0, gx, gy);
          if (exact < 0.02 || exact > 0.98) {
            ASSERT_NEAR(y[std::size_t(py * 24 + px)], exact > 0.5 ? 1.0 : 0.0, 0.25) << px << " " << py;
            continue;
          }
          se += std::pow(y[std::size_t(py * 24 + px)] - exact, 2);
          ++count;
        }
    }
    ASSERT_GT(count, 40);
    log_n.push_back(std::log(double(spp)));
    log_e.push_back(0.5 * std::log(se / count));
  }
  const double slope = (log_e.back() - log_e.front()) / (log_n.back() - log_n.front());
  std::printf("edge-pixel RMSE at 4/16/64/256 spp: %.4g %.4g %.4g %.4g, slope %.3f\n", std::exp(log_e[0]),
              std::exp(log_e[1]), std::exp(log_e[2]), std::exp(log_e[3]), slope);
  EXPECT_LT(slope, -0.62);
  EXPECT_GT(slope, -1.0);
}

TEST(Convergence, ImageDoesNotDependOnThreadCount) {
  auto sc = make_scene();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<double> one = render_y(*sc, 8);
  omp_set_num_threads(3);
  const std::vector<double> three = render_y(*sc, 8);
  omp_set_num_threads(saved);
  ASSERT_EQ(one.size(), three.size());
  for (std::size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], three[i]) << i;
}

}  // namespace
}  // namespace vst::projection
