#pragma once
// The solver stage: for each medium frame of mesh.h5, build the frame's transport problem
// (frame_problem.h), solve the collided field with the case's [solver] method, add the direct
// parts (G, q, wall irradiance) and write out/solution.h5 + solution.xdmf (solution_file.h).
//
// | [solver] method | solver                               | stored SH order                  |
// |-----------------|--------------------------------------|----------------------------------|
// | zone            | Hottel zone method (solver/zone)     | 0 (isotropic scattering)         |
// | dom             | discrete ordinates (solver/dom)      | [solver] sh_order                |
// | none            | nothing stored: images hold direct light only                           |
//
// Checks per frame, stored and logged: the collided field's energy balance
// (transport/problem.h) and the direct one, Phi_lights = sum E_direct A + sum beta G_direct V
// (every photon leaving a light in the closed domain reaches a wall or collides in the gas);
// NaN, Inf or negative values stop the stage with vst::Error(Numerical).
#include <filesystem>
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "core/progress.h"
#include "solver/stage/solution_file.h"

namespace vst::solver {

struct SolveReport {
  std::vector<std::filesystem::path> files;
  std::vector<std::string> notes;  // left out, not converged, ...
  double seconds = 0;
};

// Solves every frame (or the one nearest `frame_time` when >= 0) and writes the files into
// `out`. Returns the stored file's content too (the projection can use it without reading).
SolutionFile solve_frames(const Case& c, const mesh::MeshFile& file, ProgressSink* progress, double frame_time = -1);
SolveReport run_solver_stage(const Case& c, const mesh::MeshFile& file, const std::filesystem::path& out,
                             ProgressSink* progress, SolutionFile* result = nullptr);

// Whether the case's method is built into this VST (zone, dom), for messages.
bool method_available(SolverMethod method);

}  // namespace vst::solver
