#pragma once
// Helpers of the Monte Carlo tests: box meshes (tests/solver/direct/scenes.h), wall faces and
// patches by geometry, media with per-band coefficients, and the exact irradiance of a
// uniform rectangle on a parallel plane.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/tet_mesh.h"
#include "solver/direct/medium_optics.h"

namespace vst::montecarlo::testing {

// The boundary face whose triangle contains p (p on a wall), or -1.
std::int32_t wall_face(const mesh::TetMesh& m, const glm::dvec3& p);
// The patch whose outward normal is n (box_mesh: one patch per wall plane), or -1.
std::int32_t patch_with_normal(const mesh::TetMesh& m, const glm::dvec3& n);

// Homogeneous medium with per-band kappa, sigma_s and HG g (0: isotropic), optional emission.
direct::MediumOptics band_medium(std::size_t tets, const std::vector<double>& kappa, const std::vector<double>& sigma_s,
                                 const std::vector<double>& g, const std::vector<double>& emission = {});

// Irradiance / L at height h below the corner of an a x b Lambertian rectangle of radiance L,
// on a plane parallel to it: pi L F, F the differential-to-rectangle view factor
// (Howell's catalogue, C-11): F = (1/2pi) [X/sqrt(1+X^2) atan(Y/sqrt(1+X^2)) + (X <-> Y)].
double corner_rectangle_irradiance(double a, double b, double h);

}  // namespace vst::montecarlo::testing
