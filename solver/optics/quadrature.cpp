#include "solver/optics/quadrature.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vst::optics {

GaussLegendreRule gauss_legendre(int n) {
  require(n >= 1, "gauss_legendre: n >= 1");
  GaussLegendreRule rule;
  rule.x.resize(static_cast<std::size_t>(n));
  rule.w.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      // P_n(z) and P_{n-1}(z) by the three-term recurrence; P_n' = n (z P_n - P_{n-1}) / (z^2 - 1).
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0;
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    rule.x[static_cast<std::size_t>(i)] = z;
    rule.w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  return rule;
}

}  // namespace vst::optics
