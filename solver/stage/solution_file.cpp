#include "solver/stage/solution_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/io/hdf5_util.h"

namespace vst::solver {

namespace fs = std::filesystem;

namespace {

constexpr const char* kH5Name = "solution.h5";
constexpr const char* kXdmfName = "solution.xdmf";
constexpr const char* kFormat = "vst-solution";
constexpr int kFormatVersion = 1;
// Per-tet fields: float32 (solution_file.h says why); per-patch fields and everything else f64.
constexpr auto kTetStorage = mesh::h5::RealStorage::Float32;

std::string frame_group(std::size_t f) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%04zu", f);
  return name;
}

// Band names become dataset names in /frame/view: keep them to [A-Za-z0-9_-].
std::string safe_name(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "band" : out;
}

void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
}

// ParaView view datasets of one frame: per band G (M), q (M x 3), isotropic source (M), and per
// boundary face E and L_indirect (F), expanded from patches.
void write_view(mesh::h5::Writer& w, const std::string& g, const Solution& sol, const FrameSolution& f,
                const mesh::TetMesh& mesh, const std::vector<std::string>& names) {
  constexpr auto f32 = mesh::h5::RealStorage::Float32;
  w.create_group(g + "/view");
  const std::size_t M = sol.num_tets(), F = mesh.boundary_faces.size(), nb = std::size_t(sol.num_bands());
  const std::size_t K = std::size_t(sol.sh_coefficients());
  std::vector<double> a, q;
  for (std::size_t b = 0; b < nb; ++b) {
    const std::string n = safe_name(names[b]);
    a.assign(M, 0);
    for (std::size_t t = 0; t < M; ++t) a[t] = f.tet_fluence[t * nb + b];
    w.write_reals(g + "/view/G_" + n, {M}, a.data(), f32);
    // j averaged over directions: c_0 Y_00 = c_0 / sqrt(4 pi).
    for (std::size_t t = 0; t < M; ++t) a[t] = f.tet_source[(t * nb + b) * K] / std::sqrt(4.0 * std::numbers::pi);
    w.write_reals(g + "/view/source_" + n, {M}, a.data(), f32);
    q.assign(M * 3, 0);
    for (std::size_t t = 0; t < M; ++t)
      for (std::size_t k = 0; k < 3; ++k) q[t * 3 + k] = f.tet_flux[(t * nb + b) * 3 + k];
    w.write_reals(g + "/view/q_" + n, {M, 3}, q.data(), f32);
    a.assign(F, 0);
    for (std::size_t i = 0; i < F; ++i) a[i] = f.patch_irradiance[std::size_t(mesh.boundary_face_patch[i]) * nb + b];
    w.write_reals(g + "/view/E_" + n, {F}, a.data(), f32);
    for (std::size_t i = 0; i < F; ++i) a[i] = f.patch_radiance[std::size_t(mesh.boundary_face_patch[i]) * nb + b];
    w.write_reals(g + "/view/L_indirect_" + n, {F}, a.data(), f32);
  }
}

