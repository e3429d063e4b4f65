#include "solver/montecarlo/estimate.h"

#include <cmath>

#include "core/error.h"

namespace vst::montecarlo {

SampleStats::SampleStats(int bands, const double* weights)
    : bands_(bands), weighted_(weights != nullptr), weights_(bands), mean_(bands), m2_(bands) {
  if (weights)
    for (int b = 0; b < bands; ++b) weights_[b] = weights[b];
}

void check_sample(const BandSpectrum& s, const std::function<std::string()>& where) {
  for (int b = 0; b < s.size(); ++b) {
    const double v = s[b];
    if (std::isfinite(v) && v >= 0) continue;
    throw Error(ErrorCategory::Numerical,
                where() + ": band " + std::to_string(b) + " sample " + std::to_string(v) + " is " +
                    (std::isfinite(v) ? "negative" : "not finite"));
  }
}

void SampleStats::add(const BandSpectrum& s, const std::function<std::string()>& where) {
  require(s.size() == bands_, "SampleStats::add: band count differs");
  check_sample(s, where);
  ++n_;
  const double inv = 1.0 / static_cast<double>(n_);
  double y = 0;
  for (int b = 0; b < bands_; ++b) {
    // Welford: the running mean and sum of squared deviations, stable for any N.
    const double d = s[b] - mean_[b];
    mean_[b] += d * inv;
    m2_[b] += d * (s[b] - mean_[b]);
    y += weights_[b] * s[b];
  }
  if (weighted_) {
    const double d = y - wmean_;
    wmean_ += d * inv;
    wm2_ += d * (y - wmean_);
  }
}

void SampleStats::merge(const SampleStats& o) {
  if (o.n_ == 0) return;
  if (n_ == 0) {
    *this = o;
    return;
  }
  require(o.bands_ == bands_, "SampleStats::merge: band count differs");
  const double na = static_cast<double>(n_), nb = static_cast<double>(o.n_), n = na + nb;
  for (int b = 0; b < bands_; ++b) {
    const double d = o.mean_[b] - mean_[b];
    mean_[b] += d * nb / n;
    m2_[b] += o.m2_[b] + d * d * na * nb / n;
  }
  const double d = o.wmean_ - wmean_;
  wmean_ += d * nb / n;
  wm2_ += o.wm2_ + d * d * na * nb / n;
  n_ += o.n_;
}

Estimate SampleStats::estimate() const {
  Estimate e;
  e.samples = n_;
  e.mean = mean_;
  e.std_error = BandSpectrum(bands_);
  if (n_ >= 2) {
    const double n = static_cast<double>(n_);
    for (int b = 0; b < bands_; ++b) e.std_error[b] = std::sqrt(std::max(m2_[b], 0.0) / (n - 1) / n);
    if (weighted_) e.weighted_std_error = std::sqrt(std::max(wm2_, 0.0) / (n - 1) / n);
  }
  if (weighted_) e.weighted_mean = wmean_;
  return e;
}

}  // namespace vst::montecarlo
