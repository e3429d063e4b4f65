#pragma once
// `vst compare`, part 1: FDS's own grey radiative transfer problem and its answer, read from an
// FDS 6.10.1 run, and their mapping onto VST's tets and wall patches (docs/fds-compare.md).
//
// | quantity          | FDS output (file)                        | unit here | mapping                          |
// |-------------------|------------------------------------------|-----------|----------------------------------|
// | T (gas)           | 3D SLCC TEMPERATURE (.sf, degC)          | K         | tet: emission-weighted, see below|
// | kappa             | 3D SLCC ABSORPTION COEFFICIENT (.sf)     | 1/m       | tet: volume average              |
// | G                 | 3D SLCC INTEGRATED INTENSITY (.sf, kW/m2)| W/m^2     | tet: volume average              |
// | T_w               | BNDF WALL TEMPERATURE (.bf, degC)        | K         | patch: area average of T_w^4     |
// | q_inc             | BNDF INCIDENT HEAT FLUX (.bf, kW/m2)     | W/m^2     | patch: area average              |
// | DEVC G, kappa, T  | CHID_devc.csv (1 s averages)             | W/m^2,... | at the device point              |
//
// Tet averages use kSamplesPerTet points per tet: the centroids of the 64 equal-volume
// sub-tets of two levels of midpoint (Bey) subdivision, so the mean over the points is the
// volume-weighted average over the FDS cells the tet overlaps to within the sub-tet size
// (about a quarter of the tet edge). Emission is averaged as kappa T^4 (what the gas radiates,
// Modest eq. 10.5), T reported as (<kappa T^4> / <kappa>)^(1/4).
// Boundary-file values sit at the patch nodes (mesh/fds/boundary_file.h) and are interpolated
// bilinearly in the wall plane; a VST boundary face is matched to the FDS patch whose plane,
// normal (FDS ior points into the gas, VST normals out of it) and extent contain its centroid.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/fds/boundary_file.h"
#include "mesh/fds/smv.h"
#include "mesh/tet_mesh.h"

namespace vst::validation::fds_compare {

inline constexpr int kSamplesPerTet = 64;
inline constexpr double kCelsiusToKelvin = 273.15;

// The DEVC columns of the run's _devc.csv (NaN-free rows only), SI units.
struct DevcSeries {
  std::string id;
  std::vector<double> t, value;  // s; W/m^2 (kW/m^2 columns converted), 1/m, K (C converted)
  double at(double time) const;  // the row nearest to `time`
};

// FDS's radiation problem on its (single) mesh at the 3D slice times, cells 0-based i fastest.
struct FdsRadiation {
  std::string smv_path;
  std::vector<double> x, y, z;                              // node coordinates of mesh 1, m
  std::vector<double> times;                                // s, the slice frames' own times
  std::vector<std::vector<double>> temperature, kappa, G;   // [frame][cell]: K, 1/m, W/m^2
  std::vector<std::uint8_t> solid;                          // [cell] 1 = inside an OBST
  mesh::fds::BoundaryFile wall_temperature, incident_flux;  // as written (degC, kW/m^2)
  std::vector<std::size_t> wall_frame, flux_frame;          // boundary-file frame of each slice frame
  std::vector<DevcSeries> devc;                             // every DEVC column
  std::vector<DevcSeries> hrr;                              // _hrr.csv: HRR, Q_RADI, ... (W)
  DevcSeries step_size;                                     // _steps.csv: time step (s) vs time
  glm::dvec3 devc_point{2.05, 0.65, 1.65};                  // the G_X205 device (README)
  // HRRPUV per cell (W/m^3) at each slice frame from the HRRPUV SMOKE3D (bytes b = int(254 q /
  // 1200 kW/m^3) at nodes, each the mean of its 8 cells): a cell gets the mean of its 8 corner
  // nodes at (b + 0.5) / 254 * 1200 kW/m^3 (0 where b = 0), rescaled so that sum q V equals
  // the HRR of _hrr.csv at that time. Empty when the run has no HRRPUV SMOKE3D.
  std::vector<std::vector<double>> hrrpuv;
  // From the FDS log (CHID.out); NaN / 0 where not printed.
  double radiative_fraction = std::numeric_limits<double>::quiet_NaN();
  int angles = 0, time_step_increment = 0, angle_increment = 0;

