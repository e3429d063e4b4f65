#pragma once
// Test-only: the checks every walk in a structured domain must pass, shared by the walker
// tests. check_walk() raises GoogleTest failures and accumulates figures for the printout.
#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "mesh/field/tet_walker.h"
#include "tests/mesh/field/structured_mesh.h"

namespace vst::mesh::testing {

struct WalkStats {
  std::size_t rays = 0, segments = 0, grazing_rays = 0;
  double max_chord_rel_error = 0;  // |sum of segment lengths - chord| / max(chord, floor)
  double max_chord_abs_error = 0;  // m
  std::uint64_t recoveries = 0;
  std::string summary() const;
};

// Smallest barycentric coordinate of p in tet t (signed volumes over the tet's volume).
double min_barycentric(const TetMesh& m, std::int32_t t, const glm::dvec3& p);

// Checks one walk from `origin` along unit `dir` that must end at the first wall:
// - ok, ended at a boundary face, no recovery;
// - segments start at 0, are monotone, contiguous bit for bit, consecutive tets are
//   neighbours, each segment's midpoint lies in its tet, the last tet owns the exit face;
// - the summed lengths equal the analytic chord (relative tolerance chord_tolerance, on
//   max(chord, min_length, 1e-3 x domain diagonal)); where the ray grazes an obstruction
//   either answer of box_entry()
//   (closed or open) per obstruction is accepted;
// - the exit face contains the exit point, faces along the ray, and its patch's plane is a
//   wall plane of the analytic hit.
void check_walk(const StructuredDomain& d, const WalkResult& r, const glm::dvec3& origin, const glm::dvec3& dir,
                WalkStats& stats, const std::string& what, double chord_tolerance = 1e-12, double min_length = 0);

}  // namespace vst::mesh::testing
