#pragma once
// The frames an earlier solution.h5 lends to this solve (`vst solve --frame`, `--resume`,
// `vst run --resume`; issue 19). A stored frame is kept only if the file was solved from the
// same key (solve_key.h) and, where mesh.h5 has a frame of its time, from that frame's very
// medium: frames of different settings are never mixed in one file. Kept frames are exactly
// what the file holds (per-tet fields as their float32 values), so a file rewritten with one
// more frame holds the others bit for bit.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/stage_key.h"
#include "mesh/io/mesh_file.h"
#include "solver/stage/solution_file.h"

namespace vst::solver {

struct EarlierSolution {
  bool exists = false;
  SolutionFile file;            // the frames kept, in time order; nothing when mismatch is set
  std::vector<std::ptrdiff_t> index;  // per frame kept: its frame index in the file (StoredFrames)
  std::string mismatch;         // why no frame can be kept: "was solved with other settings: ..."
  std::vector<double> unknown;  // times of kept frames mesh.h5's medium lacks (kept all the same)
};

// `key`: solve_key of this case and mesh. A file that cannot be read is a mismatch, not an
// error: --overwrite replaces it like one of other settings.
EarlierSolution read_earlier_solution(const std::filesystem::path& h5, const StageKey& key, const mesh::MeshFile& m);

// Puts a frame into `s` in time order, replacing a frame of the same time; returns its index.
// `s` must be of the same bands, sizes and SH order (vst::Error Internal otherwise), or empty of
// frames and sizes (then it takes this frame's, and `band_names`). `stored`, if given, follows
// (StoredFrames::index: the new frame is -1, from memory).
std::size_t put_frame(SolutionFile& s, FrameSolution frame, FrameReport report, const Solution& shape,
                      const std::vector<std::string>& band_names, std::vector<std::ptrdiff_t>* stored = nullptr);

// "0, 10, 20" (s), for log lines.
std::string times_text(const std::vector<double>& times);

}  // namespace vst::solver
