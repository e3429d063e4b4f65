#pragma once
// Seam-free indirect light on walls. The solvers store one indirect radiance per patch
// (rho E_c / pi, solution.h); drawn as is, every patch edge would show as a step. Here the
// collided irradiance E_c = pi L / rho, a smooth physical field along a plane, is averaged to the
// corners of every boundary triangle (area-weighted over the triangles of the same planar
// surface, Patch::surface, that share the vertex and reflect in that band) and interpolated
// linearly across the triangle; the local reflectance then turns it back into radiance, so a
// sign on a wall keeps its own rho while E_c runs smoothly under it.
//
// | quantity | unit (band) | where                                                   |
// |----------|-------------|---------------------------------------------------------|
// | E_c      | lx          | per boundary-face corner [(face * 3 + corner) * B + b]  |
// | L        | cd/m^2      | rho(patch) E_c(x) / pi at a point x on a boundary face  |
//
// Corners are not averaged across surfaces (a wall-floor edge keeps both values: irradiance
// jumps at a corner) and patches with rho = 0 in a band contribute nothing there (their E_c is
// unknown from L and their L is 0 anyway). The patch means of E_c are kept to second order
// (linear interpolation of vertex averages), which is the solvers' own accuracy.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/tet_mesh.h"
#include "projection/surfaces.h"
#include "solver/solution.h"

namespace vst::projection {

class IndirectSurface {
public:
  IndirectSurface() = default;
  IndirectSurface(const mesh::TetMesh& mesh, const SurfaceShading& surfaces, const solver::FrameSolution& frame,
                  int num_bands);

  bool empty() const { return corner_E_.empty(); }
  // Adds rho E_c(x) / pi per band to L (face: boundary face index, x on it).
  void add_radiance(std::int32_t face, const glm::dvec3& x, double* L) const;
  double corner_irradiance(std::int32_t face, int corner, int band) const {
    return corner_E_[(std::size_t(face) * 3 + std::size_t(corner)) * std::size_t(bands_) + std::size_t(band)];
  }

private:
  const mesh::TetMesh* mesh_ = nullptr;
  const SurfaceShading* surfaces_ = nullptr;
  int bands_ = 0;
  std::vector<double> corner_E_;
};

}  // namespace vst::projection
