#include "solver/lights/photometric_web.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::lights {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kEps = 1e-9;  // degrees

struct Axes {
  glm::dvec3 pole, ref, side;
};

Axes axes_of(PhotometricSystem s) {
  switch (s) {
    case PhotometricSystem::C: return {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}};
    case PhotometricSystem::B: return {{0, -1, 0}, {0, 0, -1}, {1, 0, 0}};
    case PhotometricSystem::A: return {{-1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
  }
  return {};
}

// ∫_a^b (Ia + (Ib - Ia)(t - a)/h) sin t dt, exact.
double linear_sin_integral(double a, double b, double ia, double ib) {
  double h = b - a;
  if (h <= 0) return 0.0;
  return ia * (std::cos(a) - std::cos(b)) + (ib - ia) / h * (std::sin(b) - std::sin(a) - h * std::cos(b));
}

bool contains(const std::vector<double>& angles, double a) {
  return std::any_of(angles.begin(), angles.end(), [a](double b) { return std::abs(a - b) < 1e-6; });
}

std::size_t find_angle(const std::vector<double>& angles, double a) {
  for (std::size_t i = 0; i < angles.size(); ++i)
    if (std::abs(angles[i] - a) < 1e-6) return i;
  require(false, "mirrored angle not found");
  return 0;
}

}  // namespace

void mirror_planes(std::vector<double>& planes, std::vector<std::vector<double>>& candela, double axis, bool wrap_to_turn) {
  auto wrap = [&](double a) {
    if (!wrap_to_turn) return a;
    a = std::fmod(a, 360.0);
    if (a < 0) a += 360.0;
    return a >= 360.0 - 1e-6 ? 0.0 : a;
  };
  // (angle, source row): originals first, so a plane that is its own mirror keeps its row.
  std::vector<std::pair<double, std::size_t>> all;
  std::vector<double> seen;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < planes.size(); ++i) {
      double a = wrap(pass == 0 ? planes[i] : 2.0 * axis - planes[i]);
      if (contains(seen, a)) continue;
      seen.push_back(a);
      all.emplace_back(a, i);
    }
  std::sort(all.begin(), all.end());
  std::vector<std::vector<double>> rows;
  planes.clear();
  for (const auto& [a, i] : all) {
    planes.push_back(a);
    rows.push_back(candela[i]);
  }
  candela = std::move(rows);
}

void mirror_polars(std::vector<double>& polars, std::vector<std::vector<double>>& candela) {
  std::vector<double> out = polars;
  for (double p : polars)
    if (!contains(out, 180.0 - p)) out.push_back(180.0 - p);
  std::sort(out.begin(), out.end());
  for (auto& row : candela) {
    std::vector<double> mirrored(out.size());
    for (std::size_t k = 0; k < out.size(); ++k)
      mirrored[k] = contains(polars, out[k]) ? row[find_angle(polars, out[k])] : row[find_angle(polars, 180.0 - out[k])];
    row = std::move(mirrored);
  }
  polars = std::move(out);
}

PhotometricWeb::PhotometricWeb(PhotometricSystem system, std::vector<double> planes, std::vector<double> polars,
                               std::vector<std::vector<double>> candela, bool periodic)
    : system_(system),
      planes_(std::move(planes)),
      polars_(std::move(polars)),
      cd_(std::move(candela)),
      periodic_(periodic || planes_.size() == 1) {
  require(!planes_.empty() && polars_.size() >= 2, "photometric web needs >= 1 plane and >= 2 polar angles");
  require(cd_.size() == planes_.size(), "photometric web: one candela row per plane");
  for (const auto& row : cd_) require(row.size() == polars_.size(), "photometric web: row length = polar count");
  for (std::size_t i = 1; i < planes_.size(); ++i) require(planes_[i] > planes_[i - 1], "planes must increase");
  for (std::size_t j = 1; j < polars_.size(); ++j) require(polars_[j] > polars_[j - 1], "polar angles must increase");
  require(polars_.front() >= -kEps && polars_.back() <= 180.0 + kEps, "polar angles must lie in [0, 180]");
  if (periodic_ && planes_.size() > 1)
    require(planes_.back() - planes_.front() <= 360.0 + kEps, "periodic planes must span at most 360 degrees");
  build_cells();
  const double step = (polars_.back() - polars_.front()) / double(polars_.size() - 1);
  bool even = step > 0;
  for (std::size_t j = 0; j < polars_.size() && even; ++j)
    even = std::abs(polars_[j] - (polars_.front() + double(j) * step)) <= 1e-9 * step;
  polar_step_ = even ? step : 0.0;
}

