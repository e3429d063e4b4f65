#pragma once
// Monte Carlo estimates: sample mean and standard error per band, accumulated so that the
// result does not depend on how samples were split among threads.
//
// | quantity   | symbol      | unit             | definition                                        |
// |------------|-------------|------------------|---------------------------------------------------|
// | mean       | F_N         | the sample's     | (1/N) sum_i F_i                                   |
// | std_error  | s / sqrt(N) | same             | s^2 = sum_i (F_i - F_N)^2 / (N - 1) (unbiased)     |
// |            |             |                  | 0 for N < 2; the error of F_N for i.i.d. samples  |
//
// Method: Welford's update per sample and Chan, Golub & LeVeque's pairwise merge (1979) of
// partial accumulators. Callers split samples into fixed blocks (kBlockSamples) and merge
// the blocks in block order, so the floating-point result is bit-identical for any thread
// count (DESIGN.md, "Scaling out").
#include <cstdint>
#include <functional>
#include <string>

#include "solver/optics/bands.h"

namespace vst::montecarlo {

using optics::BandSpectrum;

// Samples per deterministic block of a parallel estimate.
inline constexpr int kBlockSamples = 64;

struct Estimate {
  BandSpectrum mean, std_error;
  std::uint64_t samples = 0;
  // Scalar summary (e.g. luminance Y = sum w_b F_b): its own mean and standard error from the
  // per-sample weighted sums (the bands of one sample are correlated). 0 without weights.
  double weighted_mean = 0, weighted_std_error = 0;
};

class SampleStats {
public:
  SampleStats() = default;
  // weights: optional per-band weights of the scalar summary (size bands, or empty).
  explicit SampleStats(int bands, const double* weights = nullptr);

  // Adds one sample (bands values). Each must be finite and >= 0: otherwise
  // vst::Error(Numerical) with where() + the band and value.
  void add(const BandSpectrum& sample, const std::function<std::string()>& where);
  void merge(const SampleStats& other);  // Chan et al. pairwise update
  Estimate estimate() const;
  std::uint64_t count() const { return n_; }

private:
  int bands_ = 0;
  bool weighted_ = false;
  std::uint64_t n_ = 0;
  BandSpectrum weights_, mean_, m2_;
  double wmean_ = 0, wm2_ = 0;
};

// Throws vst::Error(Numerical) unless every band value is finite and >= 0.
void check_sample(const BandSpectrum& sample, const std::function<std::string()>& where);

}  // namespace vst::montecarlo
