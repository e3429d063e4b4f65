#pragma once
// out/solution.h5 + out/solution.xdmf: the solver stage's product (docs/file-formats.md,
// "solution.h5"). HDF5 types stay in the .cpp.
//
// | object                         | type / shape          | unit     | meaning                              |
// |--------------------------------|-----------------------|----------|--------------------------------------|
// | / attrs format, format_version | "vst-solution", 1     |          |                                      |
// | / attrs method, sh_order       | string, int           |          | zone | dom | ...; stored SH order     |
// | / attrs mesh_fingerprint       | string                |          | of the mesh solved (counts + hash)   |
// | / attrs converged              | int                   |          | 1: every frame converged             |
// | /bands/names                   | B strings             |          | band names (R G B, grey, ...)        |
// | /times                         | T f64                 | s        | one per frame                        |
// | /frame_NNNN/patch_radiance     | P x B f64             | cd/m^2   | indirect reflected radiance          |
// | /frame_NNNN/patch_irradiance   | P x B f64             | lx       | total incident E                     |
// | /frame_NNNN/tet_source         | M x B x K f32         | cd/m^3   | SH coefficients of j (solution.h)    |
// | /frame_NNNN/tet_fluence        | M x B f32             | lx       | total G                              |
// | /frame_NNNN/tet_flux           | M x B x 3 f32         | lx       | total q                              |
// | /frame_NNNN/view/*             | per band M, M x 3, F  |          | the same per band, boundary values   |
// |                                | f32                   |          | per face: for ParaView only          |
// | /frame_NNNN attrs              | time, medium_hash, iterations, residual, converged, energy_rel_error,         |
// |                                | balance_limit, direct_rel_error, seconds_direct, seconds_solve, metric:NAME   |
// | /frame_NNNN/unconverged        | strings               |          | why it did not converge (per band)   |
// | /frame_NNNN/balance/*          | B f64 each            | lm (W)   | source, absorbed_walls, absorbed_gas,|
// |                                |                       |          | escaped (collided field)             |
// | /frame_NNNN/left_out           | strings               |          | what the scene did not need          |
// | /provenance attrs              | strings               |          | case, method, tolerance, seed, and   |
// |                                |                       |          | stage_key: what it was solved from   |
// |                                |                       |          | (solve_key.h)                        |
//
// Precision (docs/file-formats.md, "Size"): what scales with the tet count is stored as f32,
// the rest keeps every bit.
//
// | stored as | what                              | why                                           |
// |-----------|-----------------------------------|-----------------------------------------------|
// | f32       | tet_source, tet_fluence, tet_flux,| rounding is 6e-8 relative: below the solver's |
// |           | view/*                            | default tolerance (1e-6), the Monte Carlo     |
// |           |                                   | noise of a view, and the float32 EXR pixels   |
// |           |                                   | the projection writes; nothing re-reads them  |
// |           |                                   | to iterate. 97 % of the bytes.                |
// | f64       | times, patch_*, balance/*,        | exact: times select frames; patch fields are  |
// |           | attributes (residuals, balances)  | P x B (P << M), so rounding them saves nothing|
//
// Every dataset is chunked, shuffled and deflated (level `compression`, mesh/io/hdf5_util.h).
// The reader takes f32 and f64 alike (HDF5 converts to double exactly), so files of earlier
// VST builds (all f64, uncompressed) still read.
//
// solution.xdmf: a temporal collection; per frame the tets (G, q, isotropic source per band)
// and the boundary triangles (E, L_indirect per band), geometry from mesh.h5 beside it.
#include <filesystem>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesh/io/mesh_file.h"
#include "solver/solution.h"

namespace vst::solver {

struct FrameReport {
  int iterations = 0;
  double residual = 0;
  bool converged = true;                 // unconverged.empty()
  std::vector<std::string> unconverged;  // per band short of tolerance or balance (solve_stage.h)
  double energy_rel_error = 0;           // collided field balance (transport/problem.h)
  double balance_limit = 0;              // what the solver holds the balance to (0: no claim)
  double direct_rel_error = 0;           // direct: |Phi_lights - absorbed/extinguished| / Phi_lights
  double seconds_direct = 0, seconds_solve = 0;
  std::vector<double> source, absorbed_walls, absorbed_gas, escaped;  // per band
  std::vector<std::string> left_out;
  std::vector<std::pair<std::string, double>> metrics;
  std::string medium_hash;  // of the medium frame solved (solve_key.h): a reused frame must match mesh.h5's
};

struct SolutionFile {
  Solution solution;
  std::vector<std::string> band_names;
  std::string mesh_fingerprint;
  std::vector<FrameReport> reports;  // one per frame
  std::map<std::string, std::string> provenance;
};

// Counts and a 64-bit FNV-1a hash of points, tets and patch assignment: "same mesh" check.
std::string mesh_fingerprint(const mesh::TetMesh& m);

// Rounds the fields stored as f32 (the table above) to the values the file gives back, so that
// a solution kept in memory (`vst run`) projects exactly as the one `vst project` reads.
void round_to_stored_precision(Solution& s);
void round_to_stored_precision(FrameSolution& f);

// Frames of an existing solution file that are written again unchanged (a frame added to a
// file, solve_stage.h): copied as stored (H5Ocopy takes the compressed chunks as they are), so
// that adding a frame costs the encoding of that frame, not of the whole file.
struct StoredFrames {
  std::filesystem::path file;         // a solution.h5, normally the one being replaced
  std::vector<std::ptrdiff_t> index;  // per frame written: its frame index in `file`; -1: from memory
};

// Writes solution.h5 and solution.xdmf into `folder` atomically (temporary names, renamed when
// complete). Refuses inconsistent data (Solution::validate) before writing anything.
// `compression`: deflate level 0 (off) .. 9 ([output] compression). `stored`: frames copied
// from another file instead of written from `s` (each must hold the same time there:
// vst::Error Internal otherwise).
void write_solution_file(const std::filesystem::path& folder, const SolutionFile& s, const mesh::MeshFile& mesh,
                         int compression = OutputSettings{}.compression, const StoredFrames* stored = nullptr);

// Reads solution.h5; vst::Error(InputFile) naming the file and dataset on any problem. Every
// field written is read back (reports included), so rewriting a file read keeps it as it was:
// what adding a frame to it does (solve_stage.h).
SolutionFile read_solution_file(const std::filesystem::path& h5_path);

}  // namespace vst::solver
