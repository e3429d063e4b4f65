// OpenFOAM (ESI v1912) case of a grey VST case: polyMesh, initial fields, radiation and solver
// dictionaries (openfoam_export.h; docs/openfoam.md). Everything physical is taken from the
// transport problem VST itself solves (solver::FrameProblem): per-cell kappa, sigma_s and
// emission kappa sigma T^4 / pi, per-patch reflectance rho and exitance eps sigma T_w^4, so
// both codes see one problem.
#include "validation/openfoam_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "solver/optics/thermal.h"
#include "solver/stage/frame_problem.h"

namespace vst::validation::openfoam {

namespace fs = std::filesystem;

namespace {

constexpr double kSigma = optics::kStefanBoltzmann;

std::string num(double v, int digits = 17) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string header(const std::string& cls, const std::string& object, const std::string& location,
                   const std::string& note = "") {
  std::string s =
      "/*--------------------------------*- C++ -*----------------------------------*\\\n"
      "  Written by vst openfoam export (VST); OpenFOAM v1912 format.\n"
      "\\*---------------------------------------------------------------------------*/\n"
      "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " +
      cls + ";\n";
  if (!note.empty()) s += "    note        \"" + note + "\";\n";
  s += "    location    \"" + location + "\";\n    object      " + object + ";\n}\n\n";
  return s;
}

void write(const fs::path& dir, const std::string& rel, const std::string& text) {
  const fs::path p = dir / rel;
  create_folder(p.parent_path());
  write_text_atomically(p, text);
}

// OpenFOAM words: letters, digits, '_' (safe in every dictionary position); not a leading digit.
std::string foam_word(const std::string& s) {
  std::string w;
  for (char ch : s) w += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (w.empty() || std::isdigit(static_cast<unsigned char>(w[0]))) w = "p_" + w;
  return w;
}

// "uniform v" when every value agrees, else the nonuniform list.
std::string scalar_field(const std::vector<double>& v) {
  if (!v.empty() && std::all_of(v.begin(), v.end(), [&](double x) { return x == v[0]; })) return "uniform " + num(v[0]);
  std::string s = "nonuniform List<scalar>\n" + std::to_string(v.size()) + "\n(\n";
  for (double x : v) s += num(x) + "\n";
  return s + ")\n";
}

// One value per patch group from the per-VST-patch values; a group must agree to rel 1e-9.
std::vector<double> per_group(const std::vector<double>& per_patch, const PatchGroups& g, const char* what, const Case& c) {
  std::vector<double> out(g.names.size(), std::nan(""));
  for (std::size_t p = 0; p < per_patch.size(); ++p) {
    double& o = out[std::size_t(g.of_vst_patch[p])];
    if (std::isnan(o)) o = per_patch[p];
    else if (std::abs(o - per_patch[p]) > 1e-9 * std::max(std::abs(o), 1e-30))
      throw Error(ErrorCategory::CaseFile,
                  std::string("OpenFOAM export: patch '") + g.names[std::size_t(g.of_vst_patch[p])] + "' mixes " + what +
                      " values " + num(o, 6) + " and " + num(per_patch[p], 6),
                  {c.file.string()});
  }
  return out;
}

// Min / max of a per-tet coefficient; the constant OpenFOAM models need one value.
double uniform_value(const std::vector<double>& v, const char* what, const Case& c) {
  if (v.empty()) return 0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  if (*hi - *lo > 1e-9 * std::max(*hi, 1e-30))
    throw Error(ErrorCategory::CaseFile,
                std::string("OpenFOAM export: ") + what + " varies between cells (" + num(*lo, 6) + " .. " + num(*hi, 6) +
                    " 1/m); constantAbsorptionEmission / constantScatter "
                    "take one value",
                {c.file.string()});
  return *lo;
}

std::string patch_entries(const PatchGroups& g, const std::function<std::string(std::size_t)>& body) {
  std::string s = "boundaryField\n{\n";
  for (std::size_t i = 0; i < g.names.size(); ++i) s += "    " + g.names[i] + "\n    {\n" + body(i) + "    }\n";
  return s + "}\n";
}

void write_poly_mesh(const fs::path& dir, const PolyMesh& m) {
  const std::string note = "nPoints:" + std::to_string(m.points.size()) + "  nCells:" + std::to_string(m.num_cells) +
      "  nFaces:" + std::to_string(m.faces.size()) + "  nInternalFaces:" + std::to_string(m.num_internal());
  const std::string loc = "constant/polyMesh";
  std::string s = header("vectorField", "points", loc) + std::to_string(m.points.size()) + "\n(\n";
  // Appended piece by piece: GCC 12 gives a false -Wrestrict on the chain "(" + num(x) + ...
  for (const auto& p : m.points) {
    s += '(';
    s += num(p.x);
    s += ' ';
    s += num(p.y);
    s += ' ';
    s += num(p.z);
    s += ")\n";
  }
  write(dir, loc + "/points", s + ")\n");
  s = header("faceList", "faces", loc) + std::to_string(m.faces.size()) + "\n(\n";
  for (const auto& f : m.faces)
    s += "3(" + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + ")\n";
  write(dir, loc + "/faces", s + ")\n");
  auto labels = [&](const char* name, const std::vector<std::int32_t>& v) {
    std::string t = header("labelList", name, loc, note) + std::to_string(v.size()) + "\n(\n";
    for (auto x : v) t += std::to_string(x) + "\n";
    write(dir, loc + "/" + name, t + ")\n");
  };
  labels("owner", m.owner);
  labels("neighbour", m.neighbour);
  s = header("polyBoundaryMesh", "boundary", loc) + std::to_string(m.patches.size()) + "\n(\n";
  for (const auto& p : m.patches)
    s += "    " + p.name +
        "\n    {\n        type            wall;\n        inGroups        1(wall);\n        nFaces          " +
        std::to_string(p.size) + ";\n        startFace       " + std::to_string(p.start) + ";\n    }\n";
  write(dir, loc + "/boundary", s + ")\n");
}

}  // namespace

PolyMesh make_poly_mesh(const mesh::TetMesh& m, const std::vector<int>& patch_of_face,
                        const std::vector<std::string>& names) {
  if (m.neighbors.size() != m.tets.size() || patch_of_face.size() != m.boundary_faces.size() ||
      m.boundary_face_tet.size() != m.boundary_faces.size())
    throw Error(ErrorCategory::Internal, "OpenFOAM export: mesh connectivity sizes disagree", {});
  PolyMesh pm;
  pm.points = m.points;
  pm.num_cells = m.tets.size();
  // Internal faces in upper-triangular order (OpenFOAM: owner < neighbour, sorted by owner,
  // then neighbour); the face is tet_face(owner), whose right-hand normal points out of the
  // owner, i.e. towards the neighbour as OpenFOAM requires.
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    std::vector<std::pair<std::int32_t, int>> up;
    for (int i = 0; i < 4; ++i) {
      const std::int32_t u = m.neighbors[t][std::size_t(i)];
      if (u == std::int32_t(t) || u >= std::int32_t(m.tets.size()))
        throw Error(ErrorCategory::Internal, "OpenFOAM export: tet " + std::to_string(t) + " has a bad neighbour", {});
      if (u > std::int32_t(t)) up.emplace_back(u, i);
    }
    std::sort(up.begin(), up.end());
    for (const auto& [u, i] : up) {
      pm.faces.push_back(m.tet_face(t, i));
      pm.owner.push_back(std::int32_t(t));
      pm.neighbour.push_back(u);
    }
  }
  // Boundary faces patch by patch, by owner within a patch; VST boundary faces already point
  // out of the fluid.
  std::vector<std::vector<std::int32_t>> by_patch(names.size());
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const int g = patch_of_face[b];
    if (g < 0 || std::size_t(g) >= names.size())
      throw Error(ErrorCategory::Internal, "OpenFOAM export: boundary face " + std::to_string(b) + " has no patch", {});
    by_patch[std::size_t(g)].push_back(std::int32_t(b));
  }
  for (std::size_t g = 0; g < names.size(); ++g) {
    auto& fs_ = by_patch[g];
    std::stable_sort(fs_.begin(), fs_.end(), [&](auto a, auto b) {
      return m.boundary_face_tet[std::size_t(a)] < m.boundary_face_tet[std::size_t(b)];
    });
    pm.patches.push_back({names[g], pm.faces.size(), fs_.size()});
    for (auto b : fs_) {
      pm.faces.push_back(m.boundary_faces[std::size_t(b)]);
      pm.owner.push_back(m.boundary_face_tet[std::size_t(b)]);
      pm.boundary_face.push_back(b);
    }
  }
  return pm;
}

