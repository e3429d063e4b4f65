#include "projection/image.h"

#include <algorithm>

#include "core/error.h"

namespace vst::projection {

BandImage::BandImage(int width, int height, int bands)
    : width_(width),
      height_(height),
      bands_(bands),
      values_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(bands), 0.0) {
  require(width >= 0 && height >= 0 && bands >= 1, "image size must be non-negative with at least one band");
}

std::vector<double> BandImage::luminance(const optics::BandSet& bands) const {
  require(bands.size() == bands_, "band set does not match the image");
  std::vector<double> y(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  for (int j = 0; j < height_; ++j)
    for (int i = 0; i < width_; ++i)
      y[static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(i)] =
          bands.luminance(pixel_span(i, j));
  return y;
}

Raster::Raster(int w, int h, std::array<std::uint8_t, 3> fill) : width(w), height(h) {
  require(w >= 0 && h >= 0, "raster size must be non-negative");
  rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill[0];
    rgb[i + 1] = fill[1];
    rgb[i + 2] = fill[2];
  }
}

void Raster::set(int x, int y, std::array<std::uint8_t, 3> c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  rgb[i] = c[0];
  rgb[i + 1] = c[1];
  rgb[i + 2] = c[2];
}

std::array<std::uint8_t, 3> Raster::get(int x, int y) const {
  require(x >= 0 && y >= 0 && x < width && y < height, "raster read outside the image");
  std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Raster::fill_rect(int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {
  for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(width, x1); ++x) set(x, y, c);
}

std::string radiance_unit(const optics::BandSet& bands) { return bands.photometric() ? "cd/m^2" : "W/(m^2 sr)"; }

}  // namespace vst::projection
