#pragma once
// Exact wall fluxes of a black, cold box filled with an isothermal grey non-scattering gas:
// the reference side of the zone and DOM black-cube rows (validation/manifest.toml), computed
// from geometry alone, independent of VST's solvers.
//
// | symbol      | meaning                                               | unit |
// |-------------|-------------------------------------------------------|------|
// | kappa       | absorption coefficient of the gas                     | 1/m  |
// | L           | cube edge                                             | m    |
// | p           | a point on a wall of the box                          | m    |
// | inward      | the wall's inward unit normal (an axis, +-1)          | -    |
// | q / sigma T^4 | flux onto the wall over the gas's black-body flux   | -    |
//
// q / sigma T^4 = (1/pi) ∫_2pi (1 - e^{-kappa r(w)}) cos th dw, r(w) the chord from p to the
// far boundary along -w (Modest, Radiative Heat Transfer, 3rd ed., sec. 10.4).
#include <vector>

#include <glm/vec3.hpp>

#include "core/case.h"

namespace vst::validation {

// Distance from p along the unit direction d to the boundary of the box.
double box_chord(const Box& box, const glm::dvec3& p, const glm::dvec3& d);

// q / sigma T^4 at any wall point: Gauss-Legendre in cos th (96) and azimuth (8 panels x 24).
// The chord's kinks (edges seen from p) limit it to ~5e-6 relative (tests: against
// cube_centre_flux at kappa L = 0.01 .. 10).
double box_gas_flux(const Box& box, const glm::dvec3& p, const glm::dvec3& inward, double kappa);

// The same integral at the centre of a wall of a cube of edge L, split at the edge angle so
// that both pieces are smooth (Gauss-Legendre 96 x 96 per piece, ~1e-12).
double cube_centre_flux(double kappa, double L);

// The flux a discrete angular set would give with exact rays, (1/pi) sum_m w_m |s_m . n|
// (1 - e^{-kappa r(-s_m)}) over the directions s_m arriving at the wall (weights summing to
// 4 pi): a DOM's result without spatial error, so its error splits into an angular part and
// the rest.
double box_gas_flux_ordinates(const std::vector<glm::dvec3>& dir, const std::vector<double>& w, const Box& box,
                              const glm::dvec3& p, const glm::dvec3& inward, double kappa);

}  // namespace vst::validation
