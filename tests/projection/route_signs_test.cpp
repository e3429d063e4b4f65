// Sign guidance along escape routes (projection/route_signs.h, issue 18): a sign of luminance L
// seen through vacuum is L exactly; through an absorbing medium of extinction kappa each sight
// line sees L e^{-kappa d} (Beer-Lambert); a wall between eye and sign hides it; EN 1838's
// viewing distance Z h separates internally and externally lit signs; the route verdict and the
// camera verdict agree on one scene and eye; over frames of growing smoke the far points lose
// their guidance first and metrics.json says when.
#include <cmath>
#include <filesystem>
#include <sstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "projection/json.h"
#include "projection/projection_stage.h"
#include "projection/render.h"
#include "projection/route_signs.h"
#include "tests/projection/scene_fixture.h"
#include "tests/projection/test_files.h"

namespace vst::projection {
namespace {

constexpr double kL = 100;  // cd/m^2, the sign's emitted luminance

// A 6 m x 1 m x 2 m corridor of black walls, a plain sign (0.5 m x 0.5 m, centre z 1.5) on the
// end wall x = 6, a route along y = 0.5 from x = 0.5 to 4.5 (stations every metre), eye 1.5 m.
testing::BoxScene corridor(double extinction, std::vector<mesh::testing::Box> walls = {}) {
  testing::BoxSceneOptions o;
  o.cells = {24, 4, 8};
  o.size = {6, 1, 2};
  o.extinction = extinction;
  o.obstructions = std::move(walls);
  testing::BoxScene s = testing::make_box_scene(o);
  Material m;
  m.name = "sign";
  m.reflectance = Rgb(0.0);
  m.luminance = kL;
  testing::add_region(s, "sign_face", {6, 0.25, 1.25}, {6, 0.75, 1.75}, testing::add_material(s, m));
  Route r;
  r.name = "corridor";
  r.exit = "door";
  r.points = {{0.5, 0.5, 0}, {4.5, 0.5, 0}};
  r.width = 1;
  r.spacing = 1;
  s.c.routes.push_back(r);
  Sign sign;
  sign.name = "exit";
  sign.region = "sign_face";
  sign.exit = "door";
  s.c.signs.push_back(sign);
  s.c.rules.eye_height = 1.5;
  return s;
}

// The scene's pieces for RouteGuidance, without the stage.
struct Study {
  explicit Study(const testing::BoxScene& s)
      : walker(s.file.mesh),
        surfaces(s.c, s.file, bands),
        medium(direct::MediumOptics::from_mesh_file(s.file, 0, s.c.medium, bands)) {
    signs = find_signs(s.c, surfaces, s.file.mesh);
    guidance.emplace(s.c, s.file.mesh, surfaces, walker, signs, notes);
    scene.walker = &walker;
    scene.medium = &medium;
    scene.surfaces = &surfaces;
  }
  GuidanceFrame evaluate() const { return guidance->evaluate(scene, bands, SignCriteria{}, 0, 0.0, "frame 0"); }

