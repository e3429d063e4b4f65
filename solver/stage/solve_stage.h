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
// Convergence, one rule for every solver: a frame is unconverged when a band's residual missed
// [solver] tolerance within max_iterations, or its collided energy balance exceeds what the
// solver holds it to (TransportResult::balance_limit: 10 x tolerance for DOM and zone; never
// below 1e-12, round-off). The stage then warns per frame and band with the figures, still
// writes the solution (frame attribute converged = 0, /frame_NNNN/unconverged, / converged = 0)
// and lists the shortfalls in SolveReport::unconverged; the caller decides (vst exits 4).
//
// Frames one at a time (issue 19): solution.h5 is rewritten, atomically, after every frame
// solved, holding every frame finished so far in time order, so a killed solve loses at most
// the frame in progress. SolveRequest::frame solves one frame; frame or resume keep the frames
// an earlier solution.h5 holds of the same settings (earlier_solution.h, solve_key.h):
//
// | request                  | earlier solution.h5, same settings  | other settings / unreadable |
// |--------------------------|-------------------------------------|-----------------------------|
// | (none)                   | replaced by this solve of every frame (the caller asked first)    |
// | frame = T                | kept; the frame T selects is solved | vst::Error(Io) naming the   |
// |                          | and added (or replaces its own)     | file and what differs;      |
// | resume                   | kept; only the frames it lacks are  | overwrite: a new file (a    |
// |                          | solved (frame + resume: T at most)  | warning says why)           |
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "core/progress.h"
#include "solver/optics/bands.h"
#include "solver/stage/solution_file.h"
#include "solver/transport/problem.h"

namespace vst::solver {

struct SolveRequest {
  std::optional<double> frame;  // only the medium frame this time selects (mesh::medium_frame_at)
  bool resume = false;          // do not solve again the frames an earlier file holds (table above)
  bool overwrite = false;       // an earlier file of other settings is replaced instead of refused
};

struct SolveReport {
  std::vector<std::filesystem::path> files;
  std::vector<std::string> notes;        // what the scene did not need
  std::vector<std::string> unconverged;  // "frame 0 (t = 0 s), band R: residual ..." per shortfall (solved or kept)
  std::vector<double> reused;            // times of the frames asked for that an earlier file held
  std::vector<double> solved;            // times of the frames solved now
  double seconds = 0;
  double seconds_writing = 0;  // every rewrite of solution.h5 together
};

// Solves every frame (or the one nearest `frame_time` when >= 0) and writes the files into
// `out`. Returns the stored file's content too (the projection can use it without reading).
SolutionFile solve_frames(const Case& c, const mesh::MeshFile& file, ProgressSink* progress, double frame_time = -1);
// run_solver_stage: the frames `request` asks for, each written into out/solution.h5 (at
// [output] compression) as it is finished (above). `result` gets the solution as the file
// stores it (per-tet fields rounded to float32, round_to_stored_precision), every frame it
// holds, so a projection from it equals one from the file.
SolveReport run_solver_stage(const Case& c, const mesh::MeshFile& file, const std::filesystem::path& out,
                             ProgressSink* progress, const SolveRequest& request = {}, SolutionFile* result = nullptr);

// The one convergence rule for every solver (above): why a frame's solve falls short, one line
// per band, "band R: residual 3.1e-04 after 2 iterations, tolerance 1.0e-12" or "band R:
// collided energy balance off by 2.0e-05, limit 1.0e-05"; empty: it converged.
std::vector<std::string> convergence_shortfalls(const transport::TransportResult& r, const optics::BandSet& bands);

// Whether the case's method is built into this VST (zone, dom), for messages.
bool method_available(SolverMethod method);

}  // namespace vst::solver
