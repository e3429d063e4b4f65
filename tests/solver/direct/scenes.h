#pragma once
// Test scenes for the direct-light tests: Kuhn-split box meshes (tests/mesh/field/structured_mesh.h)
// with chosen obstruction boxes, one patch per wall plane, and homogeneous media.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/tet_mesh.h"
#include "mesh/field/tet_walker.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/medium_optics.h"
#include "solver/direct/scene_lights.h"
#include "solver/optics/bands.h"
#include "tests/mesh/field/structured_mesh.h"

namespace vst::direct::testing {

using mesh::testing::Box;

// The box corner + [0, size] in cells^3 Kuhn cells minus the cells whose centre lies in an
// obstruction (obstructions should lie on grid nodes). node_jitter only without obstructions.
mesh::TetMesh box_mesh(glm::ivec3 cells, glm::dvec3 corner, glm::dvec3 size, const std::vector<Box>& obstructions = {},
                       double node_jitter = 0, std::uint64_t seed = 1);

// Grey homogeneous medium with one band: kappa, sigma_s (1/m) and HG g (0: isotropic).
MediumOptics grey_medium(std::size_t num_tets, double kappa, double sigma_s, double g = 0);

// The tet pieces of the ray o + s d (unit d) up to the wall, zero-length pieces dropped: the
// path a view hands to the single-scatter estimators.
std::vector<PathSegment> walk_path(const mesh::TetWalker& walker, const glm::dvec3& o, const glm::dvec3& d);

// One rectangular emitting panel lo..hi (a [[surface]] region with a luminous material of
// luminance cd/m^2, optionally textured) facing `normal`, as the only light.
SceneLights panel_lights(const glm::dvec3& lo, const glm::dvec3& hi, double luminance, const glm::dvec3& normal,
                         const optics::BandSet& bands, const std::string& texture = "");

// Differential area to a parallel rectangle a x b over its corner at height c (Siegel &
// Howell, view factor catalogue B-3).
double corner_view_factor(double a, double b, double c);

}  // namespace vst::direct::testing
