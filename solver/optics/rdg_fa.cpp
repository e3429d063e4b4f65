#include "solver/optics/rdg_fa.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.h"
#include "solver/optics/polydisperse.h"
#include "solver/optics/quadrature.h"

namespace vst::optics {

double fractal_radius_of_gyration(const FractalAggregate& a) {
  return 0.5 * a.primary_diameter * std::pow(a.primaries / a.fractal_prefactor, 1.0 / a.fractal_dimension);
}

double fractal_structure_factor(double q2_rg2, double d_f) {
  if (q2_rg2 <= 1.5 * d_f) return std::exp(-q2_rg2 / 3.0);
  return std::pow(3.0 * d_f / (2.0 * std::numbers::e * q2_rg2), 0.5 * d_f);
}

AggregateOptics rdg_fa(Complex m, double wavelength, const FractalAggregate& agg, double particle_density,
                       int phase_angles) {
  require(wavelength > 0 && particle_density > 0, "rdg_fa: lambda, rho > 0");
  require(agg.primary_diameter > 0 && agg.primaries >= 1 && agg.fractal_dimension >= 1 && agg.fractal_dimension <= 3 &&
              agg.fractal_prefactor > 0,
          "rdg_fa: d_p > 0, N >= 1, 1 <= D_f <= 3, k_f > 0");
  const double k = 2.0 * std::numbers::pi / wavelength;
  const double x_p = 0.5 * k * agg.primary_diameter;
  const double N = agg.primaries;
  const double rg = fractal_radius_of_gyration(agg);
  const double kr2 = k * k * rg * rg;

  // q^2 R_g^2 = 2 k^2 R_g^2 (1 - mu). Integrate S (1 + mu^2)/2 and mu S (1 + mu^2)/2 over mu,
  // piecewise where S is smooth (the Guinier / power-law switch is a kink).
  std::vector<double> breaks = {-1.0};
  const double mu_switch = 1.0 - 1.5 * agg.fractal_dimension / (2.0 * kr2);
  if (mu_switch > -1.0 && mu_switch < 1.0) breaks.push_back(mu_switch);
  breaks.push_back(1.0);
  double s0 = 0, s1 = 0;
  static const GaussLegendreRule gl = gauss_legendre(32);
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    double c = 0.5 * (breaks[b] + breaks[b + 1]), h = 0.5 * (breaks[b + 1] - breaks[b]);
    for (std::size_t q = 0; q < gl.x.size(); ++q) {
      double mu = c + h * gl.x[q];
      double f = fractal_structure_factor(2.0 * kr2 * (1.0 - mu), agg.fractal_dimension) * 0.5 * (1.0 + mu * mu);
      s0 += gl.w[q] * h * f;
      s1 += gl.w[q] * h * f * mu;
    }
  }

  AggregateOptics out;
  out.radius_of_gyration = rg;
  const double x3 = x_p * x_p * x_p;
  out.C_abs = N * 4.0 * std::numbers::pi * x3 * absorption_function(m) / (k * k);
  out.C_sca = N * N * x3 * x3 * scattering_function(m) / (k * k) * 2.0 * std::numbers::pi * s0;
  const double d = agg.primary_diameter;
  const double mass = N * particle_density * std::numbers::pi / 6.0 * d * d * d;
  out.bulk.mass_absorption = out.C_abs / mass;
  out.bulk.mass_scattering = out.C_sca / mass;
  out.bulk.mass_extinction = (out.C_abs + out.C_sca) / mass;
  out.bulk.albedo = out.C_sca / (out.C_abs + out.C_sca);
  out.bulk.g = s1 / s0;
  if (phase_angles > 0) {
    std::vector<double> mu = phase_mu_grid(phase_angles);
    std::vector<double> p(mu.size());
    for (std::size_t j = 0; j < mu.size(); ++j)
      p[j] = fractal_structure_factor(2.0 * kr2 * (1.0 - mu[j]), agg.fractal_dimension) * (1.0 + mu[j] * mu[j]);
    out.phase.emplace(mu, p);
  }
  return out;
}

}  // namespace vst::optics
