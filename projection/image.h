#pragma once
// Images of the projection stage and the files they are written to. OpenImageIO stays in
// image_io.cpp; every file goes through vst::write_atomically (core/atomic_file.h).
//
// | file                | content                                           | unit / encoding           |
// |---------------------|---------------------------------------------------|---------------------------|
// | <name>.exr          | linear band radiances, 32-bit float; channels     | cd/m^2 (W m^-2 sr^-1 grey)|
// |                     | R,G,B (rgb) or one per band (spectral: band names,|                           |
// |                     | grey: "grey"), plus Y = luminance                 |                           |
// |                     | attributes vst:units, vst:camera, vst:frame_time  | frame_time in s           |
// |                     | (s), vst:bands, vst:samples_per_pixel             |                           |
// | <name>.png          | tone-mapped display image (tone_map.h)            | 8-bit sRGB                |
// | <name>_false.png    | false-colour luminance, log scale bar (false_colour.h) | 8-bit sRGB           |
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "solver/optics/bands.h"

namespace vst::projection {

// Band values per pixel, row 0 at the top. Doubles: the tests compare against exact values.
class BandImage {
public:
  BandImage() = default;
  BandImage(int width, int height, int bands);
  int width() const { return width_; }
  int height() const { return height_; }
  int bands() const { return bands_; }
  double* pixel(int x, int y) { return &values_[index(x, y)]; }
  const double* pixel(int x, int y) const { return &values_[index(x, y)]; }
  std::span<const double> pixel_span(int x, int y) const { return {pixel(x, y), static_cast<std::size_t>(bands_)}; }
  // Luminance (BandSet::luminance) of every pixel, row-major.
  std::vector<double> luminance(const optics::BandSet& bands) const;

private:
  std::size_t index(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) *
        static_cast<std::size_t>(bands_);
  }
  int width_ = 0, height_ = 0, bands_ = 0;
  std::vector<double> values_;
};

// 8-bit sRGB raster for the PNG outputs, row 0 at the top.
struct Raster {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel
  Raster() = default;
  Raster(int w, int h, std::array<std::uint8_t, 3> fill = {0, 0, 0});
  void set(int x, int y, std::array<std::uint8_t, 3> c);  // ignores points outside
  std::array<std::uint8_t, 3> get(int x, int y) const;
  void fill_rect(int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c);  // [x0,x1) x [y0,y1)
};

struct ExrMetadata {
  std::string camera;     // camera (or sensor) name
  double frame_time = 0;  // s
  int samples_per_pixel = 0;
  std::map<std::string, std::string> extra;  // further string attributes (vst:<key>)
};

// Unit name of band values: "cd/m^2" photometric, "W/(m^2 sr)" grey.
std::string radiance_unit(const optics::BandSet& bands);

// Writes the EXR atomically. vst::Error(Io) if OpenImageIO cannot write it.
void write_exr(const std::filesystem::path& path, const BandImage& image, const optics::BandSet& bands,
               const ExrMetadata& meta);
// Writes an 8-bit RGB PNG atomically. vst::Error(Io) on failure.
void write_png(const std::filesystem::path& path, const Raster& raster);
// An animated GIF (loops forever) of equally sized frames, e.g. one camera over the frames of
// a fire; 256 colours per frame (OpenImageIO's quantiser): for viewing, not for measuring.
void write_gif_animation(const std::filesystem::path& path, const std::vector<Raster>& frames, int frames_per_second);

}  // namespace vst::projection
