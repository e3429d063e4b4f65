// The lit interval of a ray in a spot cone (cone_clip.h); moved here from direct_light.cpp so
// the stochastic and the deterministic (view_direct.cpp) single-scatter estimators share it.
#include "solver/direct/cone_clip.h"

#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

namespace vst::direct {

// The lit part [a, b] of a ray segment for a spot cone (apex c, unit axis, cos of the half-angle
// > 0): the cone is convex, so the lit part is one interval; it is found from the roots of
// (v.axis)^2 - cos^2 |v|^2 = 0, v = x(s) - c, testing the pieces between them.
bool clip_to_cone(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, const glm::dvec3& axis, double cos_cone,
                  double& a, double& b) {
  const glm::dvec3 w = o - c;
  const double da = glm::dot(d, axis), wa = glm::dot(w, axis), c2 = cos_cone * cos_cone;
  const double qa = da * da - c2, qb = 2.0 * (wa * da - c2 * glm::dot(w, d)), qc = wa * wa - c2 * glm::dot(w, w);
  double cuts[4] = {a, b, a, a};
  int n = 2;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (qa != 0 && disc >= 0) {
    const double sq = std::sqrt(disc), q = -0.5 * (qb + std::copysign(sq, qb));
    const double r1 = q / qa, r2 = q != 0 ? qc / q : r1;
    for (double r : {r1, r2})
      if (r > a && r < b) cuts[n++] = r;
  } else if (qa == 0 && qb != 0) {
    const double r = -qc / qb;
    if (r > a && r < b) cuts[n++] = r;
  }
  // Insertion sort of the n <= 4 cuts (std::sort here trips GCC 12's -Warray-bounds under ASan).
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && cuts[j - 1] > cuts[j]; --j) std::swap(cuts[j - 1], cuts[j]);
  double lo = b, hi = a;
  for (int i = 0; i + 1 < n; ++i) {
    const double m = 0.5 * (cuts[i] + cuts[i + 1]);
    const glm::dvec3 v = w + m * d;
    if (glm::dot(v, axis) >= cos_cone * glm::length(v)) {
      lo = std::min(lo, cuts[i]);
      hi = std::max(hi, cuts[i + 1]);
    }
  }
  a = lo;
  b = hi;
  return hi > lo;
}

}  // namespace vst::direct
