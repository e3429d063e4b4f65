#pragma once
// `vst openfoam export CASE DIR`: a grey VST case as an OpenFOAM (ESI v1912) case whose
// radiation model (fvDOM, or P1) solves the same radiative transfer on the same tetrahedra,
// for a frozen temperature field (docs/openfoam.md). Written:
//
// | file                                  | content                                                |
// |---------------------------------------|--------------------------------------------------------|
// | constant/polyMesh/points, faces,      | the tets as OpenFOAM cells in VST order; internal faces |
// | owner, neighbour, boundary            | by (owner, neighbour) ascending, boundary faces grouped |
// |                                       | by patch; every face's normal points owner->neighbour / |
// |                                       | out of the domain                                       |
// | 0/T                                   | K: gas temperature per cell (from kappa B = kappa sigma |
// |                                       | T^4 / pi), fixedValue wall temperature per patch        |
// | 0/G, 0/IDefault, 0/p, 0/U             | W/m^2 (G: calculated / MarshakRadiation), W m^-2 sr^-1  |
// |                                       | (greyDiffusiveRadiation), Pa, m/s (U = 0: no flow)      |
// | constant/radiationProperties          | fvDOM nPhi, nTheta (4 nPhi nTheta rays) or P1;          |
// |                                       | constantAbsorptionEmission kappa (1/m); constantScatter |
// |                                       | sigma_s (1/m) when the case scatters                    |
// | constant/boundaryRadiationProperties  | emissivity 1 - rho per patch                            |
// | constant/thermophysicalProperties     | air-like perfect gas, hConst (only h <-> T matters)     |
// | system/controlDict, fvSchemes,        | thermoFoam, one step; the energy solve is frozen (h     |
// | fvSolution                            | tolerance 1e300: no iteration, T stays as exported)     |
// | vst/mesh.h5                           | the VST mesh the cells came from (for `compare`)        |
//
// One OpenFOAM patch per VST [[surface]] region (named after it) and per material outside
// every region (named after the material), so temperatures and emissivities differ where the
// case says. fvDOM in v1912 ignores the scatter model (checked: constantScatter sigma = 5 1/m
// gives bit-identical G and qin); P1 reads it.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "mesh/tet_mesh.h"

namespace vst::validation::openfoam {

// OpenFOAM's face-based form of a tet mesh (cells = tets in order).
struct PolyMesh {
  struct Patch {
    std::string name;
    std::size_t start = 0, size = 0;  // startFace, nFaces
  };
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::int32_t, 3>> faces;  // internal faces first, then patch by patch
  std::vector<std::int32_t> owner;                 // per face
  std::vector<std::int32_t> neighbour;             // per internal face
  std::vector<Patch> patches;
  std::vector<std::int32_t> boundary_face;  // [face - num_internal()]: the VST boundary face
  std::size_t num_internal() const { return neighbour.size(); }
  std::size_t num_cells = 0;
};

// Builds the face lists. patch_of_face[b] is the OpenFOAM patch (index into names) of VST
// boundary face b. Throws vst::Error(Internal) if the mesh's topology is inconsistent.
PolyMesh make_poly_mesh(const mesh::TetMesh& m, const std::vector<int>& patch_of_face,
                        const std::vector<std::string>& names);

// The OpenFOAM patch of each VST patch: one per [[surface]] region, one per material outside
// every region. Names are valid OpenFOAM words and unique.
struct PatchGroups {
  std::vector<std::string> names;
  std::vector<int> of_vst_patch;  // [VST patch] -> group
};
PatchGroups patch_groups(const Case& c, const mesh::MeshFile& file);

struct ExportSettings {
  std::string model = "fvDOM";  // fvDOM or P1
  int n_phi = 2, n_theta = 4;   // fvDOM: azimuthal angles per quadrant, polar angles (0..pi)
  double tolerance = 1e-6;      // fvDOM outer (wall-coupling) iteration tolerance
  int max_iter = 200;           // fvDOM outer iterations at most
};

struct ExportSummary {
  std::size_t cells = 0, faces = 0, internal_faces = 0, points = 0;
  std::vector<std::string> patches;
  double kappa = 0, sigma_s = 0;   // 1/m
  std::vector<std::string> notes;  // what the OpenFOAM case leaves out (scattering in fvDOM, ...)
};

// Writes the OpenFOAM case of frame 0 of `file` into `dir` (created; existing files replaced).
// vst::Error(CaseFile) if the case is not grey, its kappa or sigma_s vary between cells (the
// constant models need one value) or a patch group mixes emissivities / temperatures.
ExportSummary export_case(const Case& c, const mesh::MeshFile& file, const std::filesystem::path& dir,
                          const ExportSettings& s);

}  // namespace vst::validation::openfoam