std::size_t PhotometricWeb::polar_interval(double theta) const {
  const std::size_t last = polars_.size() - 2;
  if (polar_step_ <= 0) {
    const std::size_t j = static_cast<std::size_t>(std::upper_bound(polars_.begin(), polars_.end(), theta) - polars_.begin());
    return std::clamp<std::size_t>(j, 1, polars_.size() - 1) - 1;
  }
  // The division's guess, then the table's own comparisons (the same j as upper_bound).
  std::size_t j = std::min(last, static_cast<std::size_t>(std::max(0.0, (theta - polars_.front()) / polar_step_)));
  while (j < last && polars_[j + 1] <= theta) ++j;
  while (j > 0 && polars_[j] > theta) --j;
  return j;
}

double PhotometricWeb::polar_angle(const glm::dvec3& d) const {
  return std::acos(std::clamp(glm::dot(d, axes_of(system_).pole), -1.0, 1.0)) / kDeg;
}

glm::dvec2 PhotometricWeb::angles(const glm::dvec3& d) const {
  Axes a = axes_of(system_);
  double theta = polar_angle(d);
  double phi = std::atan2(glm::dot(d, a.side), glm::dot(d, a.ref)) / kDeg;  // (-180, 180]
  if (periodic_ && phi < 0) phi += 360.0;
  return {phi, theta};
}

glm::dvec3 PhotometricWeb::direction(double phi_deg, double theta_deg) const {
  Axes a = axes_of(system_);
  double p = phi_deg * kDeg, t = theta_deg * kDeg;
  return std::cos(t) * a.pole + std::sin(t) * (std::cos(p) * a.ref + std::sin(p) * a.side);
}

bool PhotometricWeb::locate(double phi, double theta, std::size_t* plane, double* s, std::size_t* polar, double* t) const {
  if (theta < polars_.front() - kEps || theta > polars_.back() + kEps) return false;
  theta = std::clamp(theta, polars_.front(), polars_.back());
  const std::size_t j = polar_interval(theta);
  *polar = j;
  *t = (theta - polars_[j]) / (polars_[j + 1] - polars_[j]);
  const std::size_t n = planes_.size();
  if (n == 1) {
    *plane = 0;
    *s = 0;
    return true;
  }
  if (periodic_) {
    const double base = planes_.front();
    phi = base + std::fmod(std::fmod(phi - base, 360.0) + 360.0, 360.0);
    if (phi >= planes_.back()) {  // wrap interval [last, first + 360]
      double width = planes_.front() + 360.0 - planes_.back();
      *plane = n - 1;
      *s = width > kEps ? std::clamp((phi - planes_.back()) / width, 0.0, 1.0) : 0.0;
      return true;
    }
  } else if (phi < planes_.front() - kEps || phi > planes_.back() + kEps) {
    return false;
  }
  phi = std::clamp(phi, planes_.front(), planes_.back());
  std::size_t i = static_cast<std::size_t>(std::upper_bound(planes_.begin(), planes_.end(), phi) - planes_.begin());
  i = std::clamp<std::size_t>(i, 1, n - 1) - 1;
  *plane = i;
  *s = (phi - planes_[i]) / (planes_[i + 1] - planes_[i]);
  return true;
}

double PhotometricWeb::intensity(const glm::dvec3& d) const {
  // A rotationally symmetric web needs no azimuth (locate ignores it there): no arctangent.
  const glm::dvec2 a = planes_.size() == 1 ? glm::dvec2(0.0, polar_angle(d)) : angles(d);
  std::size_t p, q;
  double s, t;
  if (!locate(a.x, a.y, &p, &s, &q, &t)) return 0.0;
  std::size_t p2 = planes_.size() == 1 ? 0 : (p + 1) % planes_.size();
  double i0 = (1 - t) * cd_[p][q] + t * cd_[p][q + 1];
  double i1 = (1 - t) * cd_[p2][q] + t * cd_[p2][q + 1];
  return (1 - s) * i0 + s * i1;
}

