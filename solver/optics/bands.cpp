#include "solver/optics/bands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solver/optics/cie.h"

namespace vst::optics {
namespace {

constexpr double kNm = 1e-9;
constexpr double kVisibleLo = 380 * kNm, kVisibleHi = 780 * kNm;

// Dense Gaussian elimination with partial pivoting; the systems here are at most 67 x 67.
std::vector<double> solve_dense(std::vector<std::vector<double>> a, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
    require(std::abs(a[p][c]) > 1e-300, "band uplift system is singular");
    std::swap(a[p], a[c]);
    std::swap(b[p], b[c]);
    for (std::size_t r = c + 1; r < n; ++r) {
      double f = a[r][c] / a[c][c];
      if (f == 0) continue;
      for (std::size_t k = c; k < n; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  std::vector<double> x(n);
  for (std::size_t r = n; r-- > 0;) {
    double s = b[r];
    for (std::size_t k = r + 1; k < n; ++k) s -= a[r][k] * x[k];
    x[r] = s / a[r][r];
  }
  return x;
}

}  // namespace

BandSpectrum::BandSpectrum(int n, double value) : n_(n) {
  require(n >= 0 && n <= kMaxBands, "BandSpectrum size out of range");
  std::fill(v_.begin(), v_.begin() + n, value);
}

BandSpectrum BandSpectrum::from(std::span<const double> values) {
  BandSpectrum s(static_cast<int>(values.size()));
  std::copy(values.begin(), values.end(), s.v_.begin());
  return s;
}

BandSpectrum& BandSpectrum::operator*=(double s) {
  for (int i = 0; i < n_; ++i) v_[i] *= s;
  return *this;
}
BandSpectrum& BandSpectrum::operator*=(const BandSpectrum& o) {
  require(o.n_ == n_, "BandSpectrum sizes differ");
  for (int i = 0; i < n_; ++i) v_[i] *= o.v_[i];
  return *this;
}
BandSpectrum& BandSpectrum::operator+=(const BandSpectrum& o) {
  require(o.n_ == n_, "BandSpectrum sizes differ");
  for (int i = 0; i < n_; ++i) v_[i] += o.v_[i];
  return *this;
}

BandSet BandSet::rgb() {
  // Representative wavelengths: the dominant wavelength of each Rec.709 primary against D65,
  // computed from the CIE table (≈ 611.3, 549.1, 464.3 nm). Wavelength-dependent soot optics are
  // evaluated there: a primary's colour is what a narrow band at that wavelength looks like.
  const CieObserver& cie = CieObserver::cie1931();
  static constexpr const char* names[3] = {"R", "G", "B"};
  static constexpr double weights[3] = {kLumaR, kLumaG, kLumaB};
  BandSet set;
  set.mode_ = Mode::Rgb;
  for (int c = 0; c < 3; ++c) {
    auto lambda = cie.dominant_wavelength(rec709_primary(c), d65_white());
    require(lambda.has_value(), "Rec.709 primary has no dominant wavelength");
    set.bands_.push_back(Band{names[c], *lambda, kVisibleLo, kVisibleHi, weights[c]});
  }
  return set;
}

BandSet BandSet::spectral(int n) {
  require(n >= 1 && n <= kMaxBands, "spectral band count out of range");
  const CieObserver& cie = CieObserver::cie1931();
  BandSet set;
  set.mode_ = Mode::Spectral;
  const double width = (kVisibleHi - kVisibleLo) / n;
  const double v_total = cie.integrate(kVisibleLo, kVisibleHi).y;
  std::vector<glm::dvec3> band_xyz(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double lo = kVisibleLo + i * width, hi = lo + width;
    band_xyz[static_cast<std::size_t>(i)] = cie.integrate(lo, hi);
    char name[32];
    std::snprintf(name, sizeof name, "%.0f-%.0fnm", lo / kNm, hi / kNm);
    set.bands_.push_back(Band{name, 0.5 * (lo + hi), lo, hi, band_xyz[static_cast<std::size_t>(i)].y / v_total});
  }
  // Downlift: rgb = diag(1/rgb_E) M_709 sum_i v_i XYZ_i (a flat spectrum gives R = G = B = 1).
  const glm::dmat3 m = xyz_to_rec709();
  glm::dvec3 rgb_flat(0);
  for (const auto& c : band_xyz) rgb_flat += m * c;
  set.downlift_.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < band_xyz.size(); ++i) {
    glm::dvec3 r = (m * band_xyz[i]) / rgb_flat;
    set.downlift_[i] = {r.x, r.y, r.z};
  }
  // Uplift: min sum (v_{i+1} - v_i)^2 subject to downlift(v) = rgb. KKT system
  // [2 L  A^T; A  0] [v; mu] = [0; rgb], L = D^T D (first differences), A = downlift^T.
  const std::size_t nn = static_cast<std::size_t>(n), size = nn + 3;
  std::vector<std::vector<double>> kkt(size, std::vector<double>(size, 0.0));
  for (std::size_t i = 0; i + 1 < nn; ++i) {
    kkt[i][i] += 2;
    kkt[i + 1][i + 1] += 2;
    kkt[i][i + 1] -= 2;
    kkt[i + 1][i] -= 2;
  }
  for (std::size_t i = 0; i < nn; ++i)
    for (std::size_t k = 0; k < 3; ++k) kkt[i][nn + k] = kkt[nn + k][i] = set.downlift_[i][k];
  set.uplift_.assign(nn, {0, 0, 0});
  if (n < 3) {
    // Fewer bands than colour channels: the constraint cannot be met; use the flat spectrum
    // of the colour's luminance (documented limit of 1- and 2-band "spectral" sets).
    for (std::size_t i = 0; i < nn; ++i) set.uplift_[i] = {kLumaR, kLumaG, kLumaB};
    return set;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<double> rhs(size, 0.0);
    rhs[nn + k] = 1.0;
    std::vector<double> x = solve_dense(kkt, rhs);
    for (std::size_t i = 0; i < nn; ++i) set.uplift_[i][k] = x[i];
  }
  return set;
}

BandSet BandSet::grey() {
  BandSet set;
  set.mode_ = Mode::Grey;
  set.bands_.push_back(Band{"grey", 0.0, 0.0, 0.0, 1.0});
  return set;
}

BandSet BandSet::from_settings(const SolverSettings& s) {
  switch (s.bands) {
    case Mode::Rgb: return rgb();
    case Mode::Grey: return grey();
    case Mode::Spectral: break;
  }
  if (s.spectral_bands < 1 || s.spectral_bands > kMaxBands) {
    SourceLocation where = s.where;
    where.key = "solver.spectral_bands";
    throw Error(ErrorCategory::CaseFile, "spectral_bands must be between 1 and " + std::to_string(kMaxBands), where);
  }
  return spectral(s.spectral_bands);
}

std::string BandSet::name() const { return to_string(mode_); }

double BandSet::luminance(std::span<const double> v) const {
  require(v.size() == bands_.size(), "band count mismatch in luminance()");
  double y = 0;
  for (std::size_t i = 0; i < v.size(); ++i) y += bands_[i].luminance_weight * v[i];
  return y;
}

BandSpectrum BandSet::from_rgb(const Rgb& rgb) const {
  BandSpectrum out(size());
  switch (mode_) {
    case Mode::Rgb: out[0] = rgb.x, out[1] = rgb.y, out[2] = rgb.z; break;
    case Mode::Grey: out[0] = rec709_luminance(rgb); break;
    case Mode::Spectral:
      for (int i = 0; i < size(); ++i) {
        const auto& u = uplift_[static_cast<std::size_t>(i)];
        out[i] = std::max(0.0, u[0] * rgb.x + u[1] * rgb.y + u[2] * rgb.z);
      }
      break;
  }
  return out;
}

BandSpectrum BandSet::emission(const Rgb& color, double luminance_value) const {
  BandSpectrum v = from_rgb(color);
  double y = luminance(v);
  require(y > 0, "emission colour has no luminance");
  return v * (luminance_value / y);
}

Rgb BandSet::to_rgb(std::span<const double> v) const {
  require(v.size() == bands_.size(), "band count mismatch in to_rgb()");
  switch (mode_) {
    case Mode::Rgb: return {v[0], v[1], v[2]};
    case Mode::Grey: return Rgb(v[0]);
    case Mode::Spectral: {
      Rgb rgb(0);
      for (std::size_t i = 0; i < v.size(); ++i) rgb += Rgb(downlift_[i][0], downlift_[i][1], downlift_[i][2]) * v[i];
      return rgb;
    }
  }
  return Rgb(0);
}

}  // namespace vst::optics
