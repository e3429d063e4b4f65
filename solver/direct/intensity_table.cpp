// A rotationally symmetric photometric light's intensity along its axis (intensity_table.h).
#include "solver/direct/intensity_table.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::direct {
namespace {
const double kHalfMax = std::sqrt(0.5);  // t at the equator
}  // namespace

std::shared_ptr<const IntensityTable> IntensityTable::make(const lights::PhotometricLight& light, int size) {
  const lights::PhotometricWeb& web = light.data().web;
  if (web.planes().size() != 1) return nullptr;
  const glm::dvec3 axis = glm::normalize(light.to_world(web.direction(0.0, 0.0)));
  auto table = std::shared_ptr<IntensityTable>(new IntensityTable(light, axis, size));
  // The web is linear in gamma between its knots and 0 beyond its last: from the first knot
  // after which every knot is 0, it is 0 exactly.
  const std::vector<double>& polars = web.polars();
  double zero_deg = polars.back();
  for (std::size_t j = polars.size(); j-- > 0;) {
    if (light.luminous_intensity(light.to_world(web.direction(0.0, polars[j]))) != 0) break;
    zero_deg = polars[j];
  }
  table->zero_cos_ = zero_deg >= 180.0 ? -2.0 : std::cos(zero_deg * std::numbers::pi / 180.0);
  return table;
}

IntensityTable::IntensityTable(const lights::PhotometricLight& light, const glm::dvec3& axis, int size)
    : light_(light), axis_(axis), n_(size), scale_((size - 1) / kHalfMax) {
  require(size >= 2 && size <= (1 << 20), "IntensityTable: size in 2..2^20");
  // Any unit vector across the axis: the web depends on the polar angle alone.
  const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 across = glm::normalize(glm::cross(axis, helper));
  upper_.resize(std::size_t(n_));
  lower_.resize(std::size_t(n_));
  for (int i = 0; i < n_; ++i) {
    // t = sin(gamma / 2): cos gamma = 1 - 2 t^2, sin gamma = 2 t sqrt(1 - t^2).
    const double t = std::min(i / scale_, kHalfMax);
    const double c = 1.0 - 2.0 * t * t, s = 2.0 * t * std::sqrt(1.0 - t * t);
    upper_[std::size_t(i)] = light.luminous_intensity(c * axis + s * across);
    lower_[std::size_t(i)] = light.luminous_intensity(-c * axis + s * across);
  }
}

double IntensityTable::operator()(const glm::dvec3& d) const {
  const double c = glm::dot(axis_, d);
  if (c < zero_cos_) return 0.0;
  const std::vector<double>& table = c >= 0 ? upper_ : lower_;
  const double x = std::sqrt(std::max(0.0, 0.5 * (1.0 - std::abs(c)))) * scale_;
  const int i = std::min(int(x), n_ - 2);
  const double a = table[std::size_t(i)], b = table[std::size_t(i) + 1];
  if (!(a > 0 && b > 0)) return light_.luminous_intensity(d);
  const double f = x - i;
  return a + f * (b - a);
}

}  // namespace vst::direct
