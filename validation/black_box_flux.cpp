#include "validation/black_box_flux.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/optics/quadrature.h"

namespace vst::validation {
namespace {

constexpr double kPi = std::numbers::pi;

int normal_axis(const glm::dvec3& inward) {
  int axis = 0;
  for (int a = 0; a < 3; ++a)
    if (inward[a] != 0) axis = a;
  return axis;
}

}  // namespace

double box_chord(const Box& box, const glm::dvec3& p, const glm::dvec3& d) {
  double t = 1e300;
  // Components below 1e-15 run parallel to that pair of walls: they never end the chord.
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 1e-15) t = std::min(t, (box.hi[a] - p[a]) / d[a]);
    if (d[a] < -1e-15) t = std::min(t, (box.lo[a] - p[a]) / d[a]);
  }
  return t;
}

double box_gas_flux(const Box& box, const glm::dvec3& p, const glm::dvec3& inward, double kappa) {
  const int axis = normal_axis(inward), u = (axis + 1) % 3, v = (axis + 2) % 3;
  static const auto gm = optics::gauss_legendre(96);
  static const auto gp = optics::gauss_legendre(24);
  double sum = 0;
  for (std::size_t i = 0; i < gm.x.size(); ++i) {
    const double mu = 0.5 * (gm.x[i] + 1), wm = 0.5 * gm.w[i], st = std::sqrt(1 - mu * mu);
    for (int panel = 0; panel < 8; ++panel)
      for (std::size_t j = 0; j < gp.x.size(); ++j) {
        const double phi = (panel + 0.5 * (gp.x[j] + 1)) * kPi / 4, wp = 0.5 * gp.w[j] * kPi / 4;
        glm::dvec3 d(0);
        d[axis] = inward[axis] * mu;
        d[u] = st * std::cos(phi);
        d[v] = st * std::sin(phi);
        sum += wm * wp * mu * -std::expm1(-kappa * box_chord(box, p, d));
      }
  }
  return sum / kPi;
}

// By symmetry 8 sectors of azimuth phi in [0, pi/4]; in each the chord ends on the opposite
// wall (r = L / cos th) for th below the edge angle tan th* = (L/2) / (L cos phi), on the side
// wall (r = L/2 / (sin th cos phi)) above it.
double cube_centre_flux(double kappa, double L) {
  static const auto g = optics::gauss_legendre(96);
  double q = 0;
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    const double xi = 0.5 * (g.x[i] + 1), wi = 0.5 * g.w[i];  // on [0, 1]
    const double phi = 0.25 * kPi * xi, wphi = 0.25 * kPi * wi;
    const double th_edge = std::atan(0.5 / std::cos(phi));
    for (std::size_t j = 0; j < g.x.size(); ++j) {
      const double xj = 0.5 * (g.x[j] + 1), wj = 0.5 * g.w[j];
      const double t1 = th_edge * xj;
      q += wphi * th_edge * wj * -std::expm1(-kappa * L / std::cos(t1)) * std::cos(t1) * std::sin(t1);
      const double t2 = th_edge + (0.5 * kPi - th_edge) * xj;
      const double r2 = 0.5 * L / (std::sin(t2) * std::cos(phi));
      q += wphi * (0.5 * kPi - th_edge) * wj * -std::expm1(-kappa * r2) * std::cos(t2) * std::sin(t2);
    }
  }
  return 8 * q / kPi;
}

double box_gas_flux_ordinates(const std::vector<glm::dvec3>& dir, const std::vector<double>& w, const Box& box,
                              const glm::dvec3& p, const glm::dvec3& inward, double kappa) {
  const int axis = normal_axis(inward);
  double sum = 0;
  for (std::size_t m = 0; m < dir.size(); ++m) {
    const double mu = -dir[m][axis] * inward[axis];  // > 0: propagating into the wall
    if (mu > 0) sum += w[m] * mu * -std::expm1(-kappa * box_chord(box, p, -dir[m]));
  }
  return sum / kPi;
}

}  // namespace vst::validation
