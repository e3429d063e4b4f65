#pragma once
// Test problems for the DOM solver: Kuhn box meshes (tests/mesh/field/structured_mesh.h), one
// grey band, homogeneous media, the same wall properties on every patch. Owns what the
// TransportProblem points to.
#include <memory>

#include "mesh/field/tet_walker.h"
#include "solver/direct/medium_optics.h"
#include "solver/transport/problem.h"
#include "tests/mesh/field/structured_mesh.h"

namespace vst::dom::testing {

struct GreyBox {
  glm::ivec3 cells{4, 4, 4};
  glm::dvec3 size{1, 1, 1};
  double node_jitter = 0;
  double kappa = 0, sigma_s = 0, g = 0;  // 1/m, -
  double B = 0;                          // gas blackbody radiance (W m^-2 sr^-1): emission kappa B
  double rho = 0;                        // wall reflectance
  double wall_exitance = 0;              // W/m^2
};

struct Scene {
  explicit Scene(const GreyBox& box);
  mesh::testing::StructuredDomain domain;
  std::unique_ptr<mesh::TetWalker> walker;
  direct::MediumOptics medium;
  transport::TransportProblem problem;
};

}  // namespace vst::dom::testing
