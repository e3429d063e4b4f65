#pragma once
// out/mesh.h5 + out/mesh.xdmf: the mesh stage's product. HDF5 types stay in the .cpp.
// Layout (docs/file-formats.md, "mesh.h5"): root attributes format = "vst-mesh",
// format_version = 1; /points (N×3 f64), /tets (M×4 i32), /neighbors (M×4 i32),
// /boundary/{faces (F×3), tet, patch, material (F) i32}, /patches/{material, region,
// surface (P i32), area (P f64), normal, centroid (P×3 f64)}, /materials/names (K strings),
// /medium (attributes quantity, unit) with /medium/times (T f64) and /medium/frame_NNNN
// (M f64), /statistics (one attribute per MeshStatistics field), /provenance (one string
// attribute per entry). mesh.xdmf: temporal collection over the frames, each a spatial
// collection of the tets (medium) and the boundary triangles (patch, material).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mesh/tet_mesh.h"
#include "core/case.h"

namespace vst::mesh {

struct MeshFile {
  TetMesh mesh;
  std::vector<std::string> material_names;
  MediumSettings::Quantity medium_quantity = MediumSettings::Quantity::SootDensity;
  std::vector<double> medium_times;                // s
  std::vector<std::vector<double>> medium_frames;  // [frame][tet], kg/m^3 or 1/m
  MeshStatistics stats;
  std::map<std::string, std::string> provenance;  // case hash, settings, left-out notes
};

// Writes mesh.h5 and mesh.xdmf (atomically: temporary name, then rename) into `folder`,
// creating it if needed. Inconsistent data (sizes, indices out of range, negative or
// non-finite medium) is refused with vst::Error(Internal) before anything is written;
// a failure to write is vst::Error(Io). `compression`: deflate level 0 (off) .. 9 ([output]
// compression); lossless, every dataset keeps its type (the solver re-reads all of them).
void write_mesh_file(const std::filesystem::path& folder, const MeshFile& m,
                     int compression = OutputSettings{}.compression);

// The medium frame a time asks for (`vst solve --frame T`, `vst project --frame T`): the one
// nearest `time`, which must lie within half a frame spacing of the first and last frames
// (with one frame: be its time). vst::Error(Usage) otherwise, naming the frames there are. A
// file without medium frames has one frame, at t = 0.
std::size_t medium_frame_at(const MeshFile& m, double time);

// Reads mesh.h5; throws vst::Error(InputFile) naming the file and dataset on any problem.
MeshFile read_mesh_file(const std::filesystem::path& h5_path);

}  // namespace vst::mesh
