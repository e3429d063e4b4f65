// mesh.h5 + mesh.xdmf, the mesh stage's product. The final layout is documented in
// docs/file-formats.md ("mesh.h5"); keep the two in step.
#include "mesh/io/mesh_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/atomic_file.h"
#include "mesh/io/hdf5_util.h"
#include "mesh/io/mesh_file_layout.h"

namespace vst::mesh {
namespace fs = std::filesystem;
using namespace mesh_layout;

namespace {

// ---------------------------------------------------------------------------------------------
// Writing

void write_h5(const std::string& tmp, const std::string& final_path, const MeshFile& m, int compression) {
  const TetMesh& t = m.mesh;
  h5::Writer w(tmp, final_path, compression);
  w.write_string_attribute("/", "format", kFormatName);
  w.write_integer_attribute("/", "format_version", kFormatVersion);

  const hsize_t N = t.points.size(), M = t.tets.size(), F = t.boundary_faces.size(), P = t.patches.size();
  // glm::dvec3 and std::array<int32, k> are tightly packed (static_asserts in the layout
  // header), so the vectors are written as N×3 / M×4 arrays without copying.
  w.write_reals("/points", {N, 3}, N ? &t.points[0].x : nullptr);
  w.write_int32("/tets", {M, 4}, M ? t.tets[0].data() : nullptr);
  w.write_int32("/neighbors", {M, 4}, M ? t.neighbors[0].data() : nullptr);

  w.create_group("/boundary");
  w.write_int32("/boundary/faces", {F, 3}, F ? t.boundary_faces[0].data() : nullptr);
  w.write_int32("/boundary/tet", {F}, t.boundary_face_tet.data());
  w.write_int32("/boundary/patch", {F}, t.boundary_face_patch.data());
  // Derived (patch -> material) so that ParaView can colour the boundary by material.
  std::vector<std::int32_t> face_material(F);
  for (std::size_t b = 0; b < F; ++b) face_material[b] = t.patches[std::size_t(t.boundary_face_patch[b])].material;
  w.write_int32("/boundary/material", {F}, face_material.data());

  w.create_group("/patches");
  std::vector<std::int32_t> material(P), region(P), surface(P);
  std::vector<double> area(P), normal(3 * P), centroid(3 * P);
  for (std::size_t p = 0; p < P; ++p) {
    const Patch& q = t.patches[p];
    material[p] = q.material;
    region[p] = q.region;
    surface[p] = q.surface;
    area[p] = q.area;
    for (int k = 0; k < 3; ++k) {
      normal[3 * p + k] = q.normal[k];
      centroid[3 * p + k] = q.centroid[k];
    }
  }
  w.write_int32("/patches/material", {P}, material.data());
  w.write_int32("/patches/region", {P}, region.data());
  w.write_int32("/patches/surface", {P}, surface.data());
  w.write_reals("/patches/area", {P}, area.data());
  w.write_reals("/patches/normal", {P, 3}, normal.data());
  w.write_reals("/patches/centroid", {P, 3}, centroid.data());

  w.create_group("/materials");
  w.write_strings("/materials/names", m.material_names);

  w.create_group("/medium");
  w.write_string_attribute("/medium", "quantity", quantity_name(m.medium_quantity));
  w.write_string_attribute("/medium", "unit", quantity_unit(m.medium_quantity));
  w.write_reals("/medium/times", {hsize_t(m.medium_times.size())}, m.medium_times.data());
  for (std::size_t f = 0; f < m.medium_frames.size(); ++f) w.write_reals(frame_dataset(f), {M}, m.medium_frames[f].data());

  w.create_group("/statistics");
  for (const auto& [name, member] : kCountStatistics)
    w.write_integer_attribute("/statistics", name, std::int64_t(m.stats.*member));
  for (const auto& [name, member] : kRealStatistics) w.write_real_attribute("/statistics", name, m.stats.*member);

  w.create_group("/provenance", /*dense_attributes=*/true);
  for (const auto& [key, value] : m.provenance) w.write_string_attribute("/provenance", key, value);
  w.close();
}

// ---------------------------------------------------------------------------------------------
// Reading

template <std::size_t K>
std::vector<std::array<std::int32_t, K>> to_int_rows(const std::vector<std::int64_t>& flat) {
  std::vector<std::array<std::int32_t, K>> rows(flat.size() / K);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < K; ++k) rows[i][k] = std::int32_t(flat[K * i + k]);
  return rows;
}

std::vector<std::int32_t> to_int(const std::vector<std::int64_t>& flat) {
  return std::vector<std::int32_t>(flat.begin(), flat.end());
}

// Values beyond int32 would wrap in the conversion; the layout checks catch every other
// out-of-range index afterwards.
void require_int32(const h5::Reader& r, const std::string& name, const std::vector<std::int64_t>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] < INT32_MIN || v[i] > INT32_MAX)
      r.fail("dataset '" + name + "' entry " + std::to_string(i) + " does not fit a 32-bit index");
}

