// Sign verdicts: Jin's estimate equals C/K in homogeneous smoke; a sign seen through absorbing
// smoke of extinction K at distance d has luminance L e^{-K d}; the verdict follows the
// criteria; a textured sign splits into safety and contrast colour.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "projection/render.h"
#include "projection/signs.h"
#include "tests/projection/scene_fixture.h"

namespace vst::projection {
namespace {

struct SignScene {
  testing::BoxScene s;
  int region = -1;
};

// A 4 m x 1 m x 1 m corridor, black walls, a sign of luminance L on the far wall x = 4.
SignScene make_sign_scene(double extinction, double L, const std::filesystem::path& texture = {}) {
  testing::BoxSceneOptions o;
  o.cells = {8, 4, 4};
  o.size = {4, 1, 1};
  o.extinction = extinction;
  SignScene r;
  r.s = testing::make_box_scene(o);
  Material sign;
  sign.name = "sign";
  sign.reflectance = Rgb(0.0);
  sign.luminance = L;
  sign.texture = texture;
  r.region = testing::add_region(r.s, "exit", {4, 0.25, 0.25}, {4, 0.75, 0.75}, testing::add_material(r.s, sign));
  r.s.c.cameras.push_back(testing::pinhole("eye", {0.5, 0.5, 0.5}, {4, 0.5, 0.5}, 20, 48, 48, 4));
  return r;
}

SignVerdict verdict_of(const SignScene& sc, SignInfo* info_out = nullptr) {
  const optics::BandSet bands = optics::BandSet::rgb();
  mesh::TetWalker walker(sc.s.file.mesh);
  SurfaceShading surfaces(sc.s.c, sc.s.file, bands);
  direct::MediumOptics medium = direct::MediumOptics::from_mesh_file(sc.s.file, 0, sc.s.c.medium, bands);
  std::vector<SignInfo> signs = find_signs(sc.s.c, surfaces, sc.s.file.mesh);
  EXPECT_EQ(signs.size(), 1u);
  GatherScene g;
  g.walker = &walker;
  g.medium = &medium;
  g.surfaces = &surfaces;
  Gatherer gatherer(g);
  CameraModel cam(sc.s.c.cameras[0]);
  const std::int32_t tet = walker.locate(cam.settings().position);
  RenderOptions ro;
  ro.frame_label = "frame 0";
  ro.tracked_regions = {signs[0].region};
  RenderResult r = render(cam, gatherer, tet, ro, nullptr);
  SignCriteria k;
  JinEstimate jin = jin_estimate(signs[0], cam.settings().position, tet, walker, medium, bands, k);
  if (info_out) *info_out = signs[0];
  return sign_verdict(signs[0], cam, r.coverage[0], r.image.luminance(bands), jin, VeilingGlare{}, k);
}

TEST(Signs, JinEstimateIsCOverKInHomogeneousSmoke) {
  const double K = 0.4;
  SignScene sc = make_sign_scene(K, 100);
  SignVerdict v = verdict_of(sc);
  EXPECT_NEAR(v.jin.k_mean, K, 1e-12);
  EXPECT_EQ(v.jin.c, 8.0);  // light-emitting
  EXPECT_NEAR(v.jin.s, 8.0 / K, 1e-10);
  EXPECT_NEAR(v.jin.distance, 3.5, 1e-12);
  EXPECT_TRUE(v.jin.within);
  EXPECT_TRUE(v.jin.line_of_sight_clear);
  // FDS's point rule at the eye: S = min(30 m, 3 / K) (FDS's VISIBILITY output).
  EXPECT_NEAR(v.jin.k_local, K, 1e-12);
  EXPECT_NEAR(v.jin.s_fds, 3.0 / K, 1e-10);
  EXPECT_NEAR(verdict_of(make_sign_scene(0.05, 100)).jin.s_fds, 30.0, 1e-12);  // 3 / 0.05 = 60 m, capped

  // Per-band extinction: the luminance-weighted mean (BT.709 weights), and a reflecting sign.
  const optics::BandSet bands = optics::BandSet::rgb();
  mesh::TetWalker walker(sc.s.file.mesh);
  const double kb[3] = {0.2, 0.5, 0.9}, zero[3] = {0, 0, 0};
  direct::MediumOptics m =
      direct::MediumOptics::homogeneous(sc.s.file.mesh.num_tets(), kb, zero, std::vector<optics::PhaseFunction>(3));
  SignInfo info;
  info.centre = {4, 0.5, 0.5};
  info.emitting = false;
  JinEstimate j = jin_estimate(info, {0.5, 0.5, 0.5}, -1, walker, m, bands, SignCriteria{});
  const double kmean = 0.2126 * 0.2 + 0.7152 * 0.5 + 0.0722 * 0.9;
  EXPECT_NEAR(j.k_mean, kmean, 1e-12);
  EXPECT_NEAR(j.s, 3.0 / kmean, 1e-10);
  EXPECT_EQ(j.within, 3.5 <= 3.0 / kmean);
}

TEST(Signs, SignSeenThroughAbsorbingSmokeIsLTimesTransmittance) {
  const double L = 100, K = 0.4, d = 3.5;
  SignScene sc = make_sign_scene(K, L);
  SignVerdict v = verdict_of(sc);
  ASSERT_TRUE(v.in_view);
  EXPECT_GT(v.face_pixels, 100u);
  // Off-axis face rays are at most 1/cos(4.1 deg) - 1 = 0.26 % longer than d.
  EXPECT_NEAR(v.l_face, L * std::exp(-K * d), 0.004 * L * std::exp(-K * d));
  EXPECT_LT(v.l_face, L * std::exp(-K * d));
  EXPECT_EQ(v.l_surround, 0.0);  // black walls, no scattering
  EXPECT_TRUE(std::isinf(v.contrast));
  EXPECT_TRUE(v.visible);
  EXPECT_TRUE(v.legible);  // 24.7 cd/m^2 >= 2 cd/m^2
  EXPECT_GE(v.ring_width, 2);
  EXPECT_GT(v.surround_pixels, v.face_pixels / 2);

  // Dense smoke: 100 e^{-2 * 3.5} = 0.09 cd/m^2 is below the EN 1838 minimum.
  SignVerdict dark = verdict_of(make_sign_scene(2.0, L));
  EXPECT_NEAR(dark.l_face, L * std::exp(-2.0 * d), 0.02 * L * std::exp(-2.0 * d));
  EXPECT_FALSE(dark.legible);
  // Jin's rule still calls it visible (S = 8 / 2 = 4 m >= 3.5 m): the two criteria differ.
  EXPECT_TRUE(dark.jin.within);
}

TEST(Signs, TexturedSignSplitsIntoSafetyAndContrastColour) {
  const std::filesystem::path tex = std::filesystem::path(VST_SHARED_DIR) / "assets" / "exit_sign.png";
  if (!std::filesystem::exists(tex)) GTEST_SKIP() << "no " << tex;
  SignInfo info;
  SignVerdict v = verdict_of(make_sign_scene(-1, 200, tex), &info);
  ASSERT_TRUE(info.textured);
  ASSERT_TRUE(v.in_view);
  EXPECT_GT(v.l_contrast, v.l_safety);
  EXPECT_GT(v.ratio, 2.0);  // the texture's own 5.2 : 1, blurred by pixels straddling both parts
  EXPECT_GT(v.internal_contrast, 0.05);
  EXPECT_TRUE(v.legible);
}

TEST(Signs, VerdictFromSyntheticCoverage) {
  // 10 x 10 image, sign on pixels x, y in 4..5 (fully covered), luminance 50 there, 5 around.
  Camera c = testing::pinhole("eye", {0, 0, 0}, {1, 0, 0}, 40, 10, 10, 4);
  CameraModel cam(c);
  RegionCoverage cov{0, std::vector<std::uint32_t>(100, 0), std::vector<double>(100, 0)};
  std::vector<double> lum(100, 5.0);
  for (int y = 4; y <= 5; ++y)
    for (int x = 4; x <= 5; ++x) {
      cov.hits[std::size_t(y * 10 + x)] = 4;
      cov.emitted_luminance[std::size_t(y * 10 + x)] = 4 * 60.0;
      lum[std::size_t(y * 10 + x)] = 50;
    }
  SignInfo info;
  info.name = "s";
  info.emitting = true;
  SignVerdict v = sign_verdict(info, cam, cov, lum, JinEstimate{}, VeilingGlare{}, SignCriteria{});
  EXPECT_EQ(v.face_pixels, 4u);
  EXPECT_EQ(v.ring_width, 2);
  EXPECT_EQ(v.surround_pixels, 6u * 6u - 4u);
  EXPECT_DOUBLE_EQ(v.l_face, 50);
  EXPECT_DOUBLE_EQ(v.l_surround, 5);
  EXPECT_DOUBLE_EQ(v.contrast, 9);
  EXPECT_TRUE(v.visible && v.legible);
  // Below the contrast threshold: not visible, so an untextured sign is not legible.
  for (double& l : lum) l = 50;
  for (int i : {44, 45, 54, 55}) lum[std::size_t(i)] = 51;
  v = sign_verdict(info, cam, cov, lum, JinEstimate{}, VeilingGlare{}, SignCriteria{});
  EXPECT_NEAR(v.contrast, 0.02, 1e-12);
  EXPECT_FALSE(v.visible);
  EXPECT_FALSE(v.legible);
  // Out of view: no coverage.
  std::fill(cov.hits.begin(), cov.hits.end(), 0u);
  v = sign_verdict(info, cam, cov, lum, JinEstimate{}, VeilingGlare{}, SignCriteria{});
  EXPECT_FALSE(v.in_view);
  EXPECT_FALSE(v.legible);
}

}  // namespace
}  // namespace vst::projection