// Frame `from` of the stored file into group `g` of `w`, as stored; it must be of `time`.
void copy_frame(mesh::h5::Writer& w, const std::string& g, const mesh::h5::Reader& src, std::size_t from, double time) {
  const std::string name = frame_group(from);
  require(src.has_link(name) && src.read_real_attribute(name, "time") == time,
          "solution file: a stored frame to copy is not of the time it stands for");
  if (H5Ocopy(src.file.get(), name.c_str(), w.file.get(), g.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    w.fail("cannot copy " + name + " of " + src.path + " into '" + g + "'");
}

void write_h5(const std::string& tmp, const std::string& display, const SolutionFile& s, const mesh::MeshFile& m,
              int compression, const StoredFrames* stored) {
  const Solution& sol = s.solution;
  std::optional<mesh::h5::Reader> src;
  if (stored) {
    require(stored->index.size() == sol.frames.size(), "solution file: one stored index per frame");
    if (std::any_of(stored->index.begin(), stored->index.end(), [](std::ptrdiff_t i) { return i >= 0; }))
      src.emplace(stored->file.string());
  }
  mesh::h5::Writer w(tmp, display, compression);
  w.write_string_attribute("/", "format", kFormat);
  w.write_integer_attribute("/", "format_version", kFormatVersion);
  w.write_string_attribute("/", "method", sol.method());
  w.write_integer_attribute("/", "sh_order", sol.sh_order());
  w.write_integer_attribute("/", "num_patches", std::int64_t(sol.num_patches()));
  w.write_integer_attribute("/", "num_tets", std::int64_t(sol.num_tets()));
  w.write_string_attribute("/", "mesh_fingerprint", s.mesh_fingerprint);
  bool converged = true;
  for (const FrameReport& r : s.reports) converged = converged && r.converged;
  w.write_integer_attribute("/", "converged", converged ? 1 : 0);
  w.create_group("/bands");
  w.write_strings("/bands/names", s.band_names);
  std::vector<double> times;
  for (const auto& f : sol.frames) times.push_back(f.time);
  w.write_reals("/times", {times.size()}, times.data());
  const std::size_t P = sol.num_patches(), M = sol.num_tets(), nb = std::size_t(sol.num_bands());
  const std::size_t K = std::size_t(sol.sh_coefficients());
  for (std::size_t fi = 0; fi < sol.frames.size(); ++fi) {
    const FrameSolution& f = sol.frames[fi];
    const std::string g = frame_group(fi);
    if (src && stored->index[fi] >= 0) {
      copy_frame(w, g, *src, std::size_t(stored->index[fi]), f.time);
      continue;
    }
    w.create_group(g, true);
    w.write_real_attribute(g, "time", f.time);
    w.write_reals(g + "/patch_radiance", {P, nb}, f.patch_radiance.data());
    w.write_reals(g + "/patch_irradiance", {P, nb}, f.patch_irradiance.data());
    w.write_reals(g + "/tet_source", {M, nb, K}, f.tet_source.data(), kTetStorage);
    w.write_reals(g + "/tet_fluence", {M, nb}, f.tet_fluence.data(), kTetStorage);
    w.write_reals(g + "/tet_flux", {M, nb, 3}, f.tet_flux.data(), kTetStorage);
    write_view(w, g, sol, f, m.mesh, s.band_names);
    if (fi < s.reports.size()) {
      const FrameReport& r = s.reports[fi];
      if (!r.medium_hash.empty()) w.write_string_attribute(g, "medium_hash", r.medium_hash);
      w.write_integer_attribute(g, "iterations", r.iterations);
      w.write_real_attribute(g, "residual", r.residual);
      w.write_integer_attribute(g, "converged", r.converged ? 1 : 0);
      w.write_real_attribute(g, "energy_rel_error", r.energy_rel_error);
      w.write_real_attribute(g, "balance_limit", r.balance_limit);
      w.write_real_attribute(g, "direct_rel_error", r.direct_rel_error);
      w.write_real_attribute(g, "seconds_direct", r.seconds_direct);
      w.write_real_attribute(g, "seconds_solve", r.seconds_solve);
      for (const auto& [name, value] : r.metrics) w.write_real_attribute(g, "metric:" + name, value);
      w.create_group(g + "/balance");
      for (const auto& [name, v] : {std::pair{"source", &r.source}, std::pair{"absorbed_walls", &r.absorbed_walls},
                                    std::pair{"absorbed_gas", &r.absorbed_gas}, std::pair{"escaped", &r.escaped}})
        if (v->size() == nb) w.write_reals(g + "/balance/" + name, {nb}, v->data());
      if (!r.left_out.empty()) w.write_strings(g + "/left_out", r.left_out);
      if (!r.unconverged.empty()) w.write_strings(g + "/unconverged", r.unconverged);
    }
  }
  w.create_group("/provenance", true);
  for (const auto& [key, value] : s.provenance) w.write_string_attribute("/provenance", key, value);
  w.close();
}

// The view datasets are float32 (the table in solution_file.h).
std::string data_item(const std::string& file, const std::string& dataset, const std::string& dims) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" + file + ":" +
      dataset + "</DataItem>";
}

std::string xdmf_text(const SolutionFile& s, const mesh::MeshFile& m) {
  const Solution& sol = s.solution;
  const std::size_t N = m.mesh.points.size(), M = m.mesh.tets.size(), F = m.mesh.boundary_faces.size();
  std::ostringstream x;
  auto attribute = [&](const std::string& in, const std::string& name, const std::string& item, bool vector) {
    x << in << "<Attribute Name=\"" << name << "\" AttributeType=\"" << (vector ? "Vector" : "Scalar")
      << "\" Center=\"Cell\">\n"
      << in << "  " << item << "\n"
      << in << "</Attribute>\n";
  };
  auto geometry = [&](const std::string& in, const char* topo, const char* cells, std::size_t count, int nodes) {
    x << in << "<Topology TopologyType=\"" << topo << "\" NumberOfElements=\"" << count << "\">\n"
      << in << "  <DataItem Dimensions=\"" << count << " " << nodes
      << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">mesh.h5:" << cells << "</DataItem>\n"
      << in << "</Topology>\n"
      << in << "<Geometry GeometryType=\"XYZ\">\n"
      << in << "  <DataItem Dimensions=\"" << N
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">mesh.h5:/points</DataItem>\n"
      << in << "</Geometry>\n";
  };
  // Same structure as mesh.xdmf (mesh_file_layout.cpp): ParaView shows the boundary only when
  // it is nested in each frame of the temporal collection.
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
    << "    <Grid Name=\"solution\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t f = 0; f < sol.frames.size(); ++f) {
    const std::string g = frame_group(f);
    char time[40];
    std::snprintf(time, sizeof time, "%.17g", sol.frames[f].time);
    x << "      <Grid Name=\"frame_" << f << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "        <Time Value=\"" << time << "\"/>\n"
      << "        <Grid Name=\"tets\" GridType=\"Uniform\">\n";
    geometry("          ", "Tetrahedron", "/tets", M, 4);
    for (const std::string& b : s.band_names) {
      const std::string n = safe_name(b);
      attribute("          ", "G_" + n, data_item(kH5Name, g + "/view/G_" + n, std::to_string(M)), false);
      attribute("          ", "q_" + n, data_item(kH5Name, g + "/view/q_" + n, std::to_string(M) + " 3"), true);
      attribute("          ", "source_" + n, data_item(kH5Name, g + "/view/source_" + n, std::to_string(M)), false);
    }
    x << "        </Grid>\n        <Grid Name=\"boundary\" GridType=\"Uniform\">\n";
    geometry("          ", "Triangle", "/boundary/faces", F, 3);
    for (const std::string& b : s.band_names) {
      const std::string n = safe_name(b);
      attribute("          ", "E_" + n, data_item(kH5Name, g + "/view/E_" + n, std::to_string(F)), false);
      attribute("          ", "L_indirect_" + n, data_item(kH5Name, g + "/view/L_indirect_" + n, std::to_string(F)), false);
    }
    x << "        </Grid>\n      </Grid>\n";
  }
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x.str();
}