void PhotometricWeb::build_cells() {
  cells_.clear();
  const std::size_t n = planes_.size();
  std::size_t intervals = n == 1 ? 1 : (periodic_ ? n : n - 1);
  for (std::size_t i = 0; i < intervals; ++i) {
    std::size_t i2 = n == 1 ? 0 : (i + 1) % n;
    double phi0 = n == 1 ? 0.0 : planes_[i] * kDeg;
    double phi1 = n == 1 ? 2 * std::numbers::pi : (i + 1 < n ? planes_[i + 1] : planes_[0] + 360.0) * kDeg;
    for (std::size_t j = 0; j + 1 < polars_.size(); ++j) {
      double t0 = polars_[j] * kDeg, t1 = polars_[j + 1] * kDeg;
      double ja = linear_sin_integral(t0, t1, cd_[i][j], cd_[i][j + 1]);
      double jb = linear_sin_integral(t0, t1, cd_[i2][j], cd_[i2][j + 1]);
      cells_.push_back({phi0, phi1, t0, t1, std::max(0.0, (phi1 - phi0) * 0.5 * (ja + jb))});
    }
  }
  cdf_.assign(cells_.size() + 1, 0.0);
  for (std::size_t c = 0; c < cells_.size(); ++c) cdf_[c + 1] = cdf_[c] + cells_[c].flux;
  flux_ = cdf_.back();
}

double PhotometricWeb::max_intensity() const {
  double m = 0;
  for (const auto& row : cd_)
    for (double v : row) m = std::max(m, v);
  return m;
}

void PhotometricWeb::scale(double factor) {
  require(factor >= 0, "photometric scale must be >= 0");
  for (auto& row : cd_)
    for (double& v : row) v *= factor;
  build_cells();
}

int PhotometricWeb::cell_index(double phi, double theta) const {
  std::size_t p, q;
  double s, t;
  if (!locate(phi, theta, &p, &s, &q, &t)) return -1;
  return static_cast<int>(p * (polars_.size() - 1) + q);
}

glm::dvec3 PhotometricWeb::sample(glm::dvec2 u, double* pdf) const {
  if (flux_ <= 0) {
    *pdf = 0;
    return {0, 0, -1};
  }
  double target = u.x * flux_;
  std::size_t c = static_cast<std::size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), target) - cdf_.begin());
  c = std::clamp<std::size_t>(c, 1, cells_.size()) - 1;
  while (cells_[c].flux <= 0 && c + 1 < cells_.size()) ++c;
  const Cell& cell = cells_[c];
  double v = cell.flux > 0 ? std::clamp((target - cdf_[c]) / cell.flux, 0.0, 1.0) : 0.5;
  double phi = cell.phi0 + v * (cell.phi1 - cell.phi0);
  double cos_t = std::cos(cell.theta0) + u.y * (std::cos(cell.theta1) - std::cos(cell.theta0));
  double solid = (cell.phi1 - cell.phi0) * (std::cos(cell.theta0) - std::cos(cell.theta1));
  *pdf = cell.flux / flux_ / solid;
  return direction(phi / kDeg, std::acos(std::clamp(cos_t, -1.0, 1.0)) / kDeg);
}

double PhotometricWeb::pdf(const glm::dvec3& d) const {
  if (flux_ <= 0) return 0.0;
  glm::dvec2 a = angles(d);
  int c = cell_index(a.x, a.y);
  if (c < 0) return 0.0;
  const Cell& cell = cells_[static_cast<std::size_t>(c)];
  double solid = (cell.phi1 - cell.phi0) * (std::cos(cell.theta0) - std::cos(cell.theta1));
  return solid > 0 ? cell.flux / flux_ / solid : 0.0;
}

}  // namespace vst::lights