PatchGroups patch_groups(const Case& c, const mesh::MeshFile& file) {
  PatchGroups g;
  std::map<std::pair<int, int>, int> index;  // (region, -1) or (-1, material) -> group
  std::set<std::string> used;
  for (const auto& p : file.mesh.patches) {
    const std::pair<int, int> key = p.region >= 0 ? std::pair{p.region, -1} : std::pair{-1, p.material};
    auto it = index.find(key);
    if (it == index.end()) {
      std::string base;
      if (p.region >= 0)
        base = std::size_t(p.region) < c.surfaces.size() && !c.surfaces[std::size_t(p.region)].name.empty()
            ? c.surfaces[std::size_t(p.region)].name
            : "region" + std::to_string(p.region);
      else
        base = p.material >= 0 && std::size_t(p.material) < file.material_names.size()
            ? file.material_names[std::size_t(p.material)]
            : "material" + std::to_string(p.material);
      std::string name = foam_word(base);
      for (int k = 2; used.count(name); ++k) name = foam_word(base) + "_" + std::to_string(k);
      used.insert(name);
      it = index.emplace(key, int(g.names.size())).first;
      g.names.push_back(name);
    }
    g.of_vst_patch.push_back(it->second);
  }
  return g;
}

ExportSummary export_case(const Case& c, const mesh::MeshFile& file, const fs::path& dir, const ExportSettings& s) {
  if (c.solver.bands != BandMode::Grey)
    throw Error(ErrorCategory::CaseFile,
                "OpenFOAM export needs the grey thermal band set ([solver] bands = \"grey\"), not " +
                    std::string(to_string(c.solver.bands)),
                {c.file.string()});
  if (s.model != "fvDOM" && s.model != "P1")
    throw Error(ErrorCategory::CaseFile, "OpenFOAM export: model '" + s.model + "': expected fvDOM or P1",
                {c.file.string()});
  if (s.n_phi < 1 || s.n_theta < 1)
    throw Error(ErrorCategory::CaseFile, "OpenFOAM export: nPhi and nTheta must be >= 1", {c.file.string()});
  const solver::FrameProblem fp(c, file, 0);
  const auto& pb = fp.problem;
  if (pb.has_patch_direct() || pb.has_tet_direct())
    throw Error(ErrorCategory::CaseFile,
                "OpenFOAM export: the case has light sources; their direct light has no counterpart "
                "in the exported thermal case",
                {c.file.string()});
  const mesh::TetMesh& m = file.mesh;
  const std::size_t nt = m.num_tets();
  std::vector<double> kappa(nt, 0.0), sigma(nt, 0.0), Tgas(nt, c.medium.temperature);
  for (std::size_t t = 0; t < nt; ++t) {
    kappa[t] = fp.medium.kappa(std::int32_t(t), 0);
    sigma[t] = fp.medium.sigma_s(std::int32_t(t), 0);
    // Gas temperature from the emission VST solves with, kappa sigma T^4 / pi (Modest eq. 10.5).
    if (kappa[t] > 0)
      Tgas[t] = std::pow(std::numbers::pi * fp.medium.emission(std::int32_t(t), 0) / (kappa[t] * kSigma), 0.25);
  }
  ExportSummary sum;
  sum.kappa = uniform_value(kappa, "kappa", c);
  sum.sigma_s = uniform_value(sigma, "sigma_s", c);

  const PatchGroups g = patch_groups(c, file);
  std::vector<double> eps_p(m.patches.size()), Tw_p(m.patches.size());
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    eps_p[p] = 1.0 - pb.reflectance[p];
    const int mat = m.patches[p].material;
    const double Tmat = mat >= 0 && std::size_t(mat) < c.materials.size() ? c.materials[std::size_t(mat)].temperature : 0.0;
    // Wall temperature from the exitance eps sigma T_w^4 (openings: their ambient pi L_open).
    Tw_p[p] = eps_p[p] > 0 ? std::pow(pb.exitance[p] / (eps_p[p] * kSigma), 0.25) : Tmat;
  }
  const std::vector<double> eps = per_group(eps_p, g, "emissivity", c), Tw = per_group(Tw_p, g, "wall temperature", c);
  std::vector<int> face_group(m.boundary_faces.size());
  for (std::size_t b = 0; b < face_group.size(); ++b) face_group[b] = g.of_vst_patch[std::size_t(m.boundary_face_patch[b])];
  const PolyMesh pm = make_poly_mesh(m, face_group, g.names);
  create_folder(dir);
  write_poly_mesh(dir, pm);
  mesh::write_mesh_file(dir / "vst", file);

  const bool fvdom = s.model == "fvDOM";
  write(dir, "0/T",
        header("volScalarField", "T", "0") + "dimensions      [0 0 0 1 0 0 0];\n\ninternalField   " + scalar_field(Tgas) +
            ";\n\n" + patch_entries(g, [&](std::size_t i) {
              return "        type            fixedValue;\n        value           uniform " + num(Tw[i]) + ";\n";
            }));
  write(dir, "0/p",
        header("volScalarField", "p", "0") + "dimensions      [1 -1 -2 0 0 0 0];\n\ninternalField   uniform 1e5;\n\n" +
            patch_entries(g, [](std::size_t) {
              return "        type            calculated;\n        value           uniform 1e5;\n";
            }));
  write(dir, "0/U",
        header("volVectorField", "U", "0") + "dimensions      [0 1 -1 0 0 0 0];\n\ninternalField   uniform (0 0 0);\n\n" +
            patch_entries(g, [](std::size_t) {
              return "        type            fixedValue;\n        value           uniform (0 0 0);\n";
            }));
  write(dir, "0/G",
        header("volScalarField", "G", "0") + "dimensions      [1 0 -3 0 0 0 0];\n\ninternalField   uniform 0;\n\n" +
            patch_entries(g, [&](std::size_t) {
              return std::string(fvdom ? "        type            calculated;\n"
                                       : "        type            MarshakRadiation;\n") +
                  "        value           uniform 0;\n";
            }));
  if (fvdom)
    write(dir, "0/IDefault",
          header("volScalarField", "IDefault", "0") + "dimensions      [1 0 -3 0 0 0 0];\n\ninternalField   uniform 0;\n\n" +
              patch_entries(g, [](std::size_t) {
                return "        type            greyDiffusiveRadiation;\n        value           uniform 0;\n";
              }));
  std::string brp = header("dictionary", "boundaryRadiationProperties", "constant");
  for (std::size_t i = 0; i < g.names.size(); ++i)
    brp += g.names[i] + "\n{\n    type            lookup;\n    emissivity      " + num(eps[i]) + ";\n    absorptivity    " +
        num(eps[i]) + ";\n    transmissivity  0;\n}\n";
  write(dir, "constant/boundaryRadiationProperties", brp);

  // Radiation model. Emission coefficient = absorption (grey gas in local equilibrium).
  std::string rp =
      header("dictionary", "radiationProperties", "constant") + "radiation       on;\nradiationModel  " + s.model + ";\n";
  if (fvdom)
    rp += "fvDOMCoeffs\n{\n    nPhi        " + std::to_string(s.n_phi) +
        ";    // azimuthal angles per quadrant\n    nTheta      " + std::to_string(s.n_theta) +
        ";    // polar angles over 0..pi: " + std::to_string(4 * s.n_phi * s.n_theta) + " rays\n    tolerance   " +
        num(s.tolerance) + ";\n    maxIter     " + std::to_string(s.max_iter) + ";\n}\n";
  rp +=
      "solverFreq      1;\n\nabsorptionEmissionModel constantAbsorptionEmission;\nconstantAbsorptionEmissionCoeffs\n{\n"
      "    absorptivity    absorptivity [0 -1 0 0 0 0 0] " +
      num(sum.kappa) + ";\n    emissivity      emissivity   [0 -1 0 0 0 0 0] " + num(sum.kappa) +
      ";\n    E               E            [1 -1 -3 0 0 0 0] 0;\n}\n\n";
  if (sum.sigma_s > 0) {
    // Linear-anisotropic coefficient C = 3 g (P1: sigma_eff = sigma (3 - C) / 3; Modest eq. 16.38).
    const double g3 = 3.0 * fp.medium.phase(0).mean_cosine();
    rp += "scatterModel    constantScatter;\nconstantScatterCoeffs\n{\n    sigma           sigma [0 -1 0 0 0 0 0] " +
        num(sum.sigma_s) + ";\n    C               C     [0 0 0 0 0 0 0] " + num(g3) + ";\n}\n";
    if (fvdom)
      sum.notes.push_back(
          "fvDOM in OpenFOAM v1912 ignores the scatter model (a run with constantScatter sigma = 5 1/m gives "
          "bit-identical G and qin): its answer is that of the non-scattering gas with kappa = " +
          num(sum.kappa, 6) + " 1/m; use --model P1 for a scattering OpenFOAM solution");
    if (!fp.medium.phase(0).isotropic())
      sum.notes.push_back(std::string("phase function ") + fp.medium.phase(0).name() +
                          " reduced to its mean cosine (C = 3 g = " + num(g3, 4) + ")");
  } else {
    rp += "scatterModel    none;\n";
  }
  write(dir, "constant/radiationProperties", rp + "sootModel       none;\n");
  // Only h <-> T matters (frozen energy): hConst makes h linear in T, so T round-trips exactly.
  write(dir, "constant/thermophysicalProperties",
        header("dictionary", "thermophysicalProperties", "constant") +
            "thermoType\n{\n    type            heRhoThermo;\n    mixture         pureMixture;\n    transport       const;\n"
            "    thermo          hConst;\n    equationOfState perfectGas;\n    specie          specie;\n    energy          "
            "sensibleEnthalpy;\n}\n\n"
            "mixture\n{\n    specie         { molWeight 28.9; }\n    thermodynamics { Cp 1000; Hf 0; }\n    transport      "
            "{ mu 1.8e-05; Pr 0.7; }\n}\n");

  write(dir, "system/controlDict",
        header("dictionary", "controlDict", "system") +
            "application     thermoFoam;  // energy on a frozen flow field; radiation->correct() after the energy step\n"
            "startFrom       startTime;\nstartTime       0;\nstopAt          endTime;\nendTime         1;\ndeltaT          "
            "1;\n"
            "writeControl    timeStep;\nwriteInterval   1;\nwriteFormat     ascii;\nwritePrecision  12;\nwriteCompression "
            "off;\n"
            "timeFormat      general;\ntimePrecision   6;\nrunTimeModifiable false;\n");
  write(
      dir, "system/fvSchemes",
      header("dictionary", "fvSchemes", "system") +
          "ddtSchemes      { default steadyState; }\ngradSchemes     { default Gauss linear; }\n"
          "divSchemes\n{\n    default         none;\n    div(phi,h)      Gauss upwind;\n    div(phi,K)      Gauss upwind;\n"
          "    div(Ji,Ii_h)    Gauss upwind;  // step scheme: positive, first order (VST scheme = \"Step\")\n}\n"
          "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
          "snGradSchemes   { default corrected; }\n");
  write(dir, "system/fvSolution",
        header("dictionary", "fvSolution", "system") +
            "solvers\n{\n"
            "    // Frozen energy: no residual reaches this tolerance, so the h solve stops before its\n"
            "    // first iteration and T keeps the exported values (vst openfoam compare checks it).\n"
            "    \"(h|e)\" { solver PBiCGStab; preconditioner DILU; tolerance 1e300; relTol 0; minIter 0; maxIter 0; }\n"
            "    \"Ii.*\"  { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; maxIter 1000; }\n"
            "    G       { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; maxIter 1000; }\n"
            "}\n\nSIMPLE { }\nPIMPLE { nOuterCorrectors 1; }\n");

  sum.cells = pm.num_cells;
  sum.faces = pm.faces.size();
  sum.internal_faces = pm.num_internal();
  sum.points = pm.points.size();
  sum.patches = g.names;
  return sum;
}

}  // namespace vst::validation::openfoam
