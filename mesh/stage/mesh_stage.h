#pragma once
// `vst mesh`: case -> out/mesh.h5. Reads only the case and the files it names.
#include <filesystem>
#include <string>
#include <vector>

#include "core/case.h"
#include "core/stage_key.h"
#include "mesh/geometry/light_grading.h"
#include "mesh/io/mesh_file.h"
#include "core/progress.h"

namespace vst::mesh {

// The case as every stage sees it: load_case, then the [fds] geometry expanded into boxes and
// regions (mesh/fds/fds_case.h). What the expansion left out goes to `notes`.
Case load_stage_case(const std::filesystem::path& file, const std::vector<std::string>& overrides = {},
                     std::vector<std::string>* notes = nullptr);

// Builds the tetrahedral domain with its patches and per-tet medium frames. Records in
// MeshFile::provenance what it did and what it left out for this scene. `lights` (the case's
// point-like lights, solver/direct/grading_lights.h) grade the walls near them by
// [mesh] light_grading (mesh/geometry/light_grading.h); without them the walls are not graded.
MeshFile build_mesh(const Case& c, ProgressSink* progress = nullptr, const std::vector<GradingLight>& lights = {});

// Runs build_mesh and writes mesh.h5 + mesh.xdmf into `out_dir`. Returns the written path.
std::filesystem::path run_mesh_stage(const Case& c, const std::filesystem::path& out_dir, ProgressSink* progress = nullptr,
                                     const std::vector<GradingLight>& lights = {});

// What mesh.h5 is made from (core/stage_key.h; stored in /provenance, attribute stage_key):
// the case's keys but those the mesh stage never reads (title, camera, camera_path, sensor,
// light unless [mesh] light_grading grades the walls by the lights, solver, output, projection, and the optics of soot and materials: albedo, asymmetry,
// reflectance, luminance, ...), and "file:PATH" = file_hash of each geometry, medium and FDS
// .smv file (PATH as the case names it, relative to its folder).
// `vst run --resume` reuses a mesh.h5 whose key equals the case's.
StageKey mesh_key(const Case& c);

using vst::file_hash;  // core/stage_key.h

}  // namespace vst::mesh
