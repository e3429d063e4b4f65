#pragma once
// Cases built directly as structs for the geometry tests, and geometric checks on the
// results (closed, outward, volume by the divergence theorem). Expected volumes and areas
// are worked out by hand in the tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "core/case.h"
#include "mesh/geometry/boundary.h"
#include "mesh/tet_mesh.h"

namespace vst::mesh::test {

inline Material material(const std::string& name) {
  Material m;
  m.name = name;
  m.where.file = "case.toml";
  m.where.key = "material." + name;
  return m;
}

inline Box box(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, const std::string& mat) {
  Box b;
  b.name = name;
  b.lo = lo;
  b.hi = hi;
  b.material = mat;
  b.where.file = "case.toml";
  b.where.line = 10;
  b.where.key = "obstruction." + name;
  return b;
}

inline SurfaceRegion region(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, const std::string& mat) {
  SurfaceRegion r;
  r.name = name;
  r.lo = lo;
  r.hi = hi;
  r.material = mat;
  r.where.file = "case.toml";
  r.where.line = 20;
  r.where.key = "surface." + name;
  return r;
}

// A room lo..hi with walls of material "wall".
inline Case room(glm::dvec3 lo, glm::dvec3 hi, double patch_size = 0.5) {
  Case c;
  c.file = "case.toml";
  c.mesh.patch_size = patch_size;
  c.mesh.max_tet_volume = 0.05;
  c.materials = {material("wall"), material("steel"), material("wood"), material("exit"), material("lamp")};
  c.enclosures.push_back(box("ROOM", lo, hi, "wall"));
  return c;
}

// The reference corridor: 5 x 1.2 x 2.4 m, a beam under the ceiling across the full width,
// a cabinet flush with the y = 0 wall and the floor, a luminaire hanging from the ceiling.
// Fluid volume 14.4 - 0.072 - 0.16 - 0.008 = 14.16 m^3; boundary area 43.28 m^2 (see
// boundary_test.cpp for the sum).
inline Case corridor(double patch_size = 0.5, double max_tet_volume = 0.05, bool exit_sign = true) {
  Case c = room({0, 0, 0}, {5, 1.2, 2.4}, patch_size);
  c.mesh.max_tet_volume = max_tet_volume;
  c.obstructions.push_back(box("BEAM", {2.9, 0, 2.1}, {3.1, 1.2, 2.4}, "steel"));
  c.obstructions.push_back(box("CABINET", {3.6, 0, 0}, {4.0, 0.4, 1.0}, "wood"));
  c.obstructions.push_back(box("LUMINAIRE_1", {1.9, 0.4, 2.3}, {2.1, 0.8, 2.4}, "lamp"));
  if (exit_sign) c.surfaces.push_back(region("EXIT", {5, 0.4, 2.1}, {5, 0.9, 2.3}, "exit"));
  return c;
}
constexpr double kCorridorVolume = 14.16;
constexpr double kCorridorArea = 43.28;

// --- checks -------------------------------------------------------------------------------

inline double divergence_volume(const std::vector<glm::dvec3>& p, const std::vector<std::array<std::int32_t, 3>>& t) {
  double six = 0;
  for (const auto& f : t) six += glm::dot(p[f[0]], glm::cross(p[f[1]], p[f[2]]));
  return six / 6;
}

inline glm::dvec3 area_vector_sum(const std::vector<glm::dvec3>& p, const std::vector<std::array<std::int32_t, 3>>& t) {
  glm::dvec3 s(0);
  for (const auto& f : t) s += 0.5 * glm::cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]);
  return s;
}

inline double total_area(const std::vector<glm::dvec3>& p, const std::vector<std::array<std::int32_t, 3>>& t) {
  double a = 0;
  for (const auto& f : t) a += 0.5 * glm::length(glm::cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]));
  return a;
}

// Closed and consistently oriented: every directed edge once, with its twin present.
inline void expect_closed_and_oriented(const std::vector<std::array<std::int32_t, 3>>& t) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> directed;
  for (const auto& f : t)
    for (int i = 0; i < 3; ++i) ++directed[{f[i], f[(i + 1) % 3]}];
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << e.first << "-" << e.second << " used twice in one direction";
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << "edge " << e.first << "-" << e.second << " is open";
  }
}

inline void expect_relative_near(double actual, double expected, double tolerance, const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), tolerance * std::abs(expected))
      << what << ": " << actual << " vs " << expected << " (relative error "
      << std::abs(actual - expected) / std::abs(expected) << ")";
}

// Area of the boundary triangles of one material (by name).
inline double material_area(const BoundarySurface& b, const Case& c, const std::string& name) {
  const int m = c.material_index(name);
  double a = 0;
  for (std::size_t i = 0; i < b.triangles.size(); ++i)
    if (b.triangle_material[i] == m) {
      const auto& f = b.triangles[i];
      a += 0.5 * glm::length(glm::cross(b.points[f[1]] - b.points[f[0]], b.points[f[2]] - b.points[f[0]]));
    }
  return a;
}

// The error message of a throwing call, and its category.
template <class F>
std::pair<ErrorCategory, std::string> error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) { return {e.category(), e.what()}; }
  ADD_FAILURE() << "expected a vst::Error";
  return {ErrorCategory::Internal, ""};
}

}  // namespace vst::mesh::test
