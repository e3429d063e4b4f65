// OpenFOAM result -> VST mesh, and the side-by-side solve (openfoam_import.h).
#include "validation/openfoam_import.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "mesh/io/mesh_file.h"
#include "solver/direct/medium_optics.h"
#include "solver/dom/dom_solver.h"
#include "solver/optics/thermal.h"
#include "solver/stage/frame_problem.h"
#include "solver/zone/zone_solver.h"
#include "validation/openfoam_export.h"
#include "validation/scene.h"

namespace vst::validation::openfoam {

namespace fs = std::filesystem;

namespace {

constexpr double kSigma = optics::kStefanBoltzmann;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error(ErrorCategory::InputFile, "cannot open (run OpenFOAM on the exported case first)", {p.string()});
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// OpenFOAM's ASCII dictionary syntax as tokens: ( ) { } ; single, quoted strings whole,
// comments dropped.
struct Tokens {
  std::vector<std::string> t;
  std::size_t i = 0;
  std::string where;
  Tokens(const std::string& s, std::string w) : where(std::move(w)) {
    for (std::size_t k = 0; k < s.size();) {
      const char ch = s[k];
      if (std::isspace(static_cast<unsigned char>(ch))) {
        ++k;
        continue;
      }
      if (s.compare(k, 2, "//") == 0) {
        k = s.find('\n', k);
        if (k == std::string::npos) break;
        continue;
      }
      if (s.compare(k, 2, "/*") == 0) {
        k = s.find("*/", k + 2);
        if (k == std::string::npos) break;
        k += 2;
        continue;
      }
      if (std::string("(){};").find(ch) != std::string::npos) {
        t.emplace_back(1, ch);
        ++k;
        continue;
      }
      if (ch == '"') {
        const std::size_t e = s.find('"', k + 1);
        t.push_back(s.substr(k, e == std::string::npos ? std::string::npos : e - k + 1));
        k = e == std::string::npos ? s.size() : e + 1;
        continue;
      }
      std::size_t e = k;
      while (e < s.size() && !std::isspace(static_cast<unsigned char>(s[e])) &&
             std::string("(){};\"").find(s[e]) == std::string::npos)
        ++e;
      t.push_back(s.substr(k, e - k));
      k = e;
    }
  }
  bool done() const { return i >= t.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorCategory::InputFile, "OpenFOAM file: " + what + " (token " + std::to_string(i) + ")", {where});
  }
  const std::string& next() {
    if (done()) fail("unexpected end");
    return t[i++];
  }
  void expect(const char* s) {
    if (next() != s) fail(std::string("expected '") + s + "'");
  }
  double number() {
    const std::string& s = next();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) fail("expected a number, got '" + s + "'");
    return v;
  }
  // Skips the rest of an entry whose keyword was read: a sub-dictionary or values up to ';'.
  void skip_entry() {
    int depth = 0;
    if (!done() && t[i] == "{") {
      do {
        const std::string& s = next();
        depth += s == "{" ? 1 : s == "}" ? -1 : 0;
      } while (depth > 0);
      return;
    }
    for (;;) {
      const std::string& s = next();
      if (s == "(" || s == "{") ++depth;
      if (s == ")" || s == "}") --depth;
      if (s == ";" && depth == 0) return;
    }
  }
  void skip_header() {
    if (!done() && t[i] == "FoamFile") {
      ++i;
      skip_entry();
    }
  }
  // uniform v | nonuniform List<scalar> N ( v... ) | nonuniform List<scalar> N { v }
  std::vector<double> scalar_list(std::size_t n) {
    const std::string kind = next();
    if (kind == "uniform") return std::vector<double>(n, number());
    if (kind != "nonuniform") fail("expected uniform or nonuniform, got '" + kind + "'");
    if (next() != "List<scalar>") fail("expected List<scalar>");
    const double count = number();
    if (count != double(n))
      fail("list of " + std::to_string(long(count)) + " values where " + std::to_string(n) + " are expected");
    std::vector<double> v;
    if (!done() && t[i] == "{") {
      ++i;
      v.assign(n, number());
      expect("}");
      return v;
    }
    expect("(");
    v.reserve(n);
    for (std::size_t k = 0; k < n; ++k) v.push_back(number());
    expect(")");
    return v;
  }
};