MeshFile read_h5(const fs::path& path) {
  h5::Reader r(path.string());
  if (!r.has_attribute("/", "format") || r.read_string_attribute("/", "format") != kFormatName)
    r.fail(std::string("not a VST mesh file (root attribute 'format' is not '") + kFormatName + "')");
  const std::int64_t version = r.read_integer_attribute("/", "format_version");
  if (version != kFormatVersion)
    r.fail("mesh file format version " + std::to_string(version) + " is not supported (this VST reads version " +
           std::to_string(kFormatVersion) + ")");

  MeshFile m;
  TetMesh& t = m.mesh;
  auto ints = [&](const std::string& name, const std::vector<long long>& shape) {
    auto v = r.read_integers(name, shape);
    require_int32(r, name, v);
    return v;
  };

  const auto points = r.read_reals("/points", {-1, 3});
  t.points.resize(points.size() / 3);
  for (std::size_t i = 0; i < t.points.size(); ++i) t.points[i] = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
  std::vector<hsize_t> dims;
  const auto tets = r.read_integers("/tets", {-1, 4}, &dims);
  require_int32(r, "/tets", tets);
  const long long M = (long long)dims[0];
  t.tets = to_int_rows<4>(tets);
  t.neighbors = to_int_rows<4>(ints("/neighbors", {M, 4}));

  const auto faces = r.read_integers("/boundary/faces", {-1, 3}, &dims);
  require_int32(r, "/boundary/faces", faces);
  const long long F = (long long)dims[0];
  t.boundary_faces = to_int_rows<3>(faces);
  t.boundary_face_tet = to_int(ints("/boundary/tet", {F}));
  t.boundary_face_patch = to_int(ints("/boundary/patch", {F}));

  const auto material = r.read_integers("/patches/material", {-1}, &dims);
  require_int32(r, "/patches/material", material);
  const long long P = (long long)dims[0];
  const auto region = ints("/patches/region", {P});
  const auto surface = ints("/patches/surface", {P});
  const auto area = r.read_reals("/patches/area", {P});
  const auto normal = r.read_reals("/patches/normal", {P, 3});
  const auto centroid = r.read_reals("/patches/centroid", {P, 3});
  t.patches.resize(std::size_t(P));
  for (std::size_t p = 0; p < t.patches.size(); ++p) {
    Patch& q = t.patches[p];
    q.material = int(material[p]);
    q.region = int(region[p]);
    q.surface = int(surface[p]);
    q.area = area[p];
    q.normal = {normal[3 * p], normal[3 * p + 1], normal[3 * p + 2]};
    q.centroid = {centroid[3 * p], centroid[3 * p + 1], centroid[3 * p + 2]};
  }
  m.material_names = r.read_strings("/materials/names");

  const std::string quantity = r.read_string_attribute("/medium", "quantity");
  const auto parsed = parse_quantity(quantity);
  if (!parsed) r.fail("attribute 'quantity' of '/medium' is '" + quantity + "', not a known quantity");
  m.medium_quantity = *parsed;
  m.medium_times = r.read_reals("/medium/times", {-1});
  m.medium_frames.resize(m.medium_times.size());
  for (std::size_t f = 0; f < m.medium_times.size(); ++f) m.medium_frames[f] = r.read_reals(frame_dataset(f), {M});

  for (const auto& [name, member] : kCountStatistics) {
    const std::int64_t v = r.read_integer_attribute("/statistics", name);
    if (v < 0) r.fail(std::string("attribute '") + name + "' of '/statistics' is negative");
    m.stats.*member = std::size_t(v);
  }
  for (const auto& [name, member] : kRealStatistics) m.stats.*member = r.read_real_attribute("/statistics", name);
  for (const auto& key : r.attribute_names("/provenance")) m.provenance[key] = r.read_string_attribute("/provenance", key);

  if (const auto problem = find_layout_problem(m)) r.fail(*problem);
  return m;
}

}  // namespace

