#pragma once
// Test scenes for the projection without TetGen: a box of Kuhn-split cells
// (tests/mesh/field/structured_mesh.h) with a Case and a MeshFile around it, materials per wall
// plane, optional [[surface]] regions cut out of a wall, and a homogeneous medium stored as
// extinction (1/m) in one frame.
#include <memory>
#include <string>
#include <vector>

#include "core/case.h"
#include "projection/gather.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/light_depth.h"
#include "solver/direct/view_direct.h"
#include "mesh/io/mesh_file.h"
#include "tests/mesh/field/structured_mesh.h"

namespace vst::projection::testing {

struct BoxScene {
  Case c;
  mesh::MeshFile file;
  mesh::testing::StructuredDomain domain;
};

struct BoxSceneOptions {
  glm::ivec3 cells{4, 4, 4};
  glm::dvec3 size{1, 1, 1};         // m, box from the origin
  BandMode bands = BandMode::Rgb;   // [solver] bands
  double extinction = -1;           // 1/m, homogeneous medium (stored as extinction); < 0: none
  double albedo = 0;                // -, single-scattering albedo
  double asymmetry = 0;             // -
  double gas_temperature = 293.15;  // K, grey mode emission
  double node_jitter = 0;           // interior node jitter (irregular tets)
  std::vector<mesh::testing::Box> obstructions;  // m, solid boxes on the cell grid (walls)
};

// All walls get material 0 ("wall" unless the caller renames c.materials[0]); the case has
// that one material (black: reflectance 0) until the caller adds more.
BoxScene make_box_scene(const BoxSceneOptions& options);

// Material index (appended to the case and the mesh file's material names).
int add_material(BoxScene& s, const Material& m);
// Gives every boundary face of the wall plane (axis, coordinate) material `material`.
void set_wall_material(BoxScene& s, int axis, double coordinate, int material);
// Adds a [[surface]] region lo..hi (one zero extent, on a wall) of material `material`, and
// a patch carrying it made of the boundary faces whose centroid lies inside the rectangle.
// Returns the region index.
int add_region(BoxScene& s, const std::string& name, const glm::dvec3& lo, const glm::dvec3& hi, int material);

// A box scene lit by one isotropic white point light, with everything a view needs: the
// stochastic gatherer (DirectLight) and the deterministic one (LightDepth + ViewDirect).
struct LitBoxScene {
  BoxScene s;
  optics::BandSet bands = optics::BandSet::rgb();
  std::unique_ptr<mesh::TetWalker> walker;
  direct::MediumOptics medium;
  direct::SceneLights lights;
  std::unique_ptr<direct::DirectLight> engine;
  std::unique_ptr<direct::LightDepth> depth;
  std::unique_ptr<direct::ViewDirect> view;
  std::unique_ptr<SurfaceShading> surfaces;
  std::unique_ptr<Gatherer> stochastic, deterministic;
};
// intensity: cd (white, rgb bands).
std::unique_ptr<LitBoxScene> make_lit_box_scene(BoxScene s, const glm::dvec3& lamp, double intensity);

Camera pinhole(const std::string& name, glm::dvec3 position, glm::dvec3 look_at, double fov, int w, int h, int spp);

}  // namespace vst::projection::testing
