#include "solver/optics/cie.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <glm/matrix.hpp>

#include "core/data_dir.h"
#include "core/error.h"

namespace vst::optics {
namespace {

constexpr double kNm = 1e-9;

[[noreturn]] void table_error(const std::filesystem::path& file, int line, const std::string& what) {
  throw Error(ErrorCategory::InputFile, "CIE table: " + what, SourceLocation{file.string(), line, 0, {}});
}

}  // namespace

const CieObserver& CieObserver::cie1931() {
  // Immutable once built; C++ guarantees thread-safe initialisation of the static.
  // $VST_DATA_DIR, the installed share/vst, or the build's source data folder (core/data_dir.h).
  static const CieObserver table = [] { return from_file(find_data_file("cie1931_2deg_5nm.csv", VST_DATA_DIR)); }();
  return table;
}

CieObserver CieObserver::from_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(ErrorCategory::InputFile, "cannot open CIE table", SourceLocation{file.string(), 0, 0, {}});
  CieObserver t;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty() || text[0] == '#') continue;
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream row(text);
    double nm, x, y, z;
    if (!(row >> nm >> x >> y >> z)) table_error(file, line, "expected 4 numbers 'wavelength_nm,xbar,ybar,zbar'");
    if (!t.lambda_.empty()) {
      double step = nm * kNm - t.lambda_.back();
      double first_step = t.lambda_.size() > 1 ? t.lambda_[1] - t.lambda_[0] : step;
      if (step <= 0 || std::abs(step - first_step) > 1e-3 * first_step)
        table_error(file, line, "wavelengths must increase in equal steps");
    }
    t.lambda_.push_back(nm * kNm);
    t.xyz_.emplace_back(x, y, z);
  }
  if (t.lambda_.size() < 2) table_error(file, line, "fewer than two rows");
  return t;
}

double CieObserver::min_wavelength() const { return lambda_.front(); }
double CieObserver::max_wavelength() const { return lambda_.back(); }

glm::dvec3 CieObserver::xyz_bar(double wavelength) const {
  if (wavelength < lambda_.front() || wavelength > lambda_.back()) return glm::dvec3(0);
  double step = lambda_[1] - lambda_[0];
  double f = (wavelength - lambda_.front()) / step;
  std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(f), lambda_.size() - 2);
  double t = f - static_cast<double>(i);
  return (1 - t) * xyz_[i] + t * xyz_[i + 1];
}

glm::dvec3 CieObserver::integrate(double lo, double hi) const {
  // Exact integral of the piecewise-linear interpolant: trapezoids on the clipped pieces.
  glm::dvec3 sum(0);
  lo = std::max(lo, lambda_.front());
  hi = std::min(hi, lambda_.back());
  for (std::size_t i = 0; i + 1 < lambda_.size() && lo < hi; ++i) {
    double a = std::max(lo, lambda_[i]), b = std::min(hi, lambda_[i + 1]);
    if (b <= a) continue;
    sum += 0.5 * (b - a) * (xyz_bar(a) + xyz_bar(b));
  }
  return sum;
}

glm::dvec3 CieObserver::integrate_weighted(double lo, double hi) const {
  // Integrand (linear) * lambda is quadratic on each piece: Simpson's rule is exact.
  glm::dvec3 sum(0);
  lo = std::max(lo, lambda_.front());
  hi = std::min(hi, lambda_.back());
  for (std::size_t i = 0; i + 1 < lambda_.size() && lo < hi; ++i) {
    double a = std::max(lo, lambda_[i]), b = std::min(hi, lambda_[i + 1]);
    if (b <= a) continue;
    double m = 0.5 * (a + b);
    sum += (b - a) / 6.0 * (xyz_bar(a) * a + 4.0 * xyz_bar(m) * m + xyz_bar(b) * b);
  }
  return sum;
}

glm::dvec2 CieObserver::locus(double wavelength) const {
  glm::dvec3 c = xyz_bar(wavelength);
  double s = c.x + c.y + c.z;
  return s > 0 ? glm::dvec2(c.x / s, c.y / s) : glm::dvec2(0);
}

std::optional<double> CieObserver::dominant_wavelength(glm::dvec2 xy, glm::dvec2 white) const {
  glm::dvec2 d = xy - white;
  auto cross = [](glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; };
  // Walk the locus; a segment p0-p1 is hit where the ray white + t d (t > 0) crosses it.
  // Near 700-780 nm the locus stalls at one point (all ratios constant): skip zero-length pieces.
  std::optional<double> best;
  double best_t = 0;
  for (std::size_t i = 0; i + 1 < lambda_.size(); ++i) {
    glm::dvec2 p0 = locus(lambda_[i]), p1 = locus(lambda_[i + 1]);
    glm::dvec2 e = p1 - p0;
    double den = cross(d, e);
    if (std::abs(den) < 1e-15) continue;
    glm::dvec2 w = p0 - white;
    double t = cross(w, e) / den;  // along the ray
    double s = cross(w, d) / den;  // along the segment
    if (t > 0 && s >= 0 && s <= 1 && (!best || t < best_t)) {
      best = lambda_[i] + s * (lambda_[i + 1] - lambda_[i]);
      best_t = t;
    }
  }
  return best;
}

glm::dvec2 rec709_primary(int channel) {
  static constexpr double xy[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
  return {xy[channel][0], xy[channel][1]};
}

glm::dvec2 d65_white() { return {0.3127, 0.3290}; }

glm::dmat3 rec709_to_xyz() {
  // Columns are the primaries' XYZ (Y = 1 each), scaled so that R = G = B = 1 gives D65 with Y = 1.
  auto xyz_of = [](glm::dvec2 c) { return glm::dvec3(c.x / c.y, 1.0, (1 - c.x - c.y) / c.y); };
  glm::dmat3 p(xyz_of(rec709_primary(0)), xyz_of(rec709_primary(1)), xyz_of(rec709_primary(2)));
  glm::dvec3 s = glm::inverse(p) * xyz_of(d65_white());
  return glm::dmat3(p[0] * s.x, p[1] * s.y, p[2] * s.z);
}

glm::dmat3 xyz_to_rec709() { return glm::inverse(rec709_to_xyz()); }

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double linear_to_srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

}  // namespace vst::optics
