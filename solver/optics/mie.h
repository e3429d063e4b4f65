#pragma once
// Lorenz-Mie scattering by a homogeneous sphere (Bohren & Huffman 1983, ch. 4; Wiscombe 1979
// NCAR/TN-140+STR and 1980 Appl. Opt. 19:1505).
//
// | parameter | symbol | unit | range / meaning                                              |
// |-----------|--------|------|--------------------------------------------------------------|
// | index     | m      | -    | m = n - i k, n > 0, k >= 0 (k > 0 absorbs)                   |
// | size      | x      | -    | 2 pi r / lambda (r radius, lambda in the medium), 1e-3..2e4  |
// | cosine    | mu     | -    | cos of the scattering angle, 1 = forward                     |
// | results   | Q_ext, Q_sca, Q_abs, Q_back | - | efficiencies: cross section / (pi r^2)   |
// |           | g      | -    | asymmetry <cos theta> of the phase function                  |
// |           | S1, S2 | -    | amplitudes, perpendicular / parallel polarisation            |
//
// Sign convention: m = n - i k belongs to the time factor e^{+i omega t} of van de Hulst and
// Wiscombe's MIEV0 (a wave exp(i(omega t - m k0 z)) decays for k > 0). Bohren & Huffman write
// the same material as m = n + i k with e^{-i omega t}; internally the coefficients are computed
// in B&H's form with conj(m) and conjugated back, so a_n, b_n, S1, S2 returned here are in
// the van de Hulst convention (Im S(0) > 0 for a dielectric). Efficiencies, g and the phase
// function do not depend on the convention.
//
// Numerics: N_stop = x + 4.05 x^{1/3} + 2 terms (Wiscombe 1980). D_n(mx) = psi_n'/psi_n by
// downward recurrence (B&H 4.89) started at N_stop with its exact value from Lentz's continued
// fraction (Lentz 1976, Appl. Opt. 15:668) - stable for any |m| x and Im(m) x. psi_n(x) comes
// from D_n(x) (psi_n = psi_{n-1} / (D_n(x) + n/x)), chi_n(x) from upward recurrence (dominant,
// stable). The numerators are written psi_n (D_n(mx)/m - D_n(x)) so that the small-x
// cancellation of (D/m + n/x) psi_n - psi_{n-1} never happens: x = 1e-3 keeps full precision.
#include <complex>
#include <utility>
#include <vector>

namespace vst::optics {

using Complex = std::complex<double>;

struct MieEfficiencies {
  double Q_ext = 0, Q_sca = 0, Q_abs = 0, Q_back = 0;
  double g = 0;   // asymmetry parameter
  int terms = 0;  // N_stop
};

int mie_terms(double x);  // Wiscombe's N_stop

class MieSphere {
public:
  MieSphere(Complex m, double x);  // m = n - i k; requires n > 0, k >= 0, x > 0

  Complex m() const { return m_; }
  double x() const { return x_; }
  const MieEfficiencies& efficiencies() const { return eff_; }
  int terms() const { return static_cast<int>(a_.size()); }
  Complex a(int n) const { return a_[static_cast<std::size_t>(n - 1)]; }  // n = 1..terms
  Complex b(int n) const { return b_[static_cast<std::size_t>(n - 1)]; }

  // Scattering amplitudes S1 (perpendicular), S2 (parallel) at mu = cos(theta).
  std::pair<Complex, Complex> amplitudes(double mu) const;
  // (|S1|^2 + |S2|^2) / 2: what adds over a size distribution (MIEV.doc).
  double unpolarized_intensity(double mu) const;
  // Phase function normalised to ∫ p dOmega = 1: p = (|S1|^2+|S2|^2) / (2 pi x^2 Q_sca).
  double phase_function(double mu) const;

private:
  Complex m_;
  double x_;
  std::vector<Complex> a_, b_;
  MieEfficiencies eff_;
};

inline MieEfficiencies mie_efficiencies(Complex m, double x) { return MieSphere(m, x).efficiencies(); }

// Logarithmic derivative D_n(z) = psi_n'(z)/psi_n(z), n = 0..n_max, by Lentz's continued fraction
// at n_max and downward recurrence. Exposed for tests.
std::vector<Complex> log_derivative(Complex z, int n_max);

}  // namespace vst::optics
