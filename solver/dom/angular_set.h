#pragma once
// Angular quadratures of the discrete-ordinates solver: directions s_m (unit, propagation) and
// weights w_m (sr) with sum w_m = 4 pi. Every set is symmetric under the reflections x -> -x,
// y -> -y, z -> -z, so odd full-range moments vanish exactly and a mirror boundary on an
// axis plane maps ordinates onto ordinates.
//
// | spelling      | set                                    | directions      | reference                          |
// |---------------|----------------------------------------|-----------------|------------------------------------|
// | S2 .. S16     | level-symmetric LQ_N (N even)          | N (N + 2)       | Lewis & Miller 1984 ch. 4; Modest  |
// |               |                                        |                 | 3rd ed. sec. 16.6, Table 16.1      |
// | T1 .. T20     | Thurgood T_N: octant triangle split in | 8 N^2           | Thurgood, Pollard & Becker 1995;   |
// |               | N^2, centroids projected, weights =    |                 | Koch & Becker 2004                 |
// |               | exact spherical-triangle areas         |                 |                                    |
// | FVM<a>x<b>    | uniform polar x azimuth finite volumes | a b (a even,    | Raithby & Chui 1990                |
// |               | (a polar bands, b azimuths, b % 4 = 0) | b multiple of 4)|                                    |
// | FDS<n>        | FDS's polar x azimuth set for n angles | FDS100: 104     | FDS Technical Reference Guide,     |
// |               | (N_theta = 1.17 n^(1/2.26) rounded to  |                 | radiation chapter                  |
// |               | even; N_phi(i) = max(4, n/2 dcos)      |                 |                                    |
// |               | rounded to a multiple of 4)            |                 |                                    |
//
// S_N: the level cosines follow mu_i^2 = mu_1^2 + (i - 1) 2 (1 - 3 mu_1^2) / (N - 2) (Modest eq.
// 16.62), one weight per permutation class. S4..S8: mu_1 and the weights solve the octant
// conditions sum w = pi/2, sum w mu = pi/4 (half-range first moment: exact wall fluxes on axis
// planes, Fiveland 1991) and sum w mu^(2k) = (pi/2)/(2k+1), k = 2, 3 (S4 is Modest's Table 16.1
// set; S6, S8 differ from the table in the last condition). S10..S16: with the half-range
// condition a weight turns negative, so these keep LQ_N's even-moment conditions, k = 0, 2 ..
// N/2 - 1, and take the mu_1 whose weights have the largest minimum; their half-range moment
// is within 1.4 % of pi. Every weight is checked positive.
// FVM / FDS / T_N: the direction of a finite volume is its normalised mean direction
// ∫ s dw / |∫ s dw|, the weight its exact solid angle.
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "core/solver_settings.h"

namespace vst::dom {

struct AngularSet {
  std::string name;
  std::vector<glm::dvec3> dir;  // unit propagation directions
  std::vector<double> w;        // sr, sum 4 pi
  std::size_t size() const { return dir.size(); }
};

// The set a parsed name (core/solver_settings.h, the one home of the naming rule) stands for.
AngularSet make_angular_set(const QuadratureSpec& q);
// Parses a spelling of the table; throws vst::Error(CaseFile) naming the accepted spellings.
AngularSet make_angular_set(std::string_view spelling);
// True if make_angular_set accepts the spelling (no set built).
bool valid_angular_spelling(std::string_view spelling);

AngularSet level_symmetric(int N);
AngularSet thurgood(int N);
AngularSet polar_azimuthal(int n_theta, int n_phi);
AngularSet fds_angles(int n);

}  // namespace vst::dom
