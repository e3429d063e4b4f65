// The OpenImageIO adapter: EXR and PNG writers. OIIO types stay in this file.
#include <OpenImageIO/imageio.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "projection/image.h"

namespace vst::projection {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw Error(ErrorCategory::Io, "cannot write " + path.string() + ": " + what, SourceLocation{path.string()});
}

// OIIO picks the writer from the extension; the temporary name of write_atomically keeps the
// real extension last only if we ask for it, so name the format explicitly.
std::unique_ptr<OIIO::ImageOutput> open_output(const std::filesystem::path& tmp, const std::string& format,
                                               const OIIO::ImageSpec& spec) {
  auto out = OIIO::ImageOutput::create(format);
  if (!out) fail(tmp, "no " + format + " writer: " + OIIO::geterror());
  if (!out->open(tmp.string(), spec)) fail(tmp, out->geterror());
  return out;
}

}  // namespace

void write_exr(const std::filesystem::path& path, const BandImage& image, const optics::BandSet& bands,
               const ExrMetadata& meta) {
  require(image.bands() == bands.size(), "EXR: band set does not match the image");
  const int nb = bands.size();
  std::vector<std::string> names;
  if (bands.mode() == optics::BandSet::Mode::Rgb) names = {"R", "G", "B"};
  else
    for (const optics::Band& b : bands.bands()) names.push_back(b.name);
  names.push_back("Y");
  const int nc = static_cast<int>(names.size());
  OIIO::ImageSpec spec(image.width(), image.height(), nc, OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.alpha_channel = -1;
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  spec.attribute("vst:units", radiance_unit(bands));
  spec.attribute("vst:camera", meta.camera);
  const double frame_time = meta.frame_time;  // s
  spec.attribute("vst:frame_time", OIIO::TypeDesc::DOUBLE, &frame_time);
  spec.attribute("vst:bands", bands.name());
  spec.attribute("vst:samples_per_pixel", meta.samples_per_pixel);
  for (const auto& [k, v] : meta.extra) spec.attribute("vst:" + k, v);

  std::vector<float> data(static_cast<std::size_t>(image.width()) * image.height() * nc);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      float* o = &data[(static_cast<std::size_t>(y) * image.width() + x) * nc];
      std::span<const double> v = image.pixel_span(x, y);
      for (int b = 0; b < nb; ++b) o[b] = static_cast<float>(v[static_cast<std::size_t>(b)]);
      o[nb] = static_cast<float>(bands.luminance(v));
    }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto out = open_output(tmp, "openexr", spec);
    if (!out->write_image(OIIO::TypeDesc::FLOAT, data.data())) fail(tmp, out->geterror());
    if (!out->close()) fail(tmp, out->geterror());
  });
}

void write_png(const std::filesystem::path& path, const Raster& raster) {
  require(raster.width > 0 && raster.height > 0, "PNG: empty raster");
  OIIO::ImageSpec spec(raster.width, raster.height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto out = open_output(tmp, "png", spec);
    if (!out->write_image(OIIO::TypeDesc::UINT8, raster.rgb.data())) fail(tmp, out->geterror());
    if (!out->close()) fail(tmp, out->geterror());
  });
}

void write_gif_animation(const std::filesystem::path& path, const std::vector<Raster>& frames, int frames_per_second) {
  require(!frames.empty() && frames_per_second > 0, "GIF: no frames or no frame rate");
  for (const Raster& r : frames)
    require(r.width == frames[0].width && r.height == frames[0].height && r.width > 0, "GIF: frames differ in size");
  OIIO::ImageSpec spec(frames[0].width, frames[0].height, 3, OIIO::TypeDesc::UINT8);
  const int fps[2] = {frames_per_second, 1};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
  spec.attribute("oiio:LoopCount", 0);  // loop forever
  std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto out = OIIO::ImageOutput::create("gif");
    if (!out) fail(tmp, "no gif writer: " + OIIO::geterror());
    if (!out->supports("multiimage")) fail(tmp, "this OpenImageIO's GIF writer cannot write animations");
    // All frames are declared up front, then each is written as a subimage of one file.
    if (!out->open(tmp.string(), int(specs.size()), specs.data())) fail(tmp, out->geterror());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (i > 0 && !out->open(tmp.string(), specs[i], OIIO::ImageOutput::AppendSubimage)) fail(tmp, out->geterror());
      if (!out->write_image(OIIO::TypeDesc::UINT8, frames[i].rgb.data())) fail(tmp, out->geterror());
    }
    if (!out->close()) fail(tmp, out->geterror());
  });
}

}  // namespace vst::projection
