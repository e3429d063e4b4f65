#pragma once
// `vst mesh`: case -> out/mesh.h5. Reads only the case and the files it names.
#include <filesystem>
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "core/progress.h"

namespace vst::mesh {

// The case as every stage sees it: load_case, then the [fds] geometry expanded into boxes and
// regions (mesh/fds/fds_case.h). What the expansion left out goes to `notes`.
Case load_stage_case(const std::filesystem::path& file, const std::vector<std::string>& overrides = {},
                     std::vector<std::string>* notes = nullptr);

// Builds the tetrahedral domain with its patches and per-tet medium frames. Records in
// MeshFile::provenance what it did and what it left out for this scene.
MeshFile build_mesh(const Case& c, ProgressSink* progress = nullptr);

// Runs build_mesh and writes mesh.h5 + mesh.xdmf into `out_dir`. Returns the written path.
std::filesystem::path run_mesh_stage(const Case& c, const std::filesystem::path& out_dir, ProgressSink* progress = nullptr);

// FNV-1a 64-bit hash of a file's bytes, as 16 hex digits (provenance of inputs).
std::string file_hash(const std::filesystem::path& p);

}  // namespace vst::mesh
