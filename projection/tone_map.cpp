#include "projection/tone_map.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "solver/optics/cie.h"

namespace vst::projection {
namespace {

std::uint8_t encode(double linear) {
  double e = optics::linear_to_srgb(std::clamp(linear, 0.0, 1.0));
  return static_cast<std::uint8_t>(std::lround(std::clamp(e, 0.0, 1.0) * 255.0));
}

// 5x7 glyphs, one byte per row (bit 4 = leftmost column).
struct Glyph {
  char c;
  std::array<std::uint8_t, 7> rows;
};
constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}}, {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}}, {'c', {0x00, 0x00, 0x0E, 0x10, 0x10, 0x11, 0x0E}},
    {'d', {0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}}, {'m', {0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}},
    {'l', {0x08, 0x08, 0x08, 0x08, 0x08, 0x08, 0x06}}, {'x', {0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}}, {'s', {0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E}},
    {'r', {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}}, {'^', {0x04, 0x0A, 0x11, 0x00, 0x00, 0x00, 0x00}},
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
};

const Glyph& glyph(char c) {
  for (const Glyph& g : kFont)
    if (g.c == c) return g;
  throw Error(ErrorCategory::Internal, std::string("bitmap font has no glyph for '") + c + "'");
}

}  // namespace

Raster tone_map(const BandImage& image, const optics::BandSet& bands, double exposure_ev) {
  Raster r(image.width(), image.height());
  const double scale = std::exp2(exposure_ev) / kReferenceLuminance;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      std::span<const double> v = image.pixel_span(x, y);
      Rgb rgb = bands.to_rgb(v);
      double Y = bands.luminance(v);
      double Ls = Y * scale;
      // Ld / Y = scale / (1 + Ls): well defined as Y -> 0.
      Rgb d = rgb * (scale / (1.0 + Ls));
      r.set(x, y, {encode(d.x), encode(d.y), encode(d.z)});
    }
  return r;
}

std::array<std::uint8_t, 3> turbo(double f) {
  // Mikhailov 2019, "Turbo, an improved rainbow colormap" (Apache-2.0 polynomial approximation).
  const double x = std::clamp(std::isfinite(f) ? f : 0.0, 0.0, 1.0);
  const double x2 = x * x, x3 = x2 * x, x4 = x2 * x2, x5 = x4 * x;
  double r = 0.13572138 + 4.61539260 * x - 42.66032258 * x2 + 132.13108234 * x3 - 152.94239396 * x4 + 59.28637943 * x5;
  double g = 0.09140261 + 2.19418839 * x + 4.84296658 * x2 - 14.18503333 * x3 + 4.27729857 * x4 + 2.82956604 * x5;
  double b = 0.10667330 + 12.64194608 * x - 60.58204836 * x2 + 110.36276771 * x3 - 89.90310912 * x4 + 27.34824973 * x5;
  auto q = [](double c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); };
  return {q(r), q(g), q(b)};
}

LogScale log_scale_for(const std::vector<double>& values, int decades) {
  double mx = 0;
  for (double v : values)
    if (std::isfinite(v)) mx = std::max(mx, v);
  int top = mx > 0 ? static_cast<int>(std::ceil(std::log10(mx) - 1e-12)) : 0;
  return {std::pow(10.0, top - decades), std::pow(10.0, top)};
}

std::string decade_label(int e) {
  static const char* kNames[] = {"0.01", "0.1", "1", "10", "100", "1000"};
  if (e >= -2 && e <= 3) return kNames[e + 2];
  return "1e" + std::to_string(e);
}

int text_width(const std::string& text, int scale) {
  return text.empty() ? 0 : static_cast<int>(text.size()) * 6 * scale - scale;
}

void draw_text(Raster& r, int x, int y, const std::string& text, int scale, std::array<std::uint8_t, 3> colour) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const Glyph& g = glyph(text[i]);
    const int ox = x + static_cast<int>(i) * 6 * scale;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if (g.rows[static_cast<std::size_t>(row)] & (0x10 >> col))
          r.fill_rect(ox + col * scale, y + row * scale, ox + (col + 1) * scale, y + (row + 1) * scale, colour);
  }
}

Raster false_colour(const std::vector<double>& values, int width, int height, const LogScale& scale,
                    const std::string& unit_label, int magnify) {
  require(values.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
          "false colour: value count does not match the size");
  require(magnify >= 1 && scale.lo > 0 && scale.hi > scale.lo, "false colour: bad scale or magnification");
  const int iw = width * magnify, ih = height * magnify;
  const int font = ih >= 360 ? 2 : 1;  // pixels per font pixel
  const int lo_e = static_cast<int>(std::lround(std::log10(scale.lo)));
  const int hi_e = static_cast<int>(std::lround(std::log10(scale.hi)));
  int label_w = text_width(unit_label, font);
  for (int e = lo_e; e <= hi_e; ++e) label_w = std::max(label_w, text_width(decade_label(e), font) + 2 * font);
  const int margin = 8 * font, bar_w = 12 * font;
  const int panel_w = margin + bar_w + 6 * font + label_w + margin;
  const int canvas_h = std::max(ih, 120 * font);
  Raster r(iw + panel_w, canvas_h, {0, 0, 0});
  const double llo = std::log10(scale.lo), lhi = std::log10(scale.hi);
  auto frac = [&](double v) { return v > 0 && std::isfinite(v) ? (std::log10(v) - llo) / (lhi - llo) : 0.0; };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double v = values[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
      const std::array<std::uint8_t, 3> c = std::isfinite(v) ? turbo(frac(v)) : std::array<std::uint8_t, 3>{0, 0, 0};
      r.fill_rect(x * magnify, y * magnify, (x + 1) * magnify, (y + 1) * magnify, c);
    }
  // The bar: from bar_top (hi) to bar_bottom (lo), leaving room for the unit on top and half a
  // glyph below the last label.
  const std::array<std::uint8_t, 3> white{255, 255, 255};
  const int bx = iw + margin, bar_top = margin + 12 * font, bar_bottom = canvas_h - margin - 4 * font;
  draw_text(r, bx, margin, unit_label, font, white);
  for (int y = bar_top; y <= bar_bottom; ++y) {
    double f = 1.0 - static_cast<double>(y - bar_top) / std::max(1, bar_bottom - bar_top);
    r.fill_rect(bx, y, bx + bar_w, y + 1, turbo(f));
  }
  for (int e = lo_e; e <= hi_e; ++e) {
    double f = (e - lo_e) / static_cast<double>(std::max(1, hi_e - lo_e));
    int y = bar_bottom - static_cast<int>(std::lround(f * (bar_bottom - bar_top)));
    r.fill_rect(bx + bar_w, y, bx + bar_w + 3 * font, y + font, white);  // tick
    draw_text(r, bx + bar_w + 6 * font, y - 3 * font, decade_label(e), font, white);
  }
  return r;
}

}  // namespace vst::projection