// The report fields beyond the convergence figures: absent in files of earlier builds.
void read_report_rest(const mesh::h5::Reader& r, const std::string& g, std::size_t nb, FrameReport& rep) {
  if (r.has_attribute(g, "medium_hash")) rep.medium_hash = r.read_string_attribute(g, "medium_hash");
  for (const auto& [name, v] : {std::pair{"direct_rel_error", &rep.direct_rel_error},
                                std::pair{"seconds_direct", &rep.seconds_direct}, std::pair{"seconds_solve", &rep.seconds_solve}})
    if (r.has_attribute(g, name)) *v = r.read_real_attribute(g, name);
  // In name order (HDF5's attribute index), not the solver's: metrics are looked up by name.
  for (const std::string& a : r.attribute_names(g))
    if (a.starts_with("metric:")) rep.metrics.emplace_back(a.substr(7), r.read_real_attribute(g, a));
  for (const auto& [name, v] : {std::pair{"source", &rep.source}, std::pair{"absorbed_walls", &rep.absorbed_walls},
                                std::pair{"absorbed_gas", &rep.absorbed_gas}, std::pair{"escaped", &rep.escaped}})
    if (r.has_link(g + "/balance/" + name)) *v = r.read_reals(g + "/balance/" + name, {static_cast<long long>(nb)});
  if (r.has_link(g + "/left_out")) rep.left_out = r.read_strings(g + "/left_out");
  if (r.has_link(g + "/unconverged")) rep.unconverged = r.read_strings(g + "/unconverged");
}

}  // namespace

std::string mesh_fingerprint(const mesh::TetMesh& m) {
  std::uint64_t h = 1469598103934665603ull;
  fnv(h, m.points.data(), m.points.size() * sizeof(glm::dvec3));
  fnv(h, m.tets.data(), m.tets.size() * sizeof(m.tets[0]));
  fnv(h, m.boundary_face_patch.data(), m.boundary_face_patch.size() * sizeof(std::int32_t));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%zu points, %zu tets, %zu patches, fnv1a %016llx", m.points.size(), m.tets.size(),
                m.patches.size(), static_cast<unsigned long long>(h));
  return buf;
}

