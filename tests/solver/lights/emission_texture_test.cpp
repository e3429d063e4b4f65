// Emission textures: sRGB decoding of the EXIT sign, bilinear lookup.
#include "solver/lights/emission_texture.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"
#include "solver/optics/cie.h"

using namespace vst::lights;

namespace {
const std::filesystem::path kExit = std::filesystem::path(VST_SHARED_DIR) / "assets" / "exit_sign.png";
}

TEST(EmissionTexture, ExitSignDecodesSrgbToLinear) {
  EmissionTexture t = EmissionTexture::load(kExit);
  EXPECT_EQ(t.width(), 500);
  EXPECT_EQ(t.height(), 200);
  // The corner is safety green sRGB (0, 140, 64): linear ((140/255+0.055)/1.055)^2.4 = 0.262251,
  // ((64/255+0.055)/1.055)^2.4 = 0.0512695 (IEC 61966-2-1, by hand).
  glm::dvec3 g = t.texel(0, 0);
  EXPECT_NEAR(g.x, 0.0, 1e-12);
  EXPECT_NEAR(g.y, 0.262251, 1e-6);
  EXPECT_NEAR(g.z, 0.0512695, 1e-6);
  // The letters are white: the brightest texel is (1, 1, 1).
  double y_max = 0;
  for (const glm::dvec3& c : t.texels()) y_max = std::max(y_max, vst::optics::rec709_luminance(c));
  EXPECT_NEAR(y_max, 1.0, 1e-6);
}

TEST(EmissionTexture, BilinearLookupBetweenTexelCentres) {
  // 2 x 2: top row red, green; bottom row blue, white.
  EmissionTexture t(2, 2, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}});
  auto near3 = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near3(t.lookup({0.25, 0.75}), {1, 0, 0}));  // top-left texel centre
  EXPECT_TRUE(near3(t.lookup({0.75, 0.25}), {1, 1, 1}));  // bottom-right
  EXPECT_TRUE(near3(t.lookup({0.5, 0.5}), {0.5, 0.5, 0.5}));
  EXPECT_TRUE(near3(t.lookup({0.0, 1.0}), {1, 0, 0}));  // clamped at the edge
  EXPECT_TRUE(near3(t.lookup({0.5, 0.75}), {0.5, 0.5, 0}));
}

TEST(EmissionTexture, MissingFileIsAnInputError) {
  try {
    EmissionTexture::load("/nonexistent/sign.png");
    FAIL();
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.category(), vst::ErrorCategory::InputFile);
    EXPECT_EQ(e.where().file, "/nonexistent/sign.png");
  }
}
