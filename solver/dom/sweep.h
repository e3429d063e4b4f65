#pragma once
// One transport sweep of the discrete-ordinates method on tetrahedra: for a direction s, the
// cells in upwind dependency order, and the finite-volume balance of each cell
// (Modest, Radiative Heat Transfer, 3rd ed., sec. 16.5 and 16.7):
//
//   sum_f (s . A_f) L_f + beta V L_P = S V,   A_f the outward area vector of face f
//
// with the inflow face values (s . A_f < 0) taken from the upwind cell or the boundary, and
// the outflow face values from the cell itself.
//
// | scheme       | outflow face value L_out, cell mean L_P                    | order | positive |
// |--------------|------------------------------------------------------------|-------|----------|
// | Step         | L_out = L_P = (S V + sum_in |a_f| L_f) / (beta V + A_p)     | 1     | yes      |
// | Exponential  | L_in = sum_in |a_f| L_f / A_p, l = V / A_p, tau = beta l:     | 2 as  | yes      |
// |              | L_out = L_in e^-tau + S l (1 - e^-tau) / tau                 | tau->0|          |
// |              | L_P = L_in (1 - e^-tau) / tau + S l (1 - (1 - e^-tau)/tau)/tau|      |          |
//
// A_p = sum_out s . A_f = sum_in |s . A_f| is the cell's projected area normal to s and
// l = V / A_p its mean chord along s. The exponential scheme integrates the transport equation
// exactly along a chord of mean length with the source constant in the cell (a step-
// characteristic scheme on the cell, cf. Modest sec. 16.7 "exponential scheme"): both values are
// convex combinations of L_in and S / beta, so it stays positive for any tau and is exact in
// optically thick cells (L -> S / beta), while its balance is the same conservative one as the
// step scheme's. tau -> 0 uses the series of (1 - e^-tau)/tau.
//
// Faces with |s . A_f| <= 1e-12 |A_f| carry no flux (s parallel to the face) and create no
// dependency. Cycles of the dependency graph (possible on unstructured meshes) are broken by
// lagging the cycle-closing inflow faces: they read a value from the previous sweep (the
// solver keeps those values as unknowns of its iteration, so the converged field is
// consistent).
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/solver_settings.h"
#include "mesh/tet_mesh.h"

namespace vst::dom {

// The case's [solver] scheme is the sweep's scheme: one enum, no mapping.
using Scheme = vst::DomScheme;

// Face area vectors (exactly antisymmetric across shared faces) and volumes of a mesh.
struct SweepGeometry {
  explicit SweepGeometry(const mesh::TetMesh& m);
  const mesh::TetMesh& mesh;
  std::vector<std::array<glm::dvec3, 4>> area;  // m^2, outward, face i opposite vertex i
  std::vector<double> volume;                   // m^3
  std::vector<double> area_norm;                // |A_f| of boundary face b, m^2
  std::vector<glm::dvec3> boundary_normal;      // unit, out of the fluid, per boundary face
  std::size_t num_tets() const { return volume.size(); }
  std::size_t num_boundary_faces() const { return area_norm.size(); }
};

// s . A, or 0 when the face is (numerically) parallel to s.
inline double face_flux(const glm::dvec3& s, const glm::dvec3& A) {
  const double a = s.x * A.x + s.y * A.y + s.z * A.z;
  const double n2 = A.x * A.x + A.y * A.y + A.z * A.z;
  return a * a <= 1e-24 * n2 ? 0.0 : a;
}

struct LaggedFace {
  std::int32_t position;  // index into SweepOrder::order of the cell that reads it
  std::int32_t tet;       // that cell
  std::int32_t face;      // its inflow face whose upwind cell comes later
};

struct SweepOrder {
  std::vector<std::int32_t> order;  // every tet once, upwind first
  std::vector<LaggedFace> lagged;   // sorted by position
};

// Upwind order for direction s (Kahn's topological sort, FIFO from the lowest index; when no
// cell is free, the unprocessed cell with the fewest unresolved inflow faces, lowest index on
// ties, is taken and those faces are lagged). Deterministic.
SweepOrder sweep_order(const SweepGeometry& g, const glm::dvec3& s);

// One direction. source[t]: S of the cell (band radiance per m), beta[t] (1/m);
// boundary_in[b]: inflow radiance of boundary face b (read where s . A < 0); lag_in[k]: value of
// lagged face k. Writes cell[t] = L_P, face[t] = L_out (scratch, num_tets), boundary_out[b] =
// the outflow value at boundary faces with s . A > 0 (others untouched), lag_out[k] = the
// upwind value of lagged face k after the sweep. Returns the number of cell updates.
std::size_t sweep_direction(const SweepGeometry& g, const SweepOrder& o, Scheme scheme, const glm::dvec3& s,
                            const double* source, const double* beta, const double* boundary_in, const double* lag_in,
                            double* cell, double* face, double* boundary_out, double* lag_out);

}  // namespace vst::dom
