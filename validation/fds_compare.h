#pragma once
// `vst compare CASE`: VST's zone method and discrete ordinates solve FDS's own grey radiation
// problem (kappa, T, wall temperatures of an FDS run, fds_compare_fields.h) per slice frame,
// and the incident radiation G in the gas and the incident wall flux are compared with FDS's
// answer per region (docs/fds-compare.md).
//
// Regions (per tet by its centroid; per patch by its normal):
// | region      | definition                                                          | why                                   |
// |-------------|---------------------------------------------------------------------|---------------------------------------|
// | plume       | x 0.6-1.5, y 0.2-1.1 m, all heights: the burner as FDS snapped it   | the flame and its emission (and FDS's |
// |             | (x 0.8-1.3, y 0.4-0.9) widened by 0.2 m for the plume's spread      | flame-zone source correction)         |
// | upper layer | outside the plume, z > z_layer                                      | hot, sooty, optically active gas      |
// | lower layer | outside the plume, z <= z_layer (all of it while no layer exists)   | cold clear gas, lit by the layer      |
// | gas         | every tet                                                           |                                       |
// | walls       | every non-open patch with an FDS value; ceiling / floor / sides by   | the wall heat load                    |
// |             | the patch normal                                                    |                                       |
// z_layer: the height where FDS's horizontally averaged temperature profile (fluid cells
// outside the plume) first falls below (T_top + T_bottom) / 2, scanning down from the ceiling,
// linear between cell centres; no layer while T_top - T_bottom < 5 K.
// Statistics (gas: volume-weighted over the tets, walls: area-weighted over the patches):
// mean G_FDS, mean G_VST, mean and RMS of (G_VST - G_FDS) / G_FDS.
#include <filesystem>
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "validation/fds_compare_fields.h"
#include "validation/fds_compare_solve.h"

namespace vst::validation::fds_compare {

struct CompareOptions {
  std::vector<std::string> methods{"zone", "dom", "dom_fds", "dom_fc"};
  double frame = -1;  // s: only the slice frame nearest this time (within 0.05 s); < 0: all
};

struct RegionStats {
  std::string region, method;
  double mean_fds = 0, mean_vst = 0, mean_rel = 0, rms_rel = 0;  // W/m^2, -, -
  double measure = 0;                                            // m^3 or m^2 counted
  std::size_t count = 0;                                         // tets or patches
};

struct FrameReport {
  double time = 0;
  double layer_height = 0, t_top = 0, t_bottom = 0;  // m (NaN: no layer), K
  FrameFields fields;
  std::vector<MethodResult> results;
  std::vector<RegionStats> gas, walls;
  double devc_G = 0, devc_kappa = 0, devc_T = 0;  // the DEVC 1 s averages nearest this time
  double cell_G = 0;                              // FDS's slice value in the device's cell
  std::vector<double> method_G_at_devc;           // per method: G of the tet holding the point
};

struct CompareResult {
  mesh::MeshFile file;
  FdsRadiation fds;
  std::vector<FaceMatch> faces;
  std::vector<FrameReport> frames;
  std::vector<std::string> methods, notes;
  double seconds_mesh = 0, seconds_read = 0, seconds_total = 0;
};

// Regions of the header table.
bool in_plume(const glm::dvec3& p);
// Layer height and the top / bottom temperatures of FDS frame `frame` (see the header).
void layer_height(const FdsRadiation& f, std::size_t frame, double& z_layer, double& t_top, double& t_bottom);
// Region statistics of one frame (gas regions per tet, wall regions per patch).
void region_statistics(const mesh::TetMesh& m, FrameReport& r, const std::vector<std::string>& methods);

// Meshes the case (an [fds] case of a run with the radiation outputs), reads FDS's problem and
// answer, and solves every selected frame with every method. vst::Error(CaseFile) if the case
// has no [fds] run or is not grey, Usage for an unknown method or a frame time not in the run.
CompareResult run_compare(const Case& c, const CompareOptions& o);

// compare.md, compare_<t>s.vtk, walls_<t>s.vtk, compare.png (G against height through the DEVC
// point, last frame) and compare_walls.png (ceiling incident flux along y = 1.0 m) in `dir`.
void write_compare_outputs(const CompareResult& r, const Case& c, const std::filesystem::path& dir);

// The markdown report alone.
std::string compare_markdown(const CompareResult& r, const Case& c);

}  // namespace vst::validation::fds_compare
