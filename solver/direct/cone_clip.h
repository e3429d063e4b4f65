#pragma once
// The lit part [a, b] of a ray segment x(s) = o + s d for a spot cone (apex c, unit axis, cos of
// the half-angle > 0): the cone is convex, so the lit part is one interval; it is found from the
// roots of (v.axis)^2 - cos^2 |v|^2 = 0, v = x(s) - c. Returns false (and an empty interval) if
// no part of [a, b] is lit.
#include <glm/vec3.hpp>

namespace vst::direct {

bool clip_to_cone(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, const glm::dvec3& axis, double cos_cone,
                  double& a, double& b);

}  // namespace vst::direct
