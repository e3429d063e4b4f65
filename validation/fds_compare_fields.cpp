#include "validation/fds_compare_fields.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/fds/slice_file.h"
#include "mesh/fds/smoke3d_file.h"
#include "solver/optics/thermal.h"

namespace vst::validation::fds_compare {

namespace fds = mesh::fds;

namespace {

std::string upper_trim(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && s[b] == ' ') ++b;
  s = s.substr(b);
  for (char& ch : s) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

const fds::SliceEntry& find_slice(const fds::SmvCase& smv, const std::string& label) {
  for (const fds::SliceEntry& e : smv.slices)
    if (e.cell_centred && e.is_3d() && upper_trim(e.label) == label) return e;
  throw Error(ErrorCategory::InputFile,
              "the run has no 3D cell-centred slice of " + label + " (&SLCF XB=<the mesh>, QUANTITY='" + label +
                  "', CELL_CENTERED=.TRUE.): `vst compare` needs it",
              {smv.path});
}

const fds::BoundaryEntry& find_boundary(const fds::SmvCase& smv, const std::string& label) {
  for (const fds::BoundaryEntry& e : smv.boundaries)
    if (!e.cell_centred && upper_trim(e.label) == label) return e;
  throw Error(ErrorCategory::InputFile,
              "the run has no boundary file of " + label + " (&BNDF QUANTITY='" + label + "'): `vst compare` needs it",
              {smv.path});
}

// Cell-centred 3D slice -> [frame][cell] without the ghost layer (README "Slice file": array
// index 0 is the ghost cell, index i is FDS cell i), scaled and offset.
std::vector<std::vector<double>> slice_cells(const fds::SliceFile& s, const fds::Mesh& m, double scale, double offset) {
  if (s.ijk != std::array<int, 6>{0, m.ibar, 0, m.jbar, 0, m.kbar})
    throw Error(ErrorCategory::InputFile, "the 3D slice does not cover the whole mesh (ijk must be 0 IBAR 0 JBAR 0 KBAR)",
                {s.path});
  std::vector<std::vector<double>> out(s.frames.size());
  for (std::size_t f = 0; f < s.frames.size(); ++f) {
    out[f].resize(std::size_t(m.ibar) * std::size_t(m.jbar) * std::size_t(m.kbar));
    std::size_t n = 0;
    for (int k = 1; k <= m.kbar; ++k)
      for (int j = 1; j <= m.jbar; ++j)
        for (int i = 1; i <= m.ibar; ++i) out[f][n++] = double(s.at(f, i, j, k)) * scale + offset;
  }
  return out;
}

// Frame of `times` nearest to t; Error if none within 0.05 s (FDS writes the first step at or
// after each due time, and all outputs here share DT = 10 s).
std::size_t nearest_frame(const std::vector<double>& times, double t, const std::string& file) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < times.size(); ++i)
    if (std::abs(times[i] - t) < std::abs(times[best] - t)) best = i;
  if (times.empty() || std::abs(times[best] - t) > 0.05)
    throw Error(ErrorCategory::InputFile, "no frame within 0.05 s of the slice time " + std::to_string(t) + " s", {file});
  return best;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(std::remove(item.begin(), item.end(), '"'), item.end());
    item.erase(std::remove(item.begin(), item.end(), '\r'), item.end());
    out.push_back(upper_trim(item));
  }
  return out;
}

