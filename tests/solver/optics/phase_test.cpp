// Phase functions: normalisation, mean cosine, Legendre moments, sampling.
#include "solver/optics/phase.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "solver/optics/mie.h"
#include "solver/optics/quadrature.h"

using namespace vst::optics;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Pieces graded towards mu = 1 so that a g = 0.98 forward peak (width ~ 1 - g) is resolved.
std::vector<double> graded_edges() {
  std::vector<double> edges = {-1.0};
  for (double d = 1.0; d > 1e-7; d *= 0.5) {
    edges.push_back(1.0 - d);
    edges.push_back(-1.0 + d);  // backward peaks (g < 0)
  }
  edges.push_back(1.0);
  std::sort(edges.begin(), edges.end());
  return edges;
}

// 2 pi ∫ p(mu) f(mu) dmu by composite Gauss-Legendre over the given pieces (for a table: its
// nodes, so every piece is smooth).
template <class F>
double sphere_integral(const PhaseFunction& p, F f, const std::vector<double>& edges = graded_edges()) {
  const GaussLegendreRule r = gauss_legendre(24);
  double sum = 0;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    double c = 0.5 * (edges[k] + edges[k + 1]), h = 0.5 * (edges[k + 1] - edges[k]);
    for (std::size_t i = 0; i < r.x.size(); ++i) {
      double mu = c + h * r.x[i];
      sum += r.w[i] * h * p.eval(mu) * f(mu);
    }
  }
  return kTwoPi * sum;
}

// HG cumulative distribution in mu (closed form of ∫_{-1}^{mu} 2 pi p dmu').
double hg_cdf(double g, double mu) {
  if (g == 0) return 0.5 * (mu + 1);
  return (1 - g * g) / (2 * g) * (1 / std::sqrt(1 + g * g - 2 * g * mu) - 1 / (1 + g));
}

// Upper critical value of chi-square for k dof at significance 1e-3 (Wilson-Hilferty, z = 3.0902).
double chi2_critical(int k) {
  double a = 2.0 / (9.0 * k);
  return k * std::pow(1 - a + 3.0902 * std::sqrt(a), 3);
}

struct Model {
  PhaseFunction p;
  std::vector<double> edges;
};

std::vector<Model> models() {
  std::vector<Model> m = {{IsotropicPhase{}, graded_edges()}};
  for (double g : {-0.9, -0.3, 1e-5, 0.5, 0.9, 0.98}) m.push_back({HenyeyGreensteinPhase(g), graded_edges()});
  // Tabulated: a Mie phase function (x = 3, soot) and a coarse HG table.
  MieSphere mie({1.57, -0.56}, 3.0);
  std::vector<double> mu, p, mu2, p2;
  for (int j = 0; j <= 400; ++j) {
    double t = std::numbers::pi * (1.0 - j / 400.0);
    mu.push_back(std::cos(t));
    p.push_back(mie.phase_function(std::cos(t)));
  }
  mu.front() = -1, mu.back() = 1;
  m.push_back({TabulatedPhase(mu, p), mu});
  HenyeyGreensteinPhase hg(0.6);
  for (int j = 0; j <= 20; ++j) {
    mu2.push_back(-1.0 + j / 10.0);
    p2.push_back(hg.eval(mu2.back()));
  }
  m.push_back({TabulatedPhase(mu2, p2), mu2});
  return m;
}

}  // namespace

TEST(Phase, EveryModelIntegratesToOneWithMeanCosineG) {
  for (const Model& m : models()) {
    EXPECT_NEAR(sphere_integral(
                    m.p, [](double) { return 1.0; }, m.edges),
                1.0, 1e-6)
        << m.p.name();
    EXPECT_NEAR(sphere_integral(
                    m.p, [](double mu) { return mu; }, m.edges),
                m.p.mean_cosine(), 1e-6)
        << m.p.name();
    EXPECT_DOUBLE_EQ(m.p.legendre_moment(0), 1.0);
  }
}

TEST(Phase, IsotropicAndHenyeyGreensteinValues) {
  EXPECT_DOUBLE_EQ(IsotropicPhase{}.eval(0.3), 1.0 / (4 * std::numbers::pi));
  HenyeyGreensteinPhase hg(0.5);
  // p(1) = (1 - g^2)/(4 pi (1 - g)^3) = 0.75 / (4 pi 0.125) = 1.5/pi.
  EXPECT_NEAR(hg.eval(1.0), 1.5 / std::numbers::pi, 1e-14);
  EXPECT_NEAR(hg.eval(-1.0), 0.75 / (4 * std::numbers::pi * 3.375), 1e-14);
  EXPECT_NEAR(HenyeyGreensteinPhase(0.0).eval(0.7), 1.0 / (4 * std::numbers::pi), 1e-15);
  EXPECT_THROW(HenyeyGreensteinPhase(1.0), vst::Error);
}

