#pragma once
// Deterministic sampling tools of the direct-light engine: stratified patterns and the
// geometric samplers, on the counter-based seeds and the Rng of core/random.h (results never
// depend on thread count or scheduling).
//
// | tool                      | domain / result                               | pdf                          |
// |---------------------------|-----------------------------------------------|------------------------------|
// | stratified_2d(i, n, rng)  | cell i of a k x k grid, k = ceil(sqrt n),     | uniform on [0,1)^2           |
// |                           | jittered (cells beyond n are not used)        |                              |
// | square_to_triangle(u)     | barycentrics (b0, b1) of a uniform point       | 1 / area                     |
// | Equiangular               | distance s on [a, b] of a ray w.r.t. a point  | D / ((th_b - th_a)(D^2 + (s - Delta)^2)) |
// |                           | at perpendicular distance D, foot at Delta    | (1/m), Kulla & Fajardo 2012  |
// | tet_rule(n)               | barycentric points + weights (sum 1) of a     | exact for polynomials of     |
// |                           | symmetric tetrahedron rule, n = 1, 4 or 14    | degree 1, 2, 5 (Keast 1986;  |
// |                           |                                               | Walkington 2000)             |
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/random.h"

namespace vst::direct {

// Jittered point in cell i (0 <= i < k*k) of the k x k grid over the unit square.
glm::dvec2 stratified_2d(int i, int k, Rng& rng);
// Grid side for about n samples: ceil(sqrt(n)), at least 1.
int strata_side(int n);

// Uniform point in a triangle as barycentric weights of its first two vertices (the square's
// lower half mapped by reflection, so strata of the square stay compact in the triangle).
glm::dvec2 square_to_triangle(glm::dvec2 u);

// Kulla & Fajardo's angle theta (s - Delta = D tan theta, theta in [-pi/2, pi/2]) fixes the
// scattering geometry: the cosine between the light's travel and the way back along the ray
// is mu = -sin theta. A phase function therefore is a fixed density h(theta) = p(-sin theta),
// tabulated once (piecewise constant on `bins` equal bins, each at its midpoint value).
class PhaseAngleTable {
public:
  explicit PhaseAngleTable(const std::vector<double>& h_at_midpoints);  // h > 0 per bin
  double cdf(double theta) const;                                       // ∫_{-pi/2}^{theta} h, rad sr^-1
  double inverse(double c) const;                                       // theta with cdf(theta) = c
  double density(double theta) const;                                   // h of theta's bin

private:
  std::vector<double> h_, c_;  // per bin; c_ has bins + 1 entries
  double width_ = 0;
};

// Equiangular distance sampling on [a, b] of the ray o + s d towards point c (Kulla & Fajardo
// 2012, eq. 5-6): the pdf is proportional to 1/r(s)^2, which cancels the inverse-square
// singularity of a point source near the ray. With a PhaseAngleTable the pdf is proportional
// to p(mu(s)) / r(s)^2: the full single-scatter geometry of a point source, so forward-peaked
// smoke (g = 0.7 and more) keeps the low noise of the isotropic case.
class Equiangular {
public:
  // dir unit. D is floored at 1e-12 (a ray through the light itself).
  Equiangular(const glm::dvec3& origin, const glm::dvec3& dir, const glm::dvec3& c, double a, double b,
              const PhaseAngleTable* phase = nullptr);
  double sample(double u) const;  // s in [a, b]
  double pdf(double s) const;     // 1/m
  bool empty() const { return empty_; }

private:
  double delta_ = 0, d_ = 0, theta_a_ = 0, theta_b_ = 0;
  double cdf_a_ = 0, cdf_b_ = 0;
  const PhaseAngleTable* phase_ = nullptr;
  bool inverse_square_ = false, empty_ = true;
};

struct TetRulePoint {
  std::array<double, 4> bary;  // barycentric coordinates (sum 1)
  double weight;               // fraction of the volume (weights sum to 1)
};
// Symmetric positive rules: n = 1 (centroid, degree 1), 4 (degree 2), 14 (degree 5).
// Any other n throws vst::Error(Internal).
std::span<const TetRulePoint> tet_rule(int n);

}  // namespace vst::direct
