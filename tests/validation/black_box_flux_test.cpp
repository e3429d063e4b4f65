// The black-box references of the zone and DOM rows: two independent integrations agree, the
// limits hold, and the ordinate form converges to the integral as the angular set refines.
#include "validation/black_box_flux.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "solver/optics/quadrature.h"

namespace vst::validation {
namespace {

constexpr double kPi = std::numbers::pi;
Box unit_cube() {
  Box b;
  b.lo = {0, 0, 0};
  b.hi = {1, 1, 1};
  return b;
}
const Box kUnitCube = unit_cube();
const glm::dvec3 kFloorCentre{0.5, 0.5, 0}, kUp{0, 0, 1};

// A product set over the whole sphere: double Gauss-Legendre in cos th (n per hemisphere, so
// that the half-range moment sum w |mu| is exact) x uniform azimuth (4n), weights summing to
// 4 pi. The azimuths start at half a step so that no direction lies in a wall plane.
void product_set(int n, std::vector<glm::dvec3>& dir, std::vector<double>& w) {
  const auto g = optics::gauss_legendre(n);
  dir.clear();
  w.clear();
  for (double hemisphere : {1.0, -1.0})
    for (std::size_t i = 0; i < g.x.size(); ++i)
      for (int j = 0; j < 4 * n; ++j) {
        const double mu = hemisphere * 0.5 * (g.x[i] + 1), st = std::sqrt(1 - mu * mu), phi = (j + 0.5) * kPi / (2 * n);
        dir.push_back({st * std::cos(phi), st * std::sin(phi), mu});
        w.push_back(0.5 * g.w[i] * kPi / (2 * n));
      }
}

TEST(BlackBoxFlux, ChordToTheFarWalls) {
  EXPECT_DOUBLE_EQ(box_chord(kUnitCube, kFloorCentre, kUp), 1.0);
  EXPECT_NEAR(box_chord(kUnitCube, kFloorCentre, glm::normalize(glm::dvec3(1, 0, 1))), 0.5 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(box_chord(kUnitCube, {0.2, 0.3, 0}, {1, 0, 0}), 0.8, 1e-15);  // along the floor
}

TEST(BlackBoxFlux, EdgeSplitAndGenericIntegrationsAgree) {
  // cube_centre_flux splits the hemisphere at the edges; box_gas_flux integrates across the
  // chord's kinks: independent, so their agreement bounds both errors.
  for (double tau : {0.01, 0.1, 1.0, 10.0}) {
    const double exact = cube_centre_flux(tau, 1.0);
    EXPECT_NEAR(box_gas_flux(kUnitCube, kFloorCentre, kUp, tau), exact, 1e-5 * exact) << "tau " << tau;
    // Scaling: only kappa L matters.
    EXPECT_NEAR(cube_centre_flux(tau / 2, 2.0), exact, 1e-13);
  }
  // The values the manifest and case files quote.
  EXPECT_NEAR(cube_centre_flux(0.1, 1), 0.0791532, 5e-8);
  EXPECT_NEAR(cube_centre_flux(1, 1), 0.5537278, 5e-8);
  EXPECT_NEAR(cube_centre_flux(10, 1), 0.9989395, 5e-8);
}

TEST(BlackBoxFlux, LimitsOfOpticalThickness) {
  // Thick: the wall sees a black body at T, q = sigma T^4. Thin: q / sigma T^4 = (kappa / pi)
  // ∫ r cos th dw, linear in kappa.
  EXPECT_NEAR(cube_centre_flux(60, 1), 1.0, 1e-12);
  const double thin = cube_centre_flux(1e-6, 1) / 1e-6;
  EXPECT_NEAR(cube_centre_flux(2e-6, 1) / 2e-6, thin, 1e-5 * thin);
  // A corner sees less gas than the centre; every point lies between 0 and 1.
  double previous = 0;
  for (double tau : {0.1, 0.5, 1.0, 2.0, 5.0}) {
    const double centre = box_gas_flux(kUnitCube, kFloorCentre, kUp, tau);
    const double corner = box_gas_flux(kUnitCube, {0.02, 0.02, 0}, kUp, tau);
    EXPECT_GT(centre, previous);
    EXPECT_LT(corner, centre);
    EXPECT_GT(corner, 0);
    previous = centre;
  }
  EXPECT_LT(previous, 1);
}

TEST(BlackBoxFlux, OrdinatesConvergeToTheIntegral) {
  // The ordinate form is a quadrature of the same integral: its error falls as the set refines
  // (the chord's kinks make it slow, not spectral), and at kappa -> infinity it is the set's
  // half-range moment (1/pi) sum w |mu|, exactly 1 for double Gauss-Legendre in mu.
  std::vector<glm::dvec3> dir;
  std::vector<double> w;
  const double exact = cube_centre_flux(1, 1);
  double previous_error = 1;
  for (int n : {8, 32, 128}) {
    product_set(n, dir, w);
    const double error = std::abs(box_gas_flux_ordinates(dir, w, kUnitCube, kFloorCentre, kUp, 1.0) / exact - 1);
    EXPECT_LT(error, previous_error) << n;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-3);
  product_set(16, dir, w);
  EXPECT_NEAR(box_gas_flux_ordinates(dir, w, kUnitCube, kFloorCentre, kUp, 1e4), 1.0, 1e-12);
  EXPECT_NEAR(box_gas_flux_ordinates(dir, w, kUnitCube, {0.5, 0.5, 1}, {0, 0, -1}, 1e4), 1.0, 1e-12);  // ceiling
}

}  // namespace
}  // namespace vst::validation