  int nx() const { return int(x.size()) - 1; }
  int ny() const { return int(y.size()) - 1; }
  int nz() const { return int(z.size()) - 1; }
  std::size_t num_cells() const { return std::size_t(nx()) * std::size_t(ny()) * std::size_t(nz()); }
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(nx()) * (std::size_t(j) + std::size_t(ny()) * std::size_t(k));
  }
  // Cell holding p (clamped onto the mesh), as {i, j, k}.
  std::array<int, 3> cell_of(const glm::dvec3& p) const;
  const DevcSeries* find_devc(const std::string& id) const;  // nullptr if absent
};

const DevcSeries* find_series(const std::vector<DevcSeries>& v, const std::string& id);  // nullptr if absent

// Reads the TEMPERATURE, ABSORPTION COEFFICIENT and INTEGRATED INTENSITY 3D cell-centred
// slices, the WALL TEMPERATURE and INCIDENT HEAT FLUX boundary files and the DEVC csv of an
// FDS run. vst::Error(InputFile) naming the .smv when the run has several meshes, a quantity is
// missing, or the slices do not share their times; NotImplemented for multi-mesh runs.
FdsRadiation load_fds_radiation(const mesh::fds::SmvCase& smv);

// FDS's RTE_SOURCE_CORRECTION (radi.f90, grey gas, default on): in "flame" cells, where
// chi_r q''' > QR_CLIP, FDS replaces the emission 4 kappa sigma T^4 by C times it, with
//   C = sum_flame (chi_r q''' + kappa G) V / sum_flame 4 kappa sigma T^4 V
// so that the flame cells lose chi_r of the heat release by radiation. Returns the per-cell
// emission multiplier of frame `frame` (C in flame cells, 1 elsewhere) and C, with q''' from
// `hrrpuv`, G FDS's own (its UII), chi_r the run's radiative fraction, QR_CLIP = 10 kW/m^3
// (FDS's default). Empty (and C = 1) without HRRPUV data.
inline constexpr double kQrClip = 10e3;  // W/m^3
std::vector<double> flame_correction(const FdsRadiation& f, std::size_t frame, double& C, std::size_t& flame_cells);

// The kSamplesPerTet sample points of tet t (barycentric centroids of the equal-volume sub-tets).
std::array<glm::dvec3, kSamplesPerTet> tet_sample_points(const mesh::TetMesh& m, std::size_t t);

// FDS cell of every sample point of every tet: cells[t * kSamplesPerTet + s] (solid cells are
// kept: tet_average skips them).
struct TetSamples {
  std::vector<std::uint32_t> cells;
};
TetSamples sample_tets(const FdsRadiation& f, const mesh::TetMesh& m);
// Mean over the fluid samples of each tet of a cell field (all samples solid: the first one).
std::vector<double> tet_average(const FdsRadiation& f, const TetSamples& s, const std::vector<double>& cell_values);

// One VST boundary face matched to an FDS boundary patch.
struct FaceMatch {
  int fds_patch = -1;   // index into the boundary file's patches, -1: none (open vent, other)
  glm::dvec3 point{0};  // the face centroid
};
// Matches the boundary face centroid `p` with VST outward normal `n` (out of the fluid).
int find_boundary_patch(const FdsRadiation& f, const mesh::fds::BoundaryFile& bf, const glm::dvec3& p, const glm::dvec3& n);
std::vector<FaceMatch> match_boundary_faces(const FdsRadiation& f, const mesh::TetMesh& m);
// Value of boundary-file frame `frame` at point p of patch `patch`: bilinear in the node values.
double boundary_value(const FdsRadiation& f, const mesh::fds::BoundaryFile& bf, std::size_t frame, int patch,
                      const glm::dvec3& p);

}  // namespace vst::validation::fds_compare