void round_to_stored_precision(FrameSolution& f) {
  static_assert(kTetStorage == mesh::h5::RealStorage::Float32, "round what is stored as float32");
  for (std::vector<double>* v : {&f.tet_source, &f.tet_fluence, &f.tet_flux})
    for (double& x : *v) x = mesh::h5::float32_rounded(x);
}

void round_to_stored_precision(Solution& s) {
  for (FrameSolution& f : s.frames) round_to_stored_precision(f);
}

void write_solution_file(const fs::path& folder, const SolutionFile& s, const mesh::MeshFile& m, int compression,
                         const StoredFrames* stored) {
  s.solution.validate();
  require(s.band_names.size() == std::size_t(s.solution.num_bands()), "solution file: one name per band");
  require(s.solution.num_tets() == m.mesh.num_tets() && s.solution.num_patches() == m.mesh.patches.size(),
          "solution file: solution of another mesh");
  create_folder(folder);
  const fs::path h5_path = folder / kH5Name, xdmf_path = folder / kXdmfName;
  const std::string xdmf = xdmf_text(s, m);
  bool xdmf_placed = false;
  try {
    write_atomically(h5_path, [&](const fs::path& tmp) {
      write_h5(tmp.string(), h5_path.string(), s, m, compression, stored);
      write_text_atomically(xdmf_path, xdmf);
      xdmf_placed = true;
    });
  } catch (...) {
    std::error_code ec;
    if (xdmf_placed) fs::remove(xdmf_path, ec);  // it would describe data that is not there
    throw;
  }
}

SolutionFile read_solution_file(const fs::path& h5_path) {
  try {
    mesh::h5::Reader r(h5_path.string());
    if (!r.has_attribute("/", "format") || r.read_string_attribute("/", "format") != kFormat)
      r.fail("not a VST solution file (format attribute is not 'vst-solution')");
    if (r.read_integer_attribute("/", "format_version") != kFormatVersion)
      r.fail("unsupported solution format_version (this VST reads version 1)");
    SolutionFile s;
    s.band_names = r.read_strings("/bands/names");
    const long long nb = static_cast<long long>(s.band_names.size());
    const std::int64_t order = r.read_integer_attribute("/", "sh_order");
    const std::int64_t P = r.read_integer_attribute("/", "num_patches"), M = r.read_integer_attribute("/", "num_tets");
    if (nb < 1 || order < 0 || order > 16 || P < 0 || M < 0) r.fail("bands, sh_order or sizes out of range");
    const std::vector<double> times = r.read_reals("/times", {-1});
    const long long K = (order + 1) * (order + 1);
    s.solution =
        Solution(int(nb), std::size_t(P), std::size_t(M), int(order), times, r.read_string_attribute("/", "method"));
    s.mesh_fingerprint = r.read_string_attribute("/", "mesh_fingerprint");
    for (std::size_t f = 0; f < times.size(); ++f) {
      const std::string g = frame_group(f);
      FrameSolution& fr = s.solution.frames[f];
      fr.patch_radiance = r.read_reals(g + "/patch_radiance", {P, nb});
      fr.patch_irradiance = r.read_reals(g + "/patch_irradiance", {P, nb});
      fr.tet_source = r.read_reals(g + "/tet_source", {M, nb, K});
      fr.tet_fluence = r.read_reals(g + "/tet_fluence", {M, nb});
      fr.tet_flux = r.read_reals(g + "/tet_flux", {M, nb, 3});
      FrameReport rep;
      if (r.has_attribute(g, "iterations")) rep.iterations = int(r.read_integer_attribute(g, "iterations"));
      if (r.has_attribute(g, "residual")) rep.residual = r.read_real_attribute(g, "residual");
      if (r.has_attribute(g, "converged")) rep.converged = r.read_integer_attribute(g, "converged") != 0;
      if (r.has_attribute(g, "energy_rel_error")) rep.energy_rel_error = r.read_real_attribute(g, "energy_rel_error");
      if (r.has_attribute(g, "balance_limit")) rep.balance_limit = r.read_real_attribute(g, "balance_limit");
      read_report_rest(r, g, std::size_t(nb), rep);
      s.reports.push_back(std::move(rep));
    }
    try {
      s.solution.validate();
    } catch (const Error& e) { r.fail(e.message()); }
    if (r.has_link("/provenance"))
      for (const std::string& a : r.attribute_names("/provenance"))
        s.provenance[a] = r.read_string_attribute("/provenance", a);
    return s;
  } catch (const std::bad_alloc&) {
    throw Error(ErrorCategory::InputFile, "solution file is too large to read into memory", {h5_path.string()});
  }
}

}  // namespace vst::solver