// The last time folder (largest number > 0) of an OpenFOAM case.
fs::path last_time(const fs::path& dir) {
  fs::path best;
  double tb = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_directory()) continue;
    const std::string n = e.path().filename().string();
    char* end = nullptr;
    const double v = std::strtod(n.c_str(), &end);
    if (end == n.c_str() + n.size() && !n.empty() && v > tb) tb = v, best = e.path();
  }
  if (best.empty())
    throw Error(ErrorCategory::InputFile,
                "no time folder after 0: run OpenFOAM on the exported case first "
                "(validation/openfoam/run_cube.sh, docs/openfoam.md)",
                {dir.string()});
  return best;
}

std::string dict_word(const std::string& text, const std::string& key) {
  std::smatch m;
  if (std::regex_search(text, m, std::regex("(^|\\s)" + key + "\\s+([^\\s;]+)\\s*;"))) return m[2];
  return "";
}

// OpenFOAM's own run time: DIR/wall_seconds (written by the script) or the log's last
// ExecutionTime (CPU s); -1 when neither is there.
double openfoam_seconds(const fs::path& dir) {
  if (fs::exists(dir / "wall_seconds")) return std::strtod(read_text(dir / "wall_seconds").c_str(), nullptr);
  if (!fs::exists(dir / "log.thermoFoam")) return -1;
  const std::string log = read_text(dir / "log.thermoFoam");
  double v = -1;
  const std::regex re("ExecutionTime = ([0-9.eE+-]+) s");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator(); ++it)
    v = std::stod((*it)[1]);
  return v;
}

double g_diff(const mesh::TetMesh& m, const std::vector<double>& G, const std::vector<double>& ref) {
  double num = 0, den = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const double V = m.tet_volume(t);
    num += V * (G[t] - ref[t]) * (G[t] - ref[t]);
    den += V * ref[t] * ref[t];
  }
  return std::sqrt(num / std::max(den, 1e-300));
}

}  // namespace

ScalarField parse_scalar_field(const std::string& text, std::size_t cells,
                               const std::map<std::string, std::size_t>& patch_faces, const std::string& where) {
  Tokens tk(text, where);
  tk.skip_header();
  ScalarField f;
  bool internal = false;
  while (!tk.done()) {
    const std::string key = tk.next();
    if (key == "internalField") {
      f.internal = tk.scalar_list(cells);
      tk.expect(";");
      internal = true;
    } else if (key == "boundaryField") {
      tk.expect("{");
      for (std::string name = tk.next(); name != "}"; name = tk.next()) {
        tk.expect("{");
        const auto it = patch_faces.find(name);
        for (std::string k = tk.next(); k != "}"; k = tk.next()) {
          if (k == "value" && it != patch_faces.end()) {
            f.boundary[name] = tk.scalar_list(it->second);
            tk.expect(";");
          } else {
            tk.skip_entry();
          }
        }
      }
    } else {
      tk.skip_entry();
    }
  }
  if (!internal) tk.fail("no internalField");
  return f;
}

std::vector<BoundaryPatch> parse_boundary(const std::string& text, const std::string& where) {
  Tokens tk(text, where);
  tk.skip_header();
  const double n = tk.number();
  tk.expect("(");
  std::vector<BoundaryPatch> out;
  for (std::string name = tk.next(); name != ")"; name = tk.next()) {
    BoundaryPatch p{name, 0, 0};
    tk.expect("{");
    for (std::string k = tk.next(); k != "}"; k = tk.next()) {
      if (k == "nFaces" || k == "startFace") {
        (k == "nFaces" ? p.size : p.start) = std::size_t(tk.number());
        tk.expect(";");
      } else {
        tk.skip_entry();
      }
    }
    out.push_back(p);
  }
  if (double(out.size()) != n) tk.fail("patch count disagrees with the list size");
  return out;
}

