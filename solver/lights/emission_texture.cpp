#include "solver/lights/emission_texture.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include <OpenImageIO/imageio.h>

#include "core/error.h"
#include "solver/optics/cie.h"

namespace vst::lights {
namespace {

bool declares_linear(const OIIO::ImageSpec& spec) {
  std::string cs = spec.get_string_attribute("oiio:ColorSpace");
  std::transform(cs.begin(), cs.end(), cs.begin(), [](unsigned char c) { return std::tolower(c); });
  return cs.find("linear") != std::string::npos || cs == "scene_linear";
}

}  // namespace

EmissionTexture::EmissionTexture(int width, int height, std::vector<glm::dvec3> linear_rgb)
    : width_(width), height_(height), texels_(std::move(linear_rgb)) {
  require(width > 0 && height > 0 && texels_.size() == static_cast<std::size_t>(width) * height,
          "emission texture size mismatch");
}

EmissionTexture EmissionTexture::load(const std::filesystem::path& file) {
  auto input = OIIO::ImageInput::open(file.string());
  if (!input)
    throw Error(ErrorCategory::InputFile, "cannot read texture: " + OIIO::geterror(),
                SourceLocation{file.string(), 0, 0, {}});
  const OIIO::ImageSpec& spec = input->spec();
  const int w = spec.width, h = spec.height, nc = spec.nchannels;
  if (w <= 0 || h <= 0 || nc < 1)
    throw Error(ErrorCategory::InputFile, "texture has no pixels", SourceLocation{file.string(), 0, 0, {}});
  std::vector<float> pixels(static_cast<std::size_t>(w) * h * nc);
  if (!input->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw Error(ErrorCategory::InputFile, "cannot decode texture: " + input->geterror(),
                SourceLocation{file.string(), 0, 0, {}});
  const bool is_float = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF ||
      spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  const bool srgb = !is_float && !declares_linear(spec);
  auto decode = [srgb](float v) {
    return srgb ? optics::srgb_to_linear(std::clamp<double>(v, 0.0, 1.0)) : std::max<double>(v, 0.0);
  };
  std::vector<glm::dvec3> texels(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < texels.size(); ++i) {
    const float* p = &pixels[i * static_cast<std::size_t>(nc)];
    texels[i] = nc >= 3 ? glm::dvec3(decode(p[0]), decode(p[1]), decode(p[2])) : glm::dvec3(decode(p[0]));
  }
  return EmissionTexture(w, h, std::move(texels));
}

glm::dvec3 EmissionTexture::lookup(glm::dvec2 uv) const {
  // Texel (x, y) has its centre at u = (x + 0.5)/w, v = 1 - (y + 0.5)/h.
  double fx = std::clamp(uv.x, 0.0, 1.0) * width_ - 0.5;
  double fy = (1.0 - std::clamp(uv.y, 0.0, 1.0)) * height_ - 0.5;
  int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  double tx = fx - x0, ty = fy - y0;
  auto at = [&](int x, int y) -> const glm::dvec3& {
    return texel(std::clamp(x, 0, width_ - 1), std::clamp(y, 0, height_ - 1));
  };
  return (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) +
      ty * ((1 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
}

}  // namespace vst::lights
