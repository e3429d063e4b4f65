#pragma once
// One frame's transport problem built from a case and its mesh file: the band set, the
// walker, the medium of that frame, the case's lights, the direct-light engine and its
// first-collision source and patch irradiance, and the surface properties per patch.
//
// Surface properties per patch (TransportProblem; the projection's SurfaceShading uses the same
// rules for what it draws, projection/surfaces.h):
// | material                              | reflectance rho           | exitance M_e                    |
// |---------------------------------------|---------------------------|---------------------------------|
// | opening (open = true)                 | 0                         | pi L_open (ambient entering)    |
// | photometric, emitting, in a [[surface]]| from_rgb(reflectance)    | 0: it is an area light of the   |
// | region with patches                   |                           | direct engine (scene_lights.h)  |
// | photometric, emitting, no region      | from_rgb(reflectance)    | pi L (material colour, untextured)|
// | photometric, not emitting             | from_rgb(reflectance)    | 0                               |
// | grey thermal band set                 | 1 - emissivity            | emissivity sigma T^4            |
#include <cstddef>
#include <memory>

#include "core/case.h"
#include "mesh/field/tet_walker.h"
#include "mesh/io/mesh_file.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/medium_optics.h"
#include "solver/direct/scene_lights.h"
#include "solver/optics/bands.h"
#include "solver/transport/problem.h"

namespace vst::solver {

// Owns everything its `problem` points to; not movable (the problem holds pointers into it).
struct FrameProblem {
  FrameProblem(const Case& c, const mesh::MeshFile& file, std::size_t frame, const direct::DirectSettings& ds = {});
  FrameProblem(const FrameProblem&) = delete;
  FrameProblem& operator=(const FrameProblem&) = delete;

  const mesh::MeshFile& file;
  optics::BandSet bands;
  mesh::TetWalker walker;
  direct::MediumOptics medium;
  direct::SceneLights lights;
  std::unique_ptr<direct::DirectLight> direct;  // null when the case has no light source
  transport::TransportProblem problem;
  double seconds_direct = 0;  // s, patch irradiance + first-collision source
};

}  // namespace vst::solver