  optics::BandSet bands = optics::BandSet::rgb();
  mesh::TetWalker walker;
  SurfaceShading surfaces;
  direct::MediumOptics medium;
  std::vector<SignInfo> signs;
  std::vector<std::string> notes;
  std::optional<RouteGuidance> guidance;
  GatherScene scene;
};

TEST(RouteSigns, InClearAirTheSignIsSeenAtItsEmittedLuminance) {
  const testing::BoxScene s = corridor(-1);
  const Study st(s);
  ASSERT_EQ(st.guidance->points().size(), 5u);  // x = 0.5 .. 4.5, every metre
  const GuidanceFrame f = st.evaluate();
  for (std::size_t i = 0; i < f.sights.size(); ++i) {
    ASSERT_EQ(f.sights[i].size(), 1u);
    const SignSight& v = f.sights[i][0];
    EXPECT_TRUE(v.line_of_sight);
    EXPECT_NEAR(v.seen.l_face, kL, 1e-9 * kL);
    EXPECT_NEAR(v.seen.l_safety, kL, 1e-9 * kL);
    EXPECT_EQ(v.seen.l_surround, 0.0);  // black walls, nothing lit
    EXPECT_TRUE(std::isinf(v.judged.contrast));
    EXPECT_TRUE(v.visible && v.legible && v.within_distance);
    EXPECT_NEAR(v.distance, 6 - st.guidance->points()[i].eye.x, 1e-12);
    EXPECT_NEAR(st.guidance->points()[i].eye.z, 1.5, 1e-12);
    EXPECT_TRUE(f.guided[i]);
  }
  EXPECT_EQ(f.guided_fraction, 1.0);
  // The sign's default pictogram height is its smaller side: d = 200 x 0.5 m.
  EXPECT_DOUBLE_EQ(st.guidance->signs()[0].max_distance, 100.0);
}

TEST(RouteSigns, AnAbsorbingMediumGivesBeerLambertAlongEachSightLine) {
  const double kappa = 0.5;
  const testing::BoxScene s = corridor(kappa);
  const Study st(s);
  const GuidanceFrame f = st.evaluate();
  const GuideSign& sign = st.guidance->signs()[0];
  ASSERT_FALSE(sign.safety.empty());
  for (std::size_t i = 0; i < f.sights.size(); ++i) {
    const glm::dvec3 eye = st.guidance->points()[i].eye;
    double expected = 0;
    for (const glm::dvec3& x : sign.safety) expected += kL * std::exp(-kappa * glm::length(x - eye));
    expected /= double(sign.safety.size());
    EXPECT_NEAR(f.sights[i][0].seen.l_face, expected, 1e-9 * expected);
    // Jin's S = 8 / kappa and FDS's 3 / kappa at the eye, as jin_estimate gives them.
    EXPECT_NEAR(f.sights[i][0].jin.s, 8 / kappa, 1e-9);
    EXPECT_NEAR(f.sights[i][0].jin.s_fds, 3 / kappa, 1e-9);
  }
  // Dense smoke: 100 e^{-2 x 1.5} = 5 cd/m^2 at the nearest point (legible), far below 2 cd/m^2
  // at the others.
  const testing::BoxScene dense = corridor(2.0);
  const GuidanceFrame g = Study(dense).evaluate();
  EXPECT_TRUE(g.sights[4][0].legible);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(g.sights[i][0].seen.l_safety, 2.0);
    EXPECT_TRUE(g.sights[i][0].line_of_sight);
    EXPECT_FALSE(g.sights[i][0].legible);
    EXPECT_FALSE(g.guided[i]);
  }
  EXPECT_DOUBLE_EQ(g.guided_fraction, 0.2);
}

TEST(RouteSigns, AWallBetweenEyeAndSignHidesIt) {
  // A full-height partition x 1.75 .. 2.25, y 0 .. 0.75: the points x = 0.5 and 1.5 (eye at
  // y = 0.5) look through it, the points beyond it see the sign.
  const testing::BoxScene s = corridor(-1, {{{1.75, 0, 0}, {2.25, 0.75, 2}}});
  const Study st(s);
  const GuidanceFrame f = st.evaluate();
  for (std::size_t i = 0; i < f.sights.size(); ++i) {
    const bool behind = st.guidance->points()[i].eye.x < 1.75;
    const SignSight& v = f.sights[i][0];
    EXPECT_EQ(v.line_of_sight, !behind) << "x = " << st.guidance->points()[i].eye.x;
    EXPECT_EQ(v.legible, !behind);
    EXPECT_EQ(bool(f.guided[i]), !behind);
    EXPECT_FALSE(v.jin.line_of_sight_clear && behind);
  }
}

TEST(RouteSigns, En1838ViewingDistanceIsZTimesTheHeight) {
  testing::BoxScene s = corridor(-1);
  s.c.signs[0].height = 0.02;  // h = 2 cm: d = 200 h = 4 m internally lit
  {
    const Study st(s);
    const GuidanceFrame f = st.evaluate();
    EXPECT_DOUBLE_EQ(st.guidance->signs()[0].max_distance, 4.0);
    for (std::size_t i = 0; i < f.sights.size(); ++i) {
      const bool near = f.sights[i][0].distance <= 4.0;
      EXPECT_EQ(f.sights[i][0].within_distance, near);
      EXPECT_TRUE(f.sights[i][0].legible);  // legible, but too far to be read
      EXPECT_EQ(bool(f.guided[i]), near);
    }
  }
  s.c.signs[0].lighting = Sign::Lighting::External;  // Z = 100: d = 2 m
  const Study st(s);
  const GuidanceFrame f = st.evaluate();
  EXPECT_DOUBLE_EQ(st.guidance->signs()[0].max_distance, 2.0);
  for (std::size_t i = 0; i < f.sights.size(); ++i) EXPECT_EQ(bool(f.guided[i]), f.sights[i][0].distance <= 2.0);
  EXPECT_DOUBLE_EQ(f.guided_fraction, 0.2);  // only x = 4.5, 1.5 m away
}

// The camera verdict (rendered image) and the route verdict (sight lines) of the same sign from
// the same eye, in a lit grey corridor with scattering smoke: the same definitions give the same
// luminances to the pixel discretisation and the same verdict. Plain sign: L_face 26.7527
// (camera, 96 x 96 px, 4 spp) against 26.7543 cd/m^2, L_surround 0.9315 against 0.9282 cd/m^2.
struct Verdicts {
  SignVerdict camera;
  SignSight route;
};
Verdicts both_verdicts(testing::BoxScene s, const glm::dvec3& eye) {
  s.c.medium.albedo = 0.5;
  s.c.materials[0].reflectance = Rgb(0.5);
  s.c.cameras.push_back(testing::pinhole("eye", eye, {6, 0.5, 1.5}, 16, 96, 96, 4));
  const auto lit = testing::make_lit_box_scene(s, {3, 0.5, 1.9}, 20);
  const Study st(lit->s);
  const CameraModel cam(lit->s.c.cameras[0]);
  const std::int32_t tet = lit->walker->locate(eye);
  RenderOptions ro;
  ro.frame_label = "frame 0";
  ro.tracked_regions = {st.signs[0].region};
  const RenderResult r = render(cam, *lit->deterministic, tet, ro, nullptr);
  const SignCriteria k;
  const JinEstimate jin = jin_estimate(st.signs[0], eye, tet, *lit->walker, lit->medium, lit->bands, k);
  // The same veil at the same eye for both: sight_sign takes it from the gatherer's engine.
  const GatherScene& g = lit->deterministic->scene();
  const VeilingGlare glare = g.direct ? veiling_luminance(eye, tet, st.signs[0].centre, g.direct->lights(),
                                                          g.direct->transmittance(), lit->bands, k.observer)
                                      : VeilingGlare{};
  return {sign_verdict(st.signs[0], cam, r.coverage[0], r.image.luminance(lit->bands), jin, glare, k),
          sight_sign(st.guidance->signs()[0], eye, tet, *lit->deterministic, lit->s.file.mesh, lit->bands, k, 1)};
}

TEST(RouteSigns, CameraAndRouteVerdictsAgree) {
  const Verdicts v = both_verdicts(corridor(0.3), {1.5, 0.5, 1.5});
  ASSERT_TRUE(v.camera.in_view);
  ASSERT_TRUE(v.route.line_of_sight);
  EXPECT_GT(v.route.seen.l_surround, 0.0);
  EXPECT_NEAR(v.route.seen.l_face, v.camera.l_face, 1e-3 * v.camera.l_face);
  EXPECT_NEAR(v.route.seen.l_surround, v.camera.l_surround, 0.02 * v.camera.l_surround);
  EXPECT_NEAR(v.route.judged.contrast, v.camera.contrast, 0.02 * v.camera.contrast);
  EXPECT_EQ(v.route.visible, v.camera.visible);
  EXPECT_EQ(v.route.legible, v.camera.legible);
  EXPECT_DOUBLE_EQ(v.route.jin.s, v.camera.jin.s);
}

// A textured EXIT sign: the sight lines fall on both colours, as the pixels do.
TEST(RouteSigns, CameraAndRouteVerdictsAgreeOnATexturedSign) {
  const std::filesystem::path tex = std::filesystem::path(VST_SHARED_DIR) / "assets" / "exit_sign.png";
  if (!std::filesystem::exists(tex)) GTEST_SKIP() << "no " << tex;
  testing::BoxScene s = corridor(0.3);
  s.c.materials.back().texture = tex;
  s.c.materials.back().luminance = 200;
  const Verdicts v = both_verdicts(s, {1.5, 0.5, 1.5});
  ASSERT_TRUE(v.route.seen.two_parts);
  EXPECT_GT(v.route.seen.l_contrast, v.route.seen.l_safety);
  // The area means agree (52.826 against 52.806 cd/m^2); the parts less so, on purpose: a pixel
  // straddling green and white is counted whole to one part, which pulls the camera's parts
  // towards each other (camera 32.2 / 135.7, sight lines 30.9 / 155.9 cd/m^2 at 96 px).
  EXPECT_NEAR(v.route.seen.l_face, v.camera.l_face, 0.01 * v.camera.l_face);
  EXPECT_LT(v.route.seen.l_safety, v.camera.l_safety);
  EXPECT_GT(v.route.seen.l_contrast, v.camera.l_contrast);
  EXPECT_NEAR(v.route.seen.l_safety, v.camera.l_safety, 0.1 * v.camera.l_safety);
  EXPECT_NEAR(v.route.seen.l_contrast, v.camera.l_contrast, 0.2 * v.camera.l_contrast);
  EXPECT_EQ(v.route.legible, v.camera.legible);
  EXPECT_TRUE(v.route.legible);
}

// Through the stage, three frames of growing smoke: guidance_f<NNNN>.csv per frame, the
// metrics.json "guidance" record, and each point's first unguided time where 100 e^{-kappa d}
// drops below 2 cd/m^2 (kappa = 1: d > ln 50 = 3.9 m).
TEST(RouteSigns, StageRecordsWhenEachPointLosesItsGuidance) {
  testing::BoxScene s = corridor(0);
  const std::size_t n = s.file.mesh.num_tets();
  s.file.medium_times = {0, 30, 60};
  s.file.medium_frames = {std::vector<double>(n, 0.0), std::vector<double>(n, 0.2), std::vector<double>(n, 1.0)};
  const auto out = testing::fresh_dir("vst_route_signs_test", "stage");
  run_projection_stage(s.c, s.file, nullptr, out, nullptr);
  for (const char* f : {"guidance_f0000.csv", "guidance_f0001.csv", "guidance_f0002.csv"})
    EXPECT_TRUE(std::filesystem::exists(out / "lighting" / f)) << f;
  const Json m = parse_json(testing::read_text(out / "metrics.json"), "metrics.json");
  const Json* g = m.find("lighting")->find("guidance");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(*g->find("eye_height")->number(), 1.5);
  const auto& signs = *g->find("signs")->items();
  ASSERT_EQ(signs.size(), 1u);
  EXPECT_EQ(*signs[0].find("region")->text(), "sign_face");
  EXPECT_EQ(*signs[0].find("lighting")->text(), "internal");
  EXPECT_EQ(*signs[0].find("first_lost")->number(), 60.0);  // the far points lose it at 60 s
  const auto& points = *g->find("points")->items();
  ASSERT_EQ(points.size(), 5u);
  for (const Json& p : points) {
    const double x = *(*p.find("x")->items())[0].number();
    const Json* t = p.find("first_unguided");
    if (6 - x > std::log(50.0) + 0.1) {
      ASSERT_TRUE(t->number().has_value()) << x;
      EXPECT_EQ(*t->number(), 60.0);
    } else {
      EXPECT_FALSE(t->number().has_value()) << x;  // null: never unguided
    }
  }
  const auto& frames = *g->find("frames")->items();
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(*frames[0].find("guided_fraction")->number(), 1.0);
  EXPECT_EQ(*frames[1].find("guided_fraction")->number(), 1.0);
  EXPECT_DOUBLE_EQ(*frames[2].find("guided_fraction")->number(), 0.6);  // x = 2.5, 3.5, 4.5
  // The rule row per route and frame (lighting/rules.csv): fails in the last frame only.
  std::size_t rows = 0;
  std::istringstream csv(testing::read_text(out / "lighting/rules.csv"));
  for (std::string line; std::getline(csv, line);)
    if (line.rfind("guidance,", 0) == 0) {
      ++rows;
      const bool last = line.find(",2,60,") != std::string::npos;  // frame 2, time 60 s
      EXPECT_NE(line.find(last ? ",fail," : ",pass,"), std::string::npos) << line;
      EXPECT_EQ(line.substr(line.rfind(',') + 1), "60") << line;  // first failure
    }
  EXPECT_EQ(rows, 3u);
}

// [rules] mode = "emergency" with a mains light in the case: the sight lines see the walls lit by
// the emergency luminaire alone (darker surround), the self-luminous face unchanged.
TEST(RouteSigns, EmergencyModeSeesTheEmergencyLuminairesOnly) {
  testing::BoxScene s = corridor(-1);
  s.c.materials[0].reflectance = Rgb(0.5);
  Light mains;
  mains.name = "mains";
  mains.position = {3, 0.5, 1.9};
  mains.intensity = 50;
  Light battery = mains;
  battery.name = "battery";
  battery.position = {5, 0.5, 1.9};
  battery.intensity = 5;
  battery.emergency = true;
  s.c.lights = {mains, battery};
  auto surround = [&](RuleSettings::Mode mode, const std::string& dir) {
    s.c.rules.mode = mode;
    const auto out = testing::fresh_dir("vst_route_signs_test", dir);
    run_projection_stage(s.c, s.file, nullptr, out, nullptr);
    std::istringstream csv(testing::read_text(out / "lighting/guidance_f0000.csv"));
    std::vector<double> l;
    for (std::string line; std::getline(csv, line);) {
      if (line.rfind("corridor,", 0) != 0) continue;
      std::vector<std::string> f;
      std::stringstream ls(line);
      for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
      EXPECT_NEAR(std::stod(f[9]), kL, 1e-9 * kL);  // L_face: the sign's own light
      l.push_back(std::stod(f[12]));                  // L_surround
    }
    return l;
  };
  const std::vector<double> all = surround(RuleSettings::Mode::All, "all");
  const std::vector<double> emergency = surround(RuleSettings::Mode::Emergency, "emergency");
  ASSERT_EQ(all.size(), 5u);
  ASSERT_EQ(emergency.size(), 5u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_GT(emergency[i], 0.0);
    EXPECT_LT(emergency[i], all[i]);
  }
}

// Without a [[sign]], sign regions and routes keep the camera verdicts alone, and a note says why.
TEST(RouteSigns, WithoutSignTablesGuidanceIsLeftOutWithANote) {
  testing::BoxScene s = corridor(-1);
  s.c.signs.clear();
  const Study st(s);
  EXPECT_TRUE(st.guidance->empty());
  ASSERT_EQ(st.notes.size(), 1u);
  EXPECT_NE(st.notes[0].find("no [[sign]] says which route"), std::string::npos);
}

}  // namespace
}  // namespace vst::projection
