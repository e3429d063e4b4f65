// Display images: the Reinhard tone map at its reference point, the Turbo false-colour map
// and log scale, the scale bar's labels drawn with the bitmap font, and JSON output.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "projection/image.h"
#include "projection/json.h"
#include "projection/tone_map.h"
#include "solver/optics/cie.h"

namespace vst::projection {
namespace {

TEST(ToneMap, ReinhardOnLuminanceAtTheReferencePoint) {
  const optics::BandSet bands = optics::BandSet::rgb();
  BandImage img(3, 1, 3);
  for (int b = 0; b < 3; ++b) {
    img.pixel(0, 0)[b] = kReferenceLuminance;        // Ls = 1 -> Ld = 1/2
    img.pixel(1, 0)[b] = 0.5 * kReferenceLuminance;  // with +1 EV the same
    img.pixel(2, 0)[b] = 0;
  }
  const int half = int(std::lround(optics::linear_to_srgb(0.5) * 255));
  Raster r = tone_map(img, bands, 0.0);
  EXPECT_EQ(r.get(0, 0)[0], half);
  EXPECT_EQ(r.get(0, 0)[1], half);
  EXPECT_EQ(r.get(2, 0)[2], 0);
  Raster r1 = tone_map(img, bands, 1.0);
  EXPECT_EQ(r1.get(1, 0)[0], half);
  // Colour is kept: a pure red pixel stays red.
  img.pixel(0, 0)[1] = img.pixel(0, 0)[2] = 0;
  Raster rr = tone_map(img, bands, 0.0);
  EXPECT_GT(rr.get(0, 0)[0], 0);
  EXPECT_EQ(rr.get(0, 0)[1], 0);
}

TEST(FalseColour, LogScaleAndBar) {
  LogScale s = log_scale_for({0.5, 123.0, 7.0}, 5);
  EXPECT_DOUBLE_EQ(s.hi, 1000.0);
  EXPECT_NEAR(s.lo, 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(log_scale_for({100.0}).hi, 100.0);  // a decade is its own top
  EXPECT_DOUBLE_EQ(log_scale_for({0.0}).hi, 1.0);

  std::vector<double> v = {1000, 0.01, 1.0, 0.0, std::nan("")};
  Raster r = false_colour(v, 5, 1, s, "cd/m2", 1);
  EXPECT_EQ(r.get(0, 0), turbo(1.0));
  EXPECT_EQ(r.get(1, 0), turbo(0.0));
  EXPECT_EQ(r.get(2, 0), turbo(0.4));  // log10(1) is 2/5 of the way from -2 to 3
  EXPECT_EQ(r.get(3, 0), turbo(0.0));
  EXPECT_EQ(r.get(4, 0), (std::array<std::uint8_t, 3>{0, 0, 0}));
  EXPECT_GT(r.width, 5 + 30);  // the bar and its labels
  EXPECT_GE(r.height, 120);
  // The bar has the map's ends, and there is white label text beside it.
  bool top = false, bottom = false;
  int white = 0;
  for (int y = 0; y < r.height; ++y)
    for (int x = 5; x < r.width; ++x) {
      top = top || r.get(x, y) == turbo(1.0);
      bottom = bottom || r.get(x, y) == turbo(0.0);
      white += r.get(x, y) == std::array<std::uint8_t, 3>{255, 255, 255};
    }
  EXPECT_TRUE(top && bottom);
  EXPECT_GT(white, 100);
}

TEST(FalseColour, DecadeLabelsAndFont) {
  EXPECT_EQ(decade_label(-2), "0.01");
  EXPECT_EQ(decade_label(0), "1");
  EXPECT_EQ(decade_label(3), "1000");
  EXPECT_EQ(decade_label(4), "1e4");
  EXPECT_EQ(decade_label(-5), "1e-5");
  Raster r(40, 10);
  draw_text(r, 0, 0, "1", 1, {255, 255, 255});
  // Glyph '1': the stem is column 2 in rows 0..6, the foot spans columns 1..3 on row 6.
  EXPECT_EQ(r.get(2, 0)[0], 255);
  EXPECT_EQ(r.get(2, 3)[0], 255);
  EXPECT_EQ(r.get(1, 6)[0], 255);
  EXPECT_EQ(r.get(0, 3)[0], 0);
  EXPECT_EQ(text_width("cd/m2", 1), 29);
  EXPECT_THROW(draw_text(r, 0, 0, "?", 1, {255, 255, 255}), Error);
}

TEST(Json, WritesOrderedObjectsAndNullForNonFinite) {
  Json j = Json::object().set("b", 1).set("a", Json(Json::Array{1.5, std::nan(""), true})).set("s", "q\"x");
  j.set("b", 2);
  const std::string s = j.dump();
  EXPECT_EQ(s, "{\n  \"b\": 2,\n  \"a\": [\n    1.5,\n    null,\n    true\n  ],\n  \"s\": \"q\\\"x\"\n}\n");
}

}  // namespace
}  // namespace vst::projection

namespace vst::projection {
namespace {

TEST(GifAnimation, OneSubimagePerFrameInOrder) {
  const auto path = std::filesystem::temp_directory_path() / "vst_gif_test.gif";
  std::vector<Raster> frames;
  for (int f = 0; f < 3; ++f) {
    Raster r;
    r.width = 8;
    r.height = 4;
    r.rgb.assign(8 * 4 * 3, std::uint8_t(40 + 80 * f));  // a grey level per frame
    frames.push_back(r);
  }
  write_gif_animation(path, frames, 2);
  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in);
  int n = 0;
  std::vector<std::uint8_t> px(8 * 4 * 4);
  while (in->seek_subimage(n, 0)) {
    ASSERT_EQ(in->spec().width, 8);
    ASSERT_TRUE(in->read_image(n, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    EXPECT_NEAR(int(px[0]), 40 + 80 * n, 2) << "frame " << n;  // palette quantisation
    ++n;
  }
  EXPECT_EQ(n, 3);
  std::filesystem::remove(path);
  EXPECT_THROW(write_gif_animation(path, {}, 2), Error);
}

}  // namespace
}  // namespace vst::projection