TEST(Phase, HenyeyGreensteinLegendreMomentsArePowersOfG) {
  for (double g : {-0.4, 0.3, 0.85}) {
    PhaseFunction p{HenyeyGreensteinPhase(g)};
    for (int l = 0; l <= 8; ++l) {
      double numeric = sphere_integral(p, [l](double mu) { return legendre(l, mu); });
      EXPECT_NEAR(numeric, std::pow(g, l), 1e-9) << "g=" << g << " l=" << l;
      EXPECT_NEAR(p.legendre_moment(l), std::pow(g, l), 1e-15);
    }
  }
}

TEST(Phase, TabulatedMomentsAreExactForItsTable) {
  // The tabulated moments integrate the piecewise-linear table exactly; compare with quadrature.
  std::vector<Model> m = models();
  const Model& mie = m[m.size() - 2];
  for (int l : {1, 2, 5, 12}) {
    double numeric = sphere_integral(
        mie.p, [l](double mu) { return legendre(l, mu); }, mie.edges);
    EXPECT_NEAR(mie.p.legendre_moment(l), numeric, 1e-10) << "l=" << l;
  }
  // Mie's own phase function of a small soot sphere: the table's g is the sphere's to 1e-4.
  EXPECT_NEAR(mie.p.mean_cosine(), MieSphere({1.57, -0.56}, 3.0).efficiencies().g, 1e-4);
}

TEST(Phase, HenyeyGreensteinSamplingPassesChiSquare) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int bins = 40, n = 200000;
  for (double g : {-0.7, 5e-5, 0.3, 0.9}) {
    HenyeyGreensteinPhase hg(g);
    std::vector<int> count(bins, 0);
    for (int i = 0; i < n; ++i) {
      double mu = hg.sample_mu(u(rng));
      ASSERT_GE(mu, -1.0);
      ASSERT_LE(mu, 1.0);
      count[std::min(bins - 1, static_cast<int>((mu + 1) / 2 * bins))]++;
    }
    double chi2 = 0;
    int dof = -1;
    for (int b = 0; b < bins; ++b) {
      double lo = -1 + 2.0 * b / bins, hi = -1 + 2.0 * (b + 1) / bins;
      double expected = n * (hg_cdf(g, hi) - hg_cdf(g, lo));
      if (expected < 5) continue;  // chi-square needs >= 5 expected per bin
      chi2 += (count[b] - expected) * (count[b] - expected) / expected;
      ++dof;
    }
    EXPECT_LT(chi2, chi2_critical(dof)) << "g = " << g;
  }
}

TEST(Phase, TabulatedSamplingPassesChiSquare) {
  std::vector<Model> m = models();
  const PhaseFunction& tab = m.back().p;  // 21-node HG(0.6) table
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int bins = 20, n = 100000;
  std::vector<int> count(bins, 0);
  for (int i = 0; i < n; ++i) count[std::min(bins - 1, static_cast<int>((tab.sample_mu(u(rng)) + 1) / 2 * bins))]++;
  double chi2 = 0;
  for (int b = 0; b < bins; ++b) {
    // Expected counts: exact integral of the piecewise-linear table over the bin (bins = nodes).
    double lo = -1 + 2.0 * b / bins, hi = lo + 2.0 / bins;
    double expected = n * kTwoPi * 0.5 * (tab.eval(lo) + tab.eval(hi)) * (hi - lo);
    chi2 += (count[b] - expected) * (count[b] - expected) / expected;
  }
  EXPECT_LT(chi2, chi2_critical(bins - 1));
}

TEST(Phase, SampledDirectionsHaveMeanCosineG) {
  PhaseFunction p{HenyeyGreensteinPhase(0.75)};
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  glm::dvec3 d = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  const int n = 100000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    glm::dvec3 w = p.sample_direction(d, u(rng), u(rng));
    ASSERT_NEAR(glm::length(w), 1.0, 1e-12);
    double c = glm::dot(w, d);
    sum += c;
    sum2 += c * c;
  }
  double mean = sum / n, sd = std::sqrt((sum2 / n - mean * mean) / n);
  EXPECT_NEAR(mean, 0.75, 4 * sd);
}
