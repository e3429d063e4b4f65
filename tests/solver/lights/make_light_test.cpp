// Light sources from case-file structs.
#include "solver/lights/make_light.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/lights/photometric_light.h"
#include "solver/lights/spot_light.h"

using namespace vst::lights;
using vst::Light;
using vst::optics::BandSet;

namespace {
const std::filesystem::path kAssets = std::filesystem::path(VST_SHARED_DIR) / "assets";

std::string error_key(const Light& l) {
  try {
    make_light(l, BandSet::rgb());
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.category(), vst::ErrorCategory::CaseFile);
    return e.where().key;
  }
  return "accepted";
}
}  // namespace

TEST(MakeLight, EveryTypeFromTheCase) {
  BandSet bands = BandSet::rgb();
  Light point;
  point.type = Light::Type::Point;
  point.intensity = 1000;
  point.position = {0, 0, 2};
  point.color = {1.0, 0.8, 0.6};
  auto p = make_light(point, bands);
  LightSample s = p->sample_incident({0, 0, 0}, {0, 0});
  EXPECT_NEAR(bands.luminance(s.value), 250.0, 1e-9);  // colour changes chromaticity, not lux

  Light spot = point;
  spot.type = Light::Type::Spot;
  spot.direction = {0, 0, -1};
  auto sp = make_light(spot, bands);
  ASSERT_NE(dynamic_cast<SpotLight*>(sp.get()), nullptr);
  EXPECT_NEAR(sp->luminous_flux(),
              2 * std::numbers::pi * 1000 *
                  ((1 - std::cos(25 * std::numbers::pi / 180)) +
                   0.5 * (std::cos(25 * std::numbers::pi / 180) - std::cos(30 * std::numbers::pi / 180))),
              1e-9);

  Light ies;
  ies.type = Light::Type::Ies;
  ies.file = kAssets / "downlight_1000lm.ies";
  ies.multiplier = 0.5;
  auto i = make_light(ies, bands);
  EXPECT_NEAR(i->luminous_flux(), 0.5 * 999.3655, 1e-3);
  Light ldt = ies;
  ldt.type = Light::Type::Eulumdat;
  ldt.file = kAssets / "downlight_1000lm.ldt";
  auto l = make_light(ldt, bands);
  EXPECT_NEAR(l->luminous_flux(), i->luminous_flux(), 1e-9);
  EXPECT_NEAR(dynamic_cast<PhotometricLight&>(*l).rated_flux(), 500.0, 1e-9);
}

TEST(MakeLight, InvalidInputsNameTheirKey) {
  Light spot;
  spot.type = Light::Type::Spot;
  spot.intensity = 10;
  spot.falloff_angle = 40;  // > cone 30
  EXPECT_EQ(error_key(spot), "light.falloff_angle");
  spot.falloff_angle = 10;
  spot.cone_angle = 200;
  EXPECT_EQ(error_key(spot), "light.cone_angle");
  Light point;
  point.intensity = -1;
  EXPECT_EQ(error_key(point), "light.intensity");
  point.intensity = 1;
  point.color = {0, 0, 0};
  EXPECT_EQ(error_key(point), "light.color");
  Light ies;
  ies.type = Light::Type::Ies;
  ies.file = kAssets / "downlight_1000lm.ies";
  ies.up = {0, 0, 3};  // parallel to the default direction (0, 0, -1)
  EXPECT_EQ(error_key(ies), "light.up");
  ies.up = {1, 0, 0};
  ies.file = kAssets / "missing.ies";
  try {
    make_light(ies, BandSet::rgb());
    FAIL();
  } catch (const vst::Error& e) { EXPECT_EQ(e.category(), vst::ErrorCategory::InputFile); }
}

TEST(MakeLight, SurfaceRegionOfALuminousMaterial) {
  vst::SurfaceRegion region;
  region.name = "exit";
  region.lo = {0, 1, 2};
  region.hi = {0, 1.5, 2.2};
  vst::Material m;
  m.luminance = 150;
  m.texture = kAssets / "exit_sign.png";
  auto e = make_surface_emitter(region, m, {1, 0, 0}, BandSet::rgb());
  EXPECT_NEAR(e->luminous_flux(), std::numbers::pi * 150 * 0.1, 1e-9);
  EXPECT_EQ(e->normal(), glm::dvec3(1, 0, 0));
}