void write_mesh_file(const fs::path& folder, const MeshFile& m, int compression) {
  // Refuse inconsistent input before touching the disk: the reader would reject the file.
  if (const auto problem = find_layout_problem(m))
    throw Error(ErrorCategory::Internal, "refusing to write an inconsistent mesh file: " + *problem,
                {(folder / kH5Name).string()});
  for (const auto& [key, value] : m.provenance)
    if (key.empty() || key == ".")  // HDF5 refuses these as attribute names
      throw Error(ErrorCategory::Internal, "provenance key '" + key + "' cannot be an HDF5 attribute name");

  const fs::path h5_path = folder / kH5Name, xdmf_path = folder / kXdmfName;
  const std::string xdmf = xdmf_text(m, kH5Name);
  bool xdmf_placed = false;
  try {
    // The .h5 is complete (closed, flushed) before the .xdmf is placed, and the .h5 is renamed
    // right after: a reader never finds an .xdmf without its data except in the instant between.
    write_atomically(h5_path, [&](const fs::path& tmp) {
      write_h5(tmp.string(), h5_path.string(), m, compression);
      write_text_atomically(xdmf_path, xdmf);
      xdmf_placed = true;
    });
  } catch (...) {
    // The .h5 rename failed after the .xdmf was placed: that .xdmf would describe data that is
    // not there (or an older mesh.h5), so take it away again.
    std::error_code ec;
    if (xdmf_placed) fs::remove(xdmf_path, ec);
    throw;
  }
}

std::size_t medium_frame_at(const MeshFile& m, double time) {
  const std::vector<double> times = m.medium_times.empty() ? std::vector<double>{0.0} : m.medium_times;
  const SourceLocation where{"command line", 0, 0, "--frame"};
  if (!std::isfinite(time)) throw Error(ErrorCategory::Usage, "--frame needs a finite time in s", where);
  std::size_t best = 0;
  for (std::size_t f = 1; f < times.size(); ++f)
    if (std::abs(times[f] - time) < std::abs(times[best] - time)) best = f;
  const std::size_t n = times.size();
  // Half a spacing beyond the ends: the span the end frames would have if they were inner ones.
  const double below = n > 1 ? 0.5 * (times[1] - times[0]) : 0.0;
  const double above = n > 1 ? 0.5 * (times[n - 1] - times[n - 2]) : 0.0;
  const double slack = 1e-9 * std::max(1.0, std::abs(time));  // a time typed as printed
  if (time < times.front() - below - slack || time > times.back() + above + slack) {
    char buf[200];
    if (n == 1)
      std::snprintf(buf, sizeof buf, "no medium frame at t = %g s: the medium has one frame, at t = %g s", time,
                    times[0]);
    else
      std::snprintf(buf, sizeof buf,
                    "no medium frame near t = %g s: the medium has %zu frames, t = %g .. %g s (a time selects the "
                    "nearest frame within half a frame spacing)",
                    time, n, times.front(), times.back());
    throw Error(ErrorCategory::Usage, buf, where);
  }
  return best;
}

MeshFile read_mesh_file(const fs::path& h5_path) {
  try {
    return read_h5(h5_path);
  } catch (const std::bad_alloc&) {
    throw Error(ErrorCategory::InputFile, "mesh file is too large to read into memory", {h5_path.string()});
  }
}

}  // namespace vst::mesh
