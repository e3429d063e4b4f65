#pragma once
// `vst openfoam compare CASE DIR`: reads the OpenFOAM result of an exported case (the last
// time folder's ASCII fields) back onto the VST mesh, solves the same problem with VST's DOM
// (an angular set matching fvDOM's rays) and zone method, and tabulates per code:
//
// | column        | unit   | meaning                                                          |
// |---------------|--------|------------------------------------------------------------------|
// | E             | W/m^2  | area-weighted mean incident flux over the [[surface]] region      |
// |               |        | (OpenFOAM: qin per face; P1: qr / eps + sigma T_w^4)             |
// | E / sigma T^4 | -      | normalised by the gas temperature's black-body exitance          |
// | error         | -      | (E / sigma T^4 - exact) / exact when an exact value is given     |
// | G diff        | -      | sqrt(sum V (G - G_OF)^2 / sum V G_OF^2): per-cell G vs OpenFOAM's |
// | seconds       | s      | OpenFOAM: DIR/wall_seconds (the script's timing of the solver    |
// |               |        | run) or the log's ExecutionTime; VST: the solve alone            |
//
// Cells map one to one (OpenFOAM cell i = VST tet i); OpenFOAM boundary faces map to VST
// boundary faces through the same make_poly_mesh ordering the export used (checked against
// constant/polyMesh/boundary).
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/case.h"

namespace vst::validation::openfoam {

// An ASCII volScalarField: internal values and each patch's "value" entry (uniform values
// expanded to the given sizes).
struct ScalarField {
  std::vector<double> internal;
  std::map<std::string, std::vector<double>> boundary;
};
// Parses OpenFOAM ASCII field text (uniform, nonuniform List<scalar> N(...), N{v}); sizes:
// cells, and faces per patch name. vst::Error(InputFile) naming `where` on a malformed file.
ScalarField parse_scalar_field(const std::string& text, std::size_t cells,
                               const std::map<std::string, std::size_t>& patch_faces, const std::string& where);

struct BoundaryPatch {
  std::string name;
  std::size_t start = 0, size = 0;
};
// constant/polyMesh/boundary text -> patches in file order.
std::vector<BoundaryPatch> parse_boundary(const std::string& text, const std::string& where);

struct CompareSettings {
  std::string region;           // [[surface]] region to sample (default: the first)
  double exact = std::nan("");  // exact E / sigma T_gas^4, if known
  bool zone = true;             // also run the zone method
};

struct CompareRow {
  std::string code, setting, note;
  double flux = 0, normalised = 0, error = std::nan(""), g_diff = std::nan(""), seconds = 0;
};

struct Comparison {
  std::vector<CompareRow> rows;
  std::string region, time_folder;
  std::size_t cells = 0;
  int rays = 0;       // OpenFOAM directions (fvDOM: 4 nPhi nTheta)
  double max_dT = 0;  // K, max |T_OpenFOAM - T_exported| over cells (frozen-energy check)
  std::vector<std::string> notes;
};

Comparison compare(const Case& c, const std::filesystem::path& dir, const CompareSettings& s);

// Markdown table of the rows.
std::string format_table(const Comparison& cmp);

}  // namespace vst::validation::openfoam