// FDS's csv outputs (_devc, _hrr, _steps): a units row, a names row, data rows (README "CSV").
// Column `time_column` gives the times; every other numeric column becomes a series in SI units.
std::vector<DevcSeries> read_csv_series(const std::string& path, const std::string& time_column) {
  std::ifstream in(path);
  if (!in) return {};
  std::string units_line, names_line, line;
  std::getline(in, units_line);
  std::getline(in, names_line);
  const auto units = split_csv(units_line), names = split_csv(names_line);
  if (names.size() != units.size() || names.size() < 2)
    throw Error(ErrorCategory::InputFile, "the csv header rows disagree", {path});
  std::size_t tc = names.size();
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == time_column) tc = c;
  if (tc == names.size()) throw Error(ErrorCategory::InputFile, "the csv has no column " + time_column, {path});
  std::vector<DevcSeries> out(names.size());
  for (std::size_t c = 0; c < names.size(); ++c) out[c].id = names[c];
  while (std::getline(in, line)) {
    const auto v = split_csv(line);
    if (v.size() != names.size()) continue;
    char* end = nullptr;
    const double t = std::strtod(v[tc].c_str(), &end);
    if (end == v[tc].c_str() || !std::isfinite(t)) continue;
    for (std::size_t c = 0; c < v.size(); ++c) {
      double x = std::strtod(v[c].c_str(), &end);
      if (c == tc || end == v[c].c_str() || *end != '\0' || !std::isfinite(x)) continue;
      if (units[c] == "KW/M2" || units[c] == "KW") x *= 1e3;
      if (units[c] == "C") x += kCelsiusToKelvin;
      out[c].t.push_back(t);
      out[c].value.push_back(x);
    }
  }
  std::erase_if(out, [](const DevcSeries& d) { return d.t.empty(); });
  return out;
}

// The radiation settings FDS printed in CHID.out.
void read_log(const std::string& smv_path, FdsRadiation& f) {
  std::string path = smv_path;
  if (path.size() > 4) path = path.substr(0, path.size() - 4) + ".out";
  std::ifstream in(path);
  std::string line;
  auto value_after = [&](const std::string& key) -> double {
    const auto at = line.find(key);
    if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
    std::string rest = line.substr(at + key.size());
    const auto colon = rest.find(':');
    if (colon != std::string::npos) rest = rest.substr(colon + 1);
    return std::strtod(rest.c_str(), nullptr);
  };
  while (std::getline(in, line)) {
    double v;
    if (std::isfinite(v = value_after("Prescribed Radiative Fraction"))) f.radiative_fraction = v;
    if (std::isfinite(v = value_after("Number of control angles"))) f.angles = int(v);
    if (std::isfinite(v = value_after("Time step increment"))) f.time_step_increment = int(v);
    if (std::isfinite(v = value_after("Angle increment"))) f.angle_increment = int(v);
  }
}

double cell_volume(const FdsRadiation& f, int i, int j, int k) {
  return (f.x[std::size_t(i) + 1] - f.x[std::size_t(i)]) * (f.y[std::size_t(j) + 1] - f.y[std::size_t(j)]) *
      (f.z[std::size_t(k) + 1] - f.z[std::size_t(k)]);
}

void read_hrrpuv(const fds::SmvCase& smv, FdsRadiation& f) {
  const fds::Smoke3dEntry* e = nullptr;
  for (const fds::Smoke3dEntry& s : smv.smoke3d)
    if (upper_trim(s.label) == "HRRPUV" && s.mesh == 1) e = &s;
  if (!e) return;
  const fds::Smoke3dFile s3 = fds::read_smoke3d_file(e->file);
  if (s3.nodes != std::array<int, 3>{f.nx() + 1, f.ny() + 1, f.nz() + 1}) return;
  const DevcSeries* hrr = find_series(f.hrr, "HRR");
  for (double t : f.times) {
    const auto& b = s3.frames[nearest_frame(s3.times, t, s3.path)];
    std::vector<double> q(f.num_cells(), 0.0);
    double QV = 0;
    for (int k = 0; k < f.nz(); ++k)
      for (int j = 0; j < f.ny(); ++j)
        for (int i = 0; i < f.nx(); ++i) {
          const std::size_t c = f.index(i, j, k);
          if (f.solid[c]) continue;
          double sum = 0;
          for (int n = 0; n < 8; ++n) {
            const std::size_t node = std::size_t(i + (n & 1)) +
                std::size_t(f.nx() + 1) *
                    (std::size_t(j + ((n >> 1) & 1)) + std::size_t(f.ny() + 1) * std::size_t(k + ((n >> 2) & 1)));
            if (b[node] > 0) sum += (b[node] + 0.5) / 254.0 * 1200e3;
          }
          q[c] = sum / 8;
          QV += q[c] * cell_volume(f, i, j, k);
        }
    const double Q = hrr ? hrr->at(t) : QV;
    if (QV > 0 && Q > 0)
      for (double& v : q) v *= Q / QV;
    f.hrrpuv.push_back(std::move(q));
  }
}

}  // namespace

