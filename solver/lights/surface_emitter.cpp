#include "solver/lights/surface_emitter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::lights {

SurfaceEmission::SurfaceEmission(const Material& m, const optics::BandSet& bands)
    : SurfaceEmission(m.luminance, m.color,
                      m.texture.empty() || m.luminance <= 0
                          ? nullptr
                          : std::make_shared<const EmissionTexture>(EmissionTexture::load(m.texture)),
                      bands) {}

SurfaceEmission::SurfaceEmission(double luminance, const Rgb& color, std::shared_ptr<const EmissionTexture> texture,
                                 const optics::BandSet& bands)
    : bands_(bands), luminance_(luminance), color_(color), texture_(std::move(texture)) {
  require(luminance >= 0, "surface luminance must be >= 0");
  plain_ = optics::BandSpectrum(bands.size());
  mean_ = plain_;
  if (luminance <= 0) return;
  if (!texture_) {
    plain_ = bands.emission(color, luminance);
    mean_ = plain_;
    min_ = max_ = luminance;
    return;
  }
  double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const glm::dvec3& t : texture_->texels()) {
    const BandSpectrum r = bands.from_rgb(t * color);
    mean_ += r;
    double y = bands.luminance(r);
    sum += y;
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  double mean = sum / static_cast<double>(texture_->texels().size());
  require(mean > 0, "emission texture is black: it cannot carry a luminance");
  norm_ = luminance / mean;
  mean_ *= norm_ / static_cast<double>(texture_->texels().size());
  min_ = lo * norm_;
  max_ = hi * norm_;
}

BandSpectrum SurfaceEmission::radiance(glm::dvec2 uv) const {
  if (!texture_) return plain_;
  return bands_.from_rgb(texture_->lookup(uv) * color_) * norm_;
}

double SurfaceEmission::luminance(glm::dvec2 uv) const { return bands_.luminance(radiance(uv)); }

RectangleFrame upright_frame(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& n) {
  glm::dvec3 up = std::abs(n.z) > 0.5 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
  glm::dvec3 right = glm::cross(up, n);
  glm::dvec3 extent = hi - lo, centre = 0.5 * (lo + hi);
  double w = std::abs(glm::dot(extent, right)), h = std::abs(glm::dot(extent, up));
  RectangleFrame f;
  f.edge_u = right * w;
  f.edge_v = up * h;
  f.origin = centre - 0.5 * f.edge_u - 0.5 * f.edge_v;
  return f;
}

RectangleEmitter::RectangleEmitter(std::string name, const RectangleFrame& frame,
                                   std::shared_ptr<const SurfaceEmission> emission)
    : LightSource(std::move(name)), frame_(frame), emission_(std::move(emission)) {
  glm::dvec3 c = glm::cross(frame.edge_u, frame.edge_v);
  area_ = glm::length(c);
  require(area_ > 0 && emission_ != nullptr, "rectangle emitter needs a non-degenerate frame and an emission");
  normal_ = c / area_;
}

BandSpectrum RectangleEmitter::radiance(glm::dvec2 uv, const glm::dvec3& direction) const {
  if (glm::dot(direction, normal_) <= 0) return BandSpectrum(emission_->radiance(uv).size());
  return emission_->radiance(uv);
}

LightSample RectangleEmitter::sample_incident(const glm::dvec3& point, glm::dvec2 u) const {
  // Uniform in area: pdf_omega = d^2 / (A cos theta_light).
  LightSample s;
  glm::dvec3 q = frame_.origin + u.x * frame_.edge_u + u.y * frame_.edge_v;
  glm::dvec3 to = q - point;
  s.distance = glm::length(to);
  s.value = BandSpectrum(emission_->radiance(u).size());
  if (s.distance <= 0) return s;
  s.wi = to / s.distance;
  double cos_l = -glm::dot(s.wi, normal_);
  if (cos_l <= 0) return s;
  s.pdf = s.distance * s.distance / (area_ * cos_l);
  s.value = emission_->radiance(u);
  return s;
}

double RectangleEmitter::pdf_incident(const glm::dvec3& point, const glm::dvec3& wi) const {
  double denom = glm::dot(wi, normal_);
  if (denom >= 0) return 0.0;  // the back is dark, and grazing rays miss
  double t = glm::dot(frame_.origin - point, normal_) / denom;
  if (t <= 0) return 0.0;
  glm::dvec3 q = point + t * wi - frame_.origin;
  double u = glm::dot(q, frame_.edge_u) / glm::dot(frame_.edge_u, frame_.edge_u);
  double v = glm::dot(q, frame_.edge_v) / glm::dot(frame_.edge_v, frame_.edge_v);
  if (u < 0 || u > 1 || v < 0 || v > 1) return 0.0;
  return t * t / (area_ * -denom);
}

EmissionSample RectangleEmitter::sample_emission(glm::dvec2 u_position, glm::dvec2 u_direction) const {
  EmissionSample e;
  e.origin = frame_.origin + u_position.x * frame_.edge_u + u_position.y * frame_.edge_v;
  e.pdf_position = 1.0 / area_;
  // Cosine-weighted hemisphere about the normal (Malley's method).
  double r = std::sqrt(u_direction.x), phi = 2.0 * std::numbers::pi * u_direction.y;
  double z = std::sqrt(std::max(0.0, 1.0 - u_direction.x));
  glm::dvec3 t = glm::normalize(frame_.edge_u), b = glm::cross(normal_, t);
  e.direction = r * std::cos(phi) * t + r * std::sin(phi) * b + z * normal_;
  e.pdf_direction = z / std::numbers::pi;
  e.value = emission_->radiance(u_position);
  return e;
}

double RectangleEmitter::luminous_flux() const { return std::numbers::pi * emission_->mean_luminance() * area_; }

}  // namespace vst::lights
