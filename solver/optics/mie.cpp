#include "solver/optics/mie.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vst::optics {

int mie_terms(double x) {
  // Wiscombe's (1980) criterion for 8 < x < 4200, used everywhere: it errs on the safe side for
  // small x (>= 2 terms) and exceeds his 4200 < x < 20000 rule by only 0.05 x^{1/3} terms.
  return std::max(2, static_cast<int>(x + 4.05 * std::cbrt(x) + 2.0));
}

std::vector<Complex> log_derivative(Complex z, int n_max) {
  require(std::abs(z) > 0 && n_max >= 0, "log_derivative: z != 0");
  // r_N = j_{N-1}(z)/j_N(z) = b_0 - 1/(b_1 - 1/(b_2 - ...)), b_k = (2(N+k)+1)/z, evaluated by the
  // modified Lentz algorithm (Thompson & Barnett 1986, J. Comput. Phys. 64:490).
  const double tiny = 1e-300;
  const Complex inv_z = 1.0 / z;
  auto b = [&](int k) { return static_cast<double>(2 * (n_max + k) + 1) * inv_z; };
  Complex f = b(0);
  if (f == 0.0) f = tiny;
  Complex c = f, d = 0.0;
  const int max_iter = 100000 + 10 * static_cast<int>(std::abs(z));
  bool converged = false;
  for (int k = 1; k < max_iter; ++k) {
    d = b(k) - d;
    if (d == 0.0) d = tiny;
    c = b(k) - 1.0 / c;
    if (c == 0.0) c = tiny;
    d = 1.0 / d;
    Complex delta = c * d;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-16) {
      converged = true;
      break;
    }
  }
  require(converged, "Lentz continued fraction for D_n did not converge");
  std::vector<Complex> D(static_cast<std::size_t>(n_max) + 1);
  D[static_cast<std::size_t>(n_max)] = f - static_cast<double>(n_max) * inv_z;
  // Downward recurrence D_{n-1} = n/z - 1/(D_n + n/z) (B&H eq. 4.89): errors shrink downwards.
  for (int n = n_max; n >= 1; --n) {
    Complex nz = static_cast<double>(n) * inv_z;
    Complex den = D[static_cast<std::size_t>(n)] + nz;
    if (den == 0.0) den = tiny;  // z exactly at a zero of psi_{n-1}: D_{n-1} -> infinity
    D[static_cast<std::size_t>(n - 1)] = nz - 1.0 / den;
  }
  return D;
}

MieSphere::MieSphere(Complex m, double x) : m_(m), x_(x) {
  require(m.real() > 0 && m.imag() <= 0, "Mie: refractive index must be m = n - i k with n > 0, k >= 0");
  require(x > 0 && std::isfinite(x), "Mie: size parameter must be positive");
  const int N = mie_terms(x);
  const Complex m_bh = std::conj(m);  // B&H convention n + i k
  const std::vector<Complex> Dmx = log_derivative(m_bh * x, N);
  const std::vector<Complex> Dx = log_derivative(Complex(x, 0.0), N);

  a_.resize(static_cast<std::size_t>(N));
  b_.resize(static_cast<std::size_t>(N));
  double psi_prev = std::sin(x);                            // psi_0
  double chi_prev2 = -std::sin(x), chi_prev = std::cos(x);  // chi_{-1}, chi_0
  const Complex I(0.0, 1.0);
  for (int n = 1; n <= N; ++n) {
    const std::size_t i = static_cast<std::size_t>(n);
    const double nx = n / x;
    const double dx = Dx[i].real();
    const double psi = psi_prev / (dx + nx);
    const double chi = (2.0 * n - 1.0) / x * chi_prev - chi_prev2;
    const Complex da = Dmx[i] / m_bh, db = m_bh * Dmx[i];
    // (D/m + n/x) xi_n - xi_{n-1} with xi = psi - i chi; the psi part as psi_n (D/m - D_n(x)).
    const Complex num_a = psi * (da - dx), num_b = psi * (db - dx);
    const Complex den_a = num_a - I * ((da + nx) * chi - chi_prev);
    const Complex den_b = num_b - I * ((db + nx) * chi - chi_prev);
    a_[i - 1] = std::conj(num_a / den_a);
    b_[i - 1] = std::conj(num_b / den_b);
    psi_prev = psi;
    chi_prev2 = chi_prev;
    chi_prev = chi;
  }

  // Efficiencies and asymmetry (B&H ch. 4; Wiscombe 1980), backscatter |sum (2n+1)(-1)^n (a_n - b_n)|^2 / x^2.
  double ext = 0, sca = 0, gsum = 0;
  Complex back = 0.0;
  for (int n = 1; n <= N; ++n) {
    const Complex an = a(n), bn = b(n);
    const double w = 2.0 * n + 1.0;
    ext += w * (an.real() + bn.real());
    sca += w * (std::norm(an) + std::norm(bn));
    gsum += w / (n * (n + 1.0)) * (an * std::conj(bn)).real();
    if (n < N) {
      const Complex an1 = a(n + 1), bn1 = b(n + 1);
      gsum += n * (n + 2.0) / (n + 1.0) * (an * std::conj(an1) + bn * std::conj(bn1)).real();
    }
    back += (n % 2 == 0 ? w : -w) * (an - bn);
  }
  const double x2 = x * x;
  eff_.terms = N;
  eff_.Q_ext = 2.0 / x2 * ext;
  eff_.Q_sca = 2.0 / x2 * sca;
  eff_.Q_abs = eff_.Q_ext - eff_.Q_sca;
  eff_.Q_back = std::norm(back) / x2;
  eff_.g = sca > 0 ? (4.0 / x2 * gsum) / eff_.Q_sca : 0.0;
  if (m.imag() == 0.0) eff_.Q_abs = 0.0;  // exact for real m (Q_ext = Q_sca analytically)
}

std::pair<Complex, Complex> MieSphere::amplitudes(double mu) const {
  // Angular functions pi_n, tau_n by upward recurrence (B&H 4.47).
  Complex s1 = 0.0, s2 = 0.0;
  double pi_prev = 0.0, pi_n = 1.0;
  for (int n = 1; n <= terms(); ++n) {
    const double tau_n = n * mu * pi_n - (n + 1.0) * pi_prev;
    const double w = (2.0 * n + 1.0) / (n * (n + 1.0));
    s1 += w * (a(n) * pi_n + b(n) * tau_n);
    s2 += w * (a(n) * tau_n + b(n) * pi_n);
    const double pi_next = ((2.0 * n + 1.0) * mu * pi_n - (n + 1.0) * pi_prev) / n;
    pi_prev = pi_n;
    pi_n = pi_next;
  }
  return {s1, s2};
}

double MieSphere::unpolarized_intensity(double mu) const {
  auto [s1, s2] = amplitudes(mu);
  return 0.5 * (std::norm(s1) + std::norm(s2));
}

double MieSphere::phase_function(double mu) const {
  // ∫ (|S1|^2+|S2|^2)/2 dOmega = pi x^2 Q_sca (B&H 3.23 with C_sca = Q_sca pi r^2, k r = x).
  return unpolarized_intensity(mu) / (std::numbers::pi * x_ * x_ * eff_.Q_sca);
}

}  // namespace vst::optics
