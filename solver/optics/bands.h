#pragma once
// Band sets: the few bands light is carried in, and how band values relate to photometry.
//
// | mode     | bands | band value unit              | representative wavelength        | Y weight w_i                |
// |----------|-------|------------------------------|----------------------------------|-----------------------------|
// | rgb      | 3     | cd/m^2 (linear Rec.709 R,G,B)| dominant wavelength of the       | 0.2126, 0.7152, 0.0722      |
// |          |       |                              | primary vs D65 (≈ 611/549/464 nm)| (ITU-R BT.709)              |
// | spectral | N     | cd/m^2 of an equal-energy    | band centre; bands split         | ∫_band V dλ / ∫_380^780 V dλ |
// |          |       | spectrum at that band level  | 380-780 nm evenly                |                             |
// | grey     | 1     | W m^-2 sr^-1 (thermal)       | none (0): grey, all wavelengths  | 1 (no photometry)           |
//
// In every photometric mode, luminance Y = sum_i w_i v_i is in cd/m^2 when the band values v_i
// are radiances, in cd for intensities and in lux for irradiances, so the solvers can treat the
// bands as independent grey problems. A spectral band value is the band-mean spectral radiance
// times K_m ∫_380^780 V dλ (683 lm/W × 106.86 nm): a flat spectrum with all v_i = Y has luminance Y.
//
// RGB colours (reflectances, light and emission colours) enter spectral mode through
// from_rgb(): the smoothest band spectrum (least squared first differences) whose RGB equals
// the given triple, clipped at 0 (saturated colours lose a little saturation). Band RGB is taken through the CIE 1931 observer and the Rec.709 matrix,
// normalised per channel so a flat spectrum is R = G = B (white E instead of D65 — the small
// chromatic shift is the price of grey reflectances staying exactly flat).
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/case.h"

namespace vst::optics {

inline constexpr int kMaxBands = 64;

// Fixed-capacity band values: lights and emitters return these per sample without allocating.
class BandSpectrum {
public:
  BandSpectrum() = default;
  explicit BandSpectrum(int n, double value = 0.0);
  static BandSpectrum from(std::span<const double> values);
  int size() const { return n_; }
  double& operator[](int i) { return v_[static_cast<std::size_t>(i)]; }
  double operator[](int i) const { return v_[static_cast<std::size_t>(i)]; }
  std::span<const double> values() const { return {v_.data(), static_cast<std::size_t>(n_)}; }
  std::span<double> values() { return {v_.data(), static_cast<std::size_t>(n_)}; }
  BandSpectrum& operator*=(double s);
  BandSpectrum& operator*=(const BandSpectrum& o);
  BandSpectrum& operator+=(const BandSpectrum& o);
  friend BandSpectrum operator*(BandSpectrum a, double s) { return a *= s; }
  friend BandSpectrum operator*(double s, BandSpectrum a) { return a *= s; }
  friend BandSpectrum operator*(BandSpectrum a, const BandSpectrum& b) { return a *= b; }
  friend BandSpectrum operator+(BandSpectrum a, const BandSpectrum& b) { return a += b; }

private:
  int n_ = 0;
  std::array<double, kMaxBands> v_{};
};

struct Band {
  std::string name;             // "R", "G", "B", "380-405nm", "grey"
  double wavelength = 0;        // m, where wavelength-dependent optics (Mie, RDG, lambda^-a) are evaluated
  double lo = 0, hi = 0;        // m, spectral extent (rgb and grey: the whole 380-780 nm / 0)
  double luminance_weight = 0;  // w_i in Y = sum w_i v_i
};

class BandSet {
public:
  using Mode = vst::BandMode;  // the case's [solver] bands, one enum, no mapping

  static BandSet rgb();
  static BandSet spectral(int n);  // 1 <= n <= kMaxBands
  static BandSet grey();
  // From [solver] bands / spectral_bands; throws vst::Error(CaseFile) at settings.where.
  static BandSet from_settings(const SolverSettings& settings);

  Mode mode() const { return mode_; }
  std::string name() const;
  int size() const { return static_cast<int>(bands_.size()); }
  const Band& operator[](int i) const { return bands_[static_cast<std::size_t>(i)]; }
  const std::vector<Band>& bands() const { return bands_; }
  bool photometric() const { return mode_ != Mode::Grey; }

  // Y = sum w_i v_i (cd/m^2, cd or lx); in grey mode the single band value itself.
  double luminance(std::span<const double> values) const;
  double luminance(const BandSpectrum& v) const { return luminance(v.values()); }
  // A reflectance-like linear RGB triple as band values (rgb: itself; spectral: smoothest
  // spectrum, clipped at 0, see above; grey: its BT.709 luminance).
  BandSpectrum from_rgb(const Rgb& rgb) const;
  // An emission of linear-RGB chromaticity `color` scaled so that its luminance is `luminance`.
  // Throws Internal if color has no luminance (callers validate user colours first).
  BandSpectrum emission(const Rgb& color, double luminance) const;
  // Linear Rec.709 RGB of band values (for images); grey: (v, v, v).
  Rgb to_rgb(std::span<const double> values) const;
  Rgb to_rgb(const BandSpectrum& v) const { return to_rgb(v.values()); }

private:
  Mode mode_ = Mode::Rgb;
  std::vector<Band> bands_;
  std::vector<std::array<double, 3>> uplift_;    // spectral: band i = sum_k uplift_[i][k] rgb_k
  std::vector<std::array<double, 3>> downlift_;  // spectral: rgb_k = sum_i downlift_[i][k] v_i
};

}  // namespace vst::optics
