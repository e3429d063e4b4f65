#pragma once
// Test scenes for the zone method: Kuhn-split box meshes (tests/mesh/field/structured_mesh.h)
// whose walls are cut into n x n patches, homogeneous media, and a TransportProblem over them
// that owns everything it points to.
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/field/tet_walker.h"
#include "mesh/tet_mesh.h"
#include "solver/direct/medium_optics.h"
#include "solver/transport/problem.h"

namespace vst::zone::testing {

// Box [corner, corner + size] in cells^3 Kuhn cells; every wall plane cut into split x split
// patches (patch area, normal and centroid filled).
mesh::TetMesh zone_box(glm::ivec3 cells, glm::dvec3 size, int split, double node_jitter = 0, std::uint64_t seed = 1);

// Homogeneous medium, per band kappa, sigma_s (1/m) and emission kappa B (band radiance per m).
direct::MediumOptics homogeneous(std::size_t num_tets, std::vector<double> kappa, std::vector<double> sigma_s,
                                 std::vector<double> emission = {});

struct Scene {
  Scene(mesh::TetMesh m, direct::MediumOptics med);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  // rho and M_e the same on every patch and band; no direct light.
  void uniform_walls(double rho, double exitance);

  mesh::TetMesh mesh;
  std::unique_ptr<mesh::TetWalker> walker;
  direct::MediumOptics medium;
  transport::TransportProblem problem;
};

}  // namespace vst::zone::testing