std::vector<double> flame_correction(const FdsRadiation& f, std::size_t frame, double& C, std::size_t& flame_cells) {
  C = 1;
  flame_cells = 0;
  if (f.hrrpuv.size() <= frame || !std::isfinite(f.radiative_fraction)) return {};
  const double chi = f.radiative_fraction;
  double num = 0, den = 0;
  std::vector<double> m(f.num_cells(), 1.0);
  for (int k = 0; k < f.nz(); ++k)
    for (int j = 0; j < f.ny(); ++j)
      for (int i = 0; i < f.nx(); ++i) {
        const std::size_t c = f.index(i, j, k);
        if (f.solid[c] || !(chi * f.hrrpuv[frame][c] > kQrClip)) continue;
        const double V = cell_volume(f, i, j, k), T = f.temperature[frame][c], K = f.kappa[frame][c];
        num += (chi * f.hrrpuv[frame][c] + K * f.G[frame][c]) * V;
        den += 4 * K * optics::kStefanBoltzmann * T * T * T * T * V;
        m[c] = -1;  // marked; C below
        ++flame_cells;
      }
  if (den > 0) C = num / den;
  for (double& v : m)
    if (v < 0) v = C;
  return m;
}

double DevcSeries::at(double time) const {
  if (t.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::size_t best = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::abs(t[i] - time) < std::abs(t[best] - time)) best = i;
  return value[best];
}

std::array<int, 3> FdsRadiation::cell_of(const glm::dvec3& p) const {
  auto find = [](const std::vector<double>& nodes, double v) {
    const auto it = std::upper_bound(nodes.begin(), nodes.end(), v);
    const int i = int(it - nodes.begin()) - 1;
    return std::clamp(i, 0, int(nodes.size()) - 2);
  };
  return {find(x, p.x), find(y, p.y), find(z, p.z)};
}

const DevcSeries* FdsRadiation::find_devc(const std::string& id) const { return find_series(devc, id); }

const DevcSeries* find_series(const std::vector<DevcSeries>& v, const std::string& id) {
  for (const DevcSeries& d : v)
    if (d.id == id) return &d;
  return nullptr;
}

FdsRadiation load_fds_radiation(const fds::SmvCase& smv) {
  if (smv.meshes.size() != 1)
    throw Error(
        ErrorCategory::NotImplemented,
        "`vst compare` reads single-mesh FDS runs only; this one has " + std::to_string(smv.meshes.size()) + " meshes",
        {smv.path});
  const fds::Mesh& m = smv.meshes.front();
  FdsRadiation f;
  f.smv_path = smv.path;
  f.x = m.x;
  f.y = m.y;
  f.z = m.z;
  const fds::SliceFile T = fds::read_slice_file(find_slice(smv, "TEMPERATURE").file);
  const fds::SliceFile K = fds::read_slice_file(find_slice(smv, "ABSORPTION COEFFICIENT").file);
  const fds::SliceFile G = fds::read_slice_file(find_slice(smv, "INTEGRATED INTENSITY").file);
  if (T.times.size() != K.times.size() || T.times.size() != G.times.size())
    throw Error(ErrorCategory::InputFile,
                "the TEMPERATURE, ABSORPTION COEFFICIENT and INTEGRATED INTENSITY slices have "
                "different frame counts",
                {smv.path});
  for (std::size_t i = 0; i < T.times.size(); ++i)
    if (std::abs(T.times[i] - K.times[i]) > 1e-3 || std::abs(T.times[i] - G.times[i]) > 1e-3)
      throw Error(ErrorCategory::InputFile, "the radiation slices disagree on frame times", {smv.path});
  f.times = T.times;
  f.temperature = slice_cells(T, m, 1.0, kCelsiusToKelvin);
  f.kappa = slice_cells(K, m, 1.0, 0.0);
  f.G = slice_cells(G, m, 1e3, 0.0);  // kW/m^2 -> W/m^2
  f.solid.assign(f.num_cells(), 0);
  for (const fds::Obstruction& o : m.obstructions)
    for (int k = o.ijk[4]; k < o.ijk[5]; ++k)
      for (int j = o.ijk[2]; j < o.ijk[3]; ++j)
        for (int i = o.ijk[0]; i < o.ijk[1]; ++i) f.solid[f.index(i, j, k)] = 1;
  f.wall_temperature = fds::read_boundary_file(find_boundary(smv, "WALL TEMPERATURE").file);
  f.incident_flux = fds::read_boundary_file(find_boundary(smv, "INCIDENT HEAT FLUX").file);
  for (double t : f.times) {
    f.wall_frame.push_back(nearest_frame(f.wall_temperature.times, t, f.wall_temperature.path));
    f.flux_frame.push_back(nearest_frame(f.incident_flux.times, t, f.incident_flux.path));
  }
  const std::string base = smv.directory + "/" + smv.chid;
  f.devc = read_csv_series(base + "_devc.csv", "TIME");
  f.hrr = read_csv_series(base + "_hrr.csv", "TIME");
  for (DevcSeries& d : read_csv_series(base + "_steps.csv", "SIMULATION TIME"))
    if (d.id == "STEP SIZE") f.step_size = d;
  read_log(smv.path, f);
  read_hrrpuv(smv, f);
  return f;
}

