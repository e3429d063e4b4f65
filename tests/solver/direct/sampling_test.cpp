// The direct-light samplers: quadrature rules, spherical triangles, equiangular sampling.
#include "solver/direct/sampling.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace vst::direct;

namespace {
double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
}  // namespace

// Each rule integrates the barycentric monomials l0^a l1^b l2^c l3^d up to its degree exactly:
// (1/V) ∫ = 3! a! b! c! d! / (a + b + c + d + 3)!  (the Dirichlet integral).
TEST(TetRule, ExactUpToItsDegree) {
  for (auto [n, degree] : {std::pair{1, 1}, std::pair{4, 2}, std::pair{14, 5}}) {
    const auto rule = tet_rule(n);
    ASSERT_EQ(rule.size(), std::size_t(n));
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b)
        for (int c = 0; a + b + c <= degree; ++c) {
          double q = 0;
          for (const auto& p : rule)
            q += p.weight * std::pow(p.bary[0], a) * std::pow(p.bary[1], b) * std::pow(p.bary[2], c);
          const double exact = 6.0 * factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + 3);
          EXPECT_NEAR(q, exact, 1e-15) << "n=" << n << " monomial " << a << b << c;
        }
  }
  // Degree 6 is beyond the 14-point rule: it must not be exact (so the check above can fail).
  double q = 0;
  for (const auto& p : tet_rule(14)) q += p.weight * std::pow(p.bary[0], 6);
  EXPECT_GT(std::abs(q - 6.0 * factorial(6) / factorial(9)), 1e-8);
}

TEST(Equiangular, PdfNormalisedAndInverse) {
  const glm::dvec3 o(0, 0, 0), d(1, 0, 0);
  for (const glm::dvec3 c : {glm::dvec3(0.7, 0.2, 0.1), glm::dvec3(5.0, 1e-9, 0.0), glm::dvec3(0.3, 0.0, 0.0)}) {
    const double a = 1.0, b = 2.0;
    const Equiangular e(o, d, c, a, b);
    // ∫ pdf = 1 (midpoint rule, fine).
    double sum = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) sum += e.pdf(a + (i + 0.5) * (b - a) / n) * (b - a) / n;
    EXPECT_NEAR(sum, 1.0, 1e-6);
    // The CDF at the sample equals u.
    for (double u : {0.1, 0.5, 0.9}) {
      const double s = e.sample(u);
      double cdf = 0;
      for (int i = 0; i < n; ++i) {
        const double x = a + (i + 0.5) * (s - a) / n;
        cdf += e.pdf(x) * (s - a) / n;
      }
      EXPECT_NEAR(cdf, u, 1e-6);
    }
  }
}

TEST(Equiangular, PhaseWeightedPdfNormalisedAndInverse) {
  std::vector<double> h(512);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double theta = -std::numbers::pi / 2 + (i + 0.5) * std::numbers::pi / h.size(), mu = -std::sin(theta);
    h[i] = (1 - 0.49) / std::pow(1 + 0.49 - 1.4 * mu, 1.5);  // HG g = 0.7 (unnormalised)
  }
  const PhaseAngleTable table(h);
  const glm::dvec3 o(0, 0, 0), d(1, 0, 0), c(1.3, 0.05, 0.0);
  const double a = 0.2, b = 2.5;
  const Equiangular e(o, d, c, a, b, &table);
  double sum = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) sum += e.pdf(a + (i + 0.5) * (b - a) / n) * (b - a) / n;
  EXPECT_NEAR(sum, 1.0, 1e-4);
  for (double u : {0.05, 0.5, 0.95}) {
    const double s = e.sample(u);
    double cdf = 0;
    for (int i = 0; i < n; ++i) cdf += e.pdf(a + (i + 0.5) * (s - a) / n) * (s - a) / n;
    EXPECT_NEAR(cdf, u, 1e-4);
  }
}