Comparison compare(const Case& c, const fs::path& dir, const CompareSettings& s) {
  const mesh::MeshFile file = mesh::read_mesh_file(dir / "vst" / "mesh.h5");
  const mesh::TetMesh& m = file.mesh;
  const PatchGroups groups = patch_groups(c, file);
  std::vector<int> face_group(m.boundary_faces.size());
  for (std::size_t b = 0; b < face_group.size(); ++b)
    face_group[b] = groups.of_vst_patch[std::size_t(m.boundary_face_patch[b])];
  const PolyMesh pm = make_poly_mesh(m, face_group, groups.names);
  const fs::path bfile = dir / "constant" / "polyMesh" / "boundary";
  const auto bnd = parse_boundary(read_text(bfile), bfile.string());
  bool same = bnd.size() == pm.patches.size();
  for (std::size_t i = 0; same && i < bnd.size(); ++i)
    same = bnd[i].name == pm.patches[i].name && bnd[i].start == pm.patches[i].start && bnd[i].size == pm.patches[i].size;
  if (!same)
    throw Error(ErrorCategory::InputFile, "the OpenFOAM mesh is not this case's export (patches differ)", {bfile.string()});

  Comparison cmp;
  cmp.cells = m.num_tets();
  int region = -1;
  for (std::size_t i = 0; i < c.surfaces.size(); ++i)
    if (s.region.empty() ? i == 0 : c.surfaces[i].name == s.region) region = int(i);
  if (region < 0)
    throw Error(ErrorCategory::CaseFile,
                s.region.empty() ? "the case has no [[surface]] region to sample"
                                 : "the case has no [[surface]] named '" + s.region + "'",
                {c.file.string()});
  cmp.region = c.surfaces[std::size_t(region)].name;

  const std::string rp = read_text(dir / "constant" / "radiationProperties");
  const std::string model = dict_word(rp, "radiationModel");
  const int n_phi = std::atoi(dict_word(rp, "nPhi").c_str()), n_theta = std::atoi(dict_word(rp, "nTheta").c_str());
  const fs::path tdir = last_time(dir);
  cmp.time_folder = tdir.filename().string();
  std::map<std::string, std::size_t> sizes;
  for (const auto& p : pm.patches) sizes[p.name] = p.size;
  auto field = [&](const fs::path& p) { return parse_scalar_field(read_text(p), cmp.cells, sizes, p.string()); };
  const ScalarField T0 = field(dir / "0" / "T"), T1 = field(tdir / "T"), G = field(tdir / "G");
  for (std::size_t t = 0; t < cmp.cells; ++t) cmp.max_dT = std::max(cmp.max_dT, std::abs(T1.internal[t] - T0.internal[t]));
  const bool fvdom = model == "fvDOM";
  const ScalarField q = field(tdir / (fvdom ? "qin" : "qr"));

  const solver::FrameProblem fp(c, file, 0);
  const auto& pb = fp.problem;
  // OpenFOAM's mean incident flux over the region's faces.
  double EA = 0, A = 0;
  for (const auto& p : pm.patches) {
    const auto it = q.boundary.find(p.name);
    if (it == q.boundary.end())
      throw Error(ErrorCategory::InputFile, "no value on patch " + p.name, {(tdir / "qin").string()});
    for (std::size_t k = 0; k < p.size; ++k) {
      const auto b = std::size_t(pm.boundary_face[p.start + k - pm.num_internal()]);
      const auto vp = std::size_t(m.boundary_face_patch[b]);
      if (m.patches[vp].region != region) continue;
      const double a = m.boundary_face_area(b), eps = 1 - pb.reflectance[vp];
      // P1's qr is the net flux into the wall, eps E - eps sigma T_w^4: E = (qr + M_e) / eps.
      const double E = fvdom ? it->second[k] : (it->second[k] + pb.exitance[vp]) / eps;
      EA += E * a;
      A += a;
    }
  }
  const double Eb = kSigma * std::pow(c.medium.temperature, 4);
  auto row = [&](std::string code, std::string setting, double E, double sec) {
    CompareRow r{std::move(code), std::move(setting), "", E, E / Eb, std::nan(""), std::nan(""), sec};
    if (!std::isnan(s.exact)) r.error = (r.normalised - s.exact) / s.exact;
    return r;
  };
  char buf[160];
  cmp.rays = fvdom ? 4 * n_phi * n_theta : 0;
  std::snprintf(buf, sizeof buf, fvdom ? "fvDOM nPhi %d nTheta %d (%d rays), upwind" : "P1", n_phi, n_theta, cmp.rays);
  cmp.rows.push_back(row("OpenFOAM v1912", buf, EA / A, openfoam_seconds(dir)));
  cmp.rows.back().note = "time " + cmp.time_folder;

  auto vst_row = [&](const std::string& code, const std::string& setting, const transport::TransportResult& r, double sec) {
    CompareRow x = row(code, setting, region_mean(c, file, r.frame.patch_irradiance, cmp.region), sec);
    x.g_diff = g_diff(m, r.frame.tet_fluence, G.internal);
    std::snprintf(buf, sizeof buf, "%d iterations, balance %.1e", r.iterations, r.balance.rel_error);
    x.note = buf;
    return x;
  };
  auto seconds_since = [](auto t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  dom::DomSettings ds = dom::dom_settings(c.solver);
  if (fvdom) {
    // fvDOM's rays are FVM<nTheta>x<4 nPhi> exactly: nTheta polar bands over 0..pi times 4 nPhi
    // azimuths, each ray its cell's solid angle (OpenFOAM fvDOM.C); FVM needs an even band count.
    const int a = n_theta % 2 == 0 ? n_theta : n_theta + 1;
    ds.quadrature = QuadratureSpec{QuadratureSpec::Family::PolarAzimuthal, 0, a, 4 * n_phi};
    if (a != n_theta) cmp.notes.push_back("nTheta odd: VST uses the nearest even polar count, " + to_string(ds.quadrature));
  }
  for (auto scheme : {dom::Scheme::Step, dom::Scheme::Exponential}) {
    ds.scheme = scheme;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = dom::solve_dom(pb, ds);
    cmp.rows.push_back(vst_row("VST DOM", to_string(ds.quadrature) + ", " + to_string(scheme), r, seconds_since(t0)));
  }
  if (fp.medium.scatters()) {
    // fvDOM v1912 drops scattering: the same DOM with sigma_s = 0 (kappa and emission kept) is
    // the problem it actually solved.
    std::vector<double> kappa(cmp.cells), zero(cmp.cells, 0.0), emission(cmp.cells);
    for (std::size_t t = 0; t < cmp.cells; ++t) {
      kappa[t] = fp.medium.kappa(std::int32_t(t), 0);
      emission[t] = fp.medium.emission(std::int32_t(t), 0);
    }
    const direct::MediumOptics absorbing(1, kappa, zero, {fp.medium.phase(0)}, emission);
    transport::TransportProblem p2 = pb;
    p2.medium = &absorbing;
    ds.scheme = dom::Scheme::Step;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = dom::solve_dom(p2, ds);
    cmp.rows.push_back(
        vst_row("VST DOM", to_string(ds.quadrature) + ", step, scattering left out (as fvDOM)", r, seconds_since(t0)));
  }
  if (s.zone) {
    const auto zs = zone::zone_settings(c.solver);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = zone::solve_zone(pb, zs);
    std::snprintf(buf, sizeof buf, "zone_size %g, rays_per_zone %d", zs.zone_size, zs.rays_per_zone);
    cmp.rows.push_back(vst_row("VST zone", buf, r, seconds_since(t0)));
  }
  if (fp.medium.scatters() && fvdom)
    cmp.notes.push_back("the gas scatters: fvDOM v1912 ignores the scatter model, VST includes it");
  return cmp;
}

std::string format_table(const Comparison& cmp) {
  std::string s =
      "| code | setting | E (W/m²) | E/σT⁴ | error vs exact | G diff vs OpenFOAM | time (s) | note |\n"
      "|---|---|---|---|---|---|---|---|\n";
  char buf[512];
  for (const auto& r : cmp.rows) {
    const std::string err =
        std::isnan(r.error) ? "-" : (std::snprintf(buf, sizeof buf, "%+.2f %%", 100 * r.error), std::string(buf));
    const std::string gd =
        std::isnan(r.g_diff) ? "-" : (std::snprintf(buf, sizeof buf, "%.2f %%", 100 * r.g_diff), std::string(buf));
    const std::string sec = r.seconds < 0 ? "-" : (std::snprintf(buf, sizeof buf, "%.2f", r.seconds), std::string(buf));
    std::snprintf(buf, sizeof buf, "| %s | %s | %.6g | %.5f | %s | %s | %s | %s |\n", r.code.c_str(), r.setting.c_str(),
                  r.flux, r.normalised, err.c_str(), gd.c_str(), sec.c_str(), r.note.c_str());
    s += buf;
  }
  return s;
}

}  // namespace vst::validation::openfoam