std::array<glm::dvec3, kSamplesPerTet> tet_sample_points(const mesh::TetMesh& m, std::size_t t) {
  // Bey's midpoint subdivision splits a tet into 8 sub-tets of equal volume (4 corner tets and
  // 4 from the central octahedron); two levels give 64, and their centroids are the points.
  using Tet = std::array<glm::dvec3, 4>;
  auto split = [](const Tet& a, std::vector<Tet>& out) {
    const glm::dvec3 x0 = a[0], x1 = a[1], x2 = a[2], x3 = a[3];
    const glm::dvec3 x01 = 0.5 * (x0 + x1), x02 = 0.5 * (x0 + x2), x03 = 0.5 * (x0 + x3);
    const glm::dvec3 x12 = 0.5 * (x1 + x2), x13 = 0.5 * (x1 + x3), x23 = 0.5 * (x2 + x3);
    out.push_back({x0, x01, x02, x03});
    out.push_back({x01, x1, x12, x13});
    out.push_back({x02, x12, x2, x23});
    out.push_back({x03, x13, x23, x3});
    out.push_back({x01, x02, x03, x13});
    out.push_back({x01, x02, x12, x13});
    out.push_back({x02, x03, x13, x23});
    out.push_back({x02, x12, x13, x23});
  };
  const auto& v = m.tets[t];
  std::vector<Tet> level1, level2;
  split({m.points[std::size_t(v[0])], m.points[std::size_t(v[1])], m.points[std::size_t(v[2])], m.points[std::size_t(v[3])]},
        level1);
  for (const Tet& a : level1) split(a, level2);
  std::array<glm::dvec3, kSamplesPerTet> pts;
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = 0.25 * (level2[i][0] + level2[i][1] + level2[i][2] + level2[i][3]);
  return pts;
}

TetSamples sample_tets(const FdsRadiation& f, const mesh::TetMesh& m) {
  TetSamples s;
  s.cells.resize(m.num_tets() * kSamplesPerTet);
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const auto pts = tet_sample_points(m, t);
    for (int q = 0; q < kSamplesPerTet; ++q) {
      const auto c = f.cell_of(pts[std::size_t(q)]);
      s.cells[t * kSamplesPerTet + std::size_t(q)] = std::uint32_t(f.index(c[0], c[1], c[2]));
    }
  }
  return s;
}

std::vector<double> tet_average(const FdsRadiation& f, const TetSamples& s, const std::vector<double>& v) {
  const std::size_t nt = s.cells.size() / kSamplesPerTet;
  std::vector<double> out(nt, 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    double sum = 0;
    int n = 0;
    for (int q = 0; q < kSamplesPerTet; ++q) {
      const std::uint32_t c = s.cells[t * kSamplesPerTet + std::size_t(q)];
      if (f.solid[c]) continue;
      sum += v[c];
      ++n;
    }
    out[t] = n > 0 ? sum / n : v[s.cells[t * kSamplesPerTet]];
  }
  return out;
}

