#pragma once
// Wall resolution graded towards point-like lights.
//
// The walls' reflected light is one value per patch in both solvers, so a patch must be small
// where the direct irradiance of a near lamp changes across it: a lamp 0.1 m under a ceiling
// puts half its ceiling flux within 0.17 m of the foot point, where a 0.5 m patch spreads it
// evenly (the Cycles scene of ../shared/peers/cycles: 8 % of the glow around the lamp lost).
// Near each point-like light a patch (and the boundary triangles under it) is split until the
// light's direct flux on it, as a solid angle weighted by the light's relative intensity, is
// bounded:
//
// | symbol | meaning                                                       | unit |
// |--------|---------------------------------------------------------------|------|
// | s      | patch (grid cell) edge; boundary triangles keep edges <= s    | m    |
// | d      | distance from the light to the cell's nearest point           | m    |
// | theta  | angle between the wall normal and the light, at that point    | rad  |
// | i      | relative intensity I(direction) / (Phi / 4 pi) of the light    | -    |
// | g      | [mesh] light_grading                                          | -    |
//
//   split while  s > s_floor  and  s^2 cos(theta) i > g^2 d^2,   s_floor = patch_size / 16,
//
// i.e. the cell's solid angle seen from the light, weighted by i, stays below g^2 sr: a share
// of at most g^2 / (4 pi) of the light's flux per patch (1 % at g = 0.35). Walls that face away
// from a light, and directions a luminaire does not emit into (the ceiling around a downlight),
// are not refined. Occlusion is ignored (a wall behind an obstruction is refined as if lit).
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vst::mesh {

struct BoundarySurface;

struct GradingLight {
  std::string name;
  glm::dvec3 position{0};  // m
  // I(direction) / (Phi / 4 pi) for a unit direction leaving the light; 1 for an isotropic one.
  std::function<double(const glm::dvec3&)> relative_intensity;
};

struct LightGrading {
  std::vector<GradingLight> lights;
  double grading = 0;     // g; 0 = off
  double floor_size = 0;  // s_floor, m

  bool active() const { return grading > 0 && !lights.empty(); }
  // The largest cell edge s the rule allows on a flat cell with unit normal n (out of the
  // fluid) whose point nearest to a light at L is nearest(L); +inf where no light constrains it.
  double allowed_size(const std::function<glm::dvec3(const glm::dvec3&)>& nearest, const glm::dvec3& n) const;
  // Whether a cell of edge s must be split (s > s_floor and s > allowed_size).
  bool must_split(double s, const std::function<glm::dvec3(const glm::dvec3&)>& nearest, const glm::dvec3& n) const;
};

// Splits boundary triangles (longest-edge bisection along the longest-edge propagation path,
// Rivara 1997, so the mesh stays conforming and no angle falls below half the smallest
// before) until every triangle's longest edge is <= max(s_floor, allowed_size) at the
// triangle's point nearest to each light. Midpoints of straight edges keep every planar
// surface and its border exact. Returns the number of bisections.
std::size_t refine_boundary_near_lights(BoundarySurface& boundary, const LightGrading& grading);

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection §5.1.5).
glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c);

}  // namespace vst::mesh
