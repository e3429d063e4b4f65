#pragma once
// [solver] method = "auto" (the default): which collided-light solver a scene gets, decided
// once per run from the mesh and the first medium frame, before anything is solved, so that
// every frame of a solution has the same method. The reason is logged and kept in the
// solution's notes ("left out").
//
// | rule (in order)                                   | method | why                              |
// |---------------------------------------------------|--------|----------------------------------|
// | only one of zone / dom in this build              | it     | the other is not built           |
// | |g| > 1e-12 in some band (anisotropic scattering) | dom    | the zone method scatters         |
// |                                                   |        | isotropically after the first    |
// |                                                   |        | collision (zone_solver.h)        |
// | dense exchange areas over the zone limit (8 GB)   | dom    | 8 N^2 (bands + 4) bytes for N    |
// | (N = patches + gas zones of solver.zone_size)      |        | zones would not fit              |
// | otherwise                                         | zone   | exact exchange areas, no angular |
// |                                                   |        | discretisation (no ray effects)  |
// The gas-zone count is the zone solver's own (zones.h: solver.zone_size cells holding the
// centroid of a tet with beta > 0).
#include <string>

#include "core/case.h"
#include "mesh/io/mesh_file.h"

namespace vst::solver {

struct MethodChoice {
  SolverMethod method = SolverMethod::Zone;
  std::string reason;  // one sentence for the log and the notes
};

// The case's own method where it names one; the rules above for "auto".
MethodChoice choose_method(const Case& c, const mesh::MeshFile& file);

// The case with "auto" replaced by its choice (what every later step of the run sees).
Case with_method(const Case& c, const MethodChoice& choice);

}  // namespace vst::solver