int find_boundary_patch(const FdsRadiation& f, const fds::BoundaryFile& bf, const glm::dvec3& p, const glm::dvec3& n) {
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) > std::abs(n[axis])) axis = a;
  if (std::abs(n[axis]) < 0.99) return -1;               // not axis-aligned: no FDS wall
  const int ior = -(axis + 1) * (n[axis] > 0 ? 1 : -1);  // FDS ior points into the gas
  // An exterior-wall patch also spans the parts an OBST covers (FDS writes values there too):
  // the cell on the gas side of p must be fluid.
  const auto gas = f.cell_of(p - 1e-4 * n);
  if (f.solid[f.index(gas[0], gas[1], gas[2])]) return -1;
  const std::array<const std::vector<double>*, 3> nodes{&f.x, &f.y, &f.z};
  constexpr double tol = 1e-6;
  for (std::size_t i = 0; i < bf.patches.size(); ++i) {
    const fds::BoundaryPatch& bp = bf.patches[i];
    if (bp.ior != ior || bp.mesh != 1) continue;
    bool inside = true;
    for (int a = 0; a < 3 && inside; ++a) {
      const auto& x = *nodes[std::size_t(a)];
      const int i1 = bp.ijk[std::size_t(2 * a)], i2 = bp.ijk[std::size_t(2 * a + 1)];
      if (i1 < 0 || i2 >= int(x.size())) {
        inside = false;
        break;
      }
      const double lo = x[std::size_t(i1)], hi = x[std::size_t(i2)];
      inside = a == axis ? std::abs(p[a] - lo) < tol : (p[a] >= lo - tol && p[a] <= hi + tol);
    }
    if (inside) return int(i);
  }
  return -1;
}

std::vector<FaceMatch> match_boundary_faces(const FdsRadiation& f, const mesh::TetMesh& m) {
  std::vector<FaceMatch> out(m.boundary_faces.size());
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const auto& v = m.boundary_faces[b];
    out[b].point = (m.points[std::size_t(v[0])] + m.points[std::size_t(v[1])] + m.points[std::size_t(v[2])]) / 3.0;
    out[b].fds_patch = find_boundary_patch(f, f.wall_temperature, out[b].point, m.boundary_face_normal(b));
  }
  return out;
}

double boundary_value(const FdsRadiation& f, const fds::BoundaryFile& bf, std::size_t frame, int patch,
                      const glm::dvec3& p) {
  const fds::BoundaryPatch& bp = bf.patches[std::size_t(patch)];
  const std::vector<float>& v = bf.frames[frame][std::size_t(patch)];
  const std::array<const std::vector<double>*, 3> nodes{&f.x, &f.y, &f.z};
  // Per axis: lower node offset within the patch and the linear weight of the upper one.
  std::array<int, 3> i0{}, len{};
  std::array<double, 3> w{};
  for (int a = 0; a < 3; ++a) {
    const int i1 = bp.ijk[std::size_t(2 * a)], i2 = bp.ijk[std::size_t(2 * a + 1)];
    len[std::size_t(a)] = i2 - i1 + 1;
    if (i1 == i2) continue;
    const auto& x = *nodes[std::size_t(a)];
    int i = i1;
    while (i + 1 < i2 && x[std::size_t(i + 1)] <= p[a]) ++i;
    const double t = (p[a] - x[std::size_t(i)]) / (x[std::size_t(i + 1)] - x[std::size_t(i)]);
    i0[std::size_t(a)] = i - i1;
    w[std::size_t(a)] = std::clamp(t, 0.0, 1.0);
  }
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    double weight = 1;
    std::array<int, 3> idx{};
    for (int a = 0; a < 3; ++a) {
      const int up = (c >> a) & 1;
      if (len[std::size_t(a)] == 1 && up) {
        weight = 0;
        break;
      }
      idx[std::size_t(a)] = i0[std::size_t(a)] + up;
      weight *= up ? w[std::size_t(a)] : 1.0 - w[std::size_t(a)];
    }
    if (weight == 0) continue;
    sum += weight *
        double(v[std::size_t(idx[0]) +
                 std::size_t(len[0]) * (std::size_t(idx[1]) + std::size_t(len[1]) * std::size_t(idx[2]))]);
  }
  return sum;
}

}  // namespace vst::validation::fds_compare
