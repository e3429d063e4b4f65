#include "mesh/io/mesh_file_layout.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace vst::mesh::mesh_layout {

const char* quantity_name(MediumSettings::Quantity q) {
  return q == MediumSettings::Quantity::SootDensity ? "soot_density" : "extinction_coefficient";
}

const char* quantity_unit(MediumSettings::Quantity q) {
  return q == MediumSettings::Quantity::SootDensity ? "kg/m^3" : "1/m";
}

std::optional<MediumSettings::Quantity> parse_quantity(const std::string& name) {
  if (name == "soot_density") return MediumSettings::Quantity::SootDensity;
  if (name == "extinction_coefficient") return MediumSettings::Quantity::Extinction;
  return std::nullopt;
}

std::string frame_dataset(std::size_t frame) {
  char name[40];
  std::snprintf(name, sizeof name, "/medium/frame_%04zu", frame);
  return name;
}

namespace {
std::string at(const char* dataset, std::size_t row) {
  return std::string("dataset '") + dataset + "' row " + std::to_string(row) + ": ";
}
}  // namespace

std::optional<std::string> find_layout_problem(const MeshFile& m) {
  const TetMesh& t = m.mesh;
  const long long N = (long long)t.points.size(), M = (long long)t.tets.size();
  const long long F = (long long)t.boundary_faces.size(), P = (long long)t.patches.size();
  const long long K = (long long)m.material_names.size();

  for (std::size_t i = 0; i < t.points.size(); ++i)
    if (!std::isfinite(t.points[i].x) || !std::isfinite(t.points[i].y) || !std::isfinite(t.points[i].z))
      return at("/points", i) + "coordinate is not finite";
  for (std::size_t i = 0; i < t.tets.size(); ++i)
    for (std::int32_t v : t.tets[i])
      if (v < 0 || v >= N)
        return at("/tets", i) + "point index " + std::to_string(v) + " is outside [0, " + std::to_string(N) + ")";
  if ((long long)t.neighbors.size() != M)
    return "dataset '/neighbors' has " + std::to_string(t.neighbors.size()) + " rows, '/tets' has " + std::to_string(M);
  for (std::size_t i = 0; i < t.neighbors.size(); ++i)
    for (std::int32_t v : t.neighbors[i]) {
      // >= 0: a tet; < 0: boundary face -1 - v (TetMesh convention).
      if (v >= 0 && v >= M) return at("/neighbors", i) + "tet " + std::to_string(v) + " does not exist";
      if (v < 0 && -1LL - v >= F)
        return at("/neighbors", i) + "boundary face " + std::to_string(-1LL - v) + " does not exist";
    }
  if ((long long)t.boundary_face_tet.size() != F || (long long)t.boundary_face_patch.size() != F)
    return "datasets '/boundary/tet' and '/boundary/patch' must have one entry per row of '/boundary/faces'";
  for (std::size_t b = 0; b < t.boundary_faces.size(); ++b) {
    for (std::int32_t v : t.boundary_faces[b])
      if (v < 0 || v >= N) return at("/boundary/faces", b) + "point index " + std::to_string(v) + " is out of range";
    if (t.boundary_face_tet[b] < 0 || t.boundary_face_tet[b] >= M)
      return at("/boundary/tet", b) + "tet " + std::to_string(t.boundary_face_tet[b]) + " does not exist";
    if (t.boundary_face_patch[b] < 0 || t.boundary_face_patch[b] >= P)
      return at("/boundary/patch", b) + "patch " + std::to_string(t.boundary_face_patch[b]) + " does not exist";
  }
  for (std::size_t p = 0; p < t.patches.size(); ++p) {
    const Patch& q = t.patches[p];
    // -1 = no material / region / surface (Patch defaults).
    if (q.material < -1 || q.material >= K)
      return at("/patches/material", p) + "material " + std::to_string(q.material) + " is not in '/materials/names' (" +
          std::to_string(K) + " names)";
    if (q.region < -1) return at("/patches/region", p) + "must be >= -1";
    if (q.surface < -1) return at("/patches/surface", p) + "must be >= -1";
    if (!std::isfinite(q.area) || q.area < 0) return at("/patches/area", p) + "must be finite and >= 0";
  }
  if (m.medium_frames.size() != m.medium_times.size())
    return "there are " + std::to_string(m.medium_times.size()) + " medium times but " +
        std::to_string(m.medium_frames.size()) + " medium frames";
  for (std::size_t f = 0; f < m.medium_times.size(); ++f) {
    if (!std::isfinite(m.medium_times[f]) || (f > 0 && !(m.medium_times[f] > m.medium_times[f - 1])))
      return "dataset '/medium/times' must be finite and strictly increasing (entry " + std::to_string(f) + ")";
    const auto& frame = m.medium_frames[f];
    if ((long long)frame.size() != M)
      return "dataset '" + frame_dataset(f) + "' has " + std::to_string(frame.size()) + " values, expected one per tet (" +
          std::to_string(M) + ")";
    for (std::size_t i = 0; i < frame.size(); ++i)
      if (!std::isfinite(frame[i]) || frame[i] < 0)
        return "dataset '" + frame_dataset(f) + "' tet " + std::to_string(i) + ": value " + std::to_string(frame[i]) +
            " is not finite and >= 0";
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// XDMF 3 (https://www.xdmf.org/index.php/XDMF_Model_and_Format). ParaView's Xdmf3 readers take
// heavy data from HDF5 through "file.h5:/dataset" paths relative to the .xdmf.
//
// Structure: a temporal collection with, per frame, a spatial collection of two grids: the tets
// (with that frame's medium as a cell attribute) and the boundary triangles (patch, material).
// Every frame references the same /points, /tets and /boundary datasets, so nothing is stored
// twice. Checked with ParaView 5.11 (Debian 12, Xdmf3ReaderS and Xdmf3ReaderT): two sibling
// top-level grids beside a temporal collection are silently dropped (only the tets appear),
// whereas the boundary nested in each frame shows as a second block at every time step.

namespace {

std::string data_item(const std::string& h5, const std::string& dataset, const std::string& dims, const char* number_type,
                      int precision) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number_type << "\" Precision=\"" << precision
    << "\" Format=\"HDF\">" << h5 << ":" << dataset << "</DataItem>";
  return s.str();
}

void cell_attribute(std::ostringstream& x, const std::string& in, const std::string& name, const std::string& item) {
  x << in << "<Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
    << in << "  " << item << "\n"
    << in << "</Attribute>\n";
}

// The tets grid, with the medium of `frame` as cell attribute if there is one.
void tet_grid(std::ostringstream& x, const MeshFile& m, const std::string& h5, std::optional<std::size_t> frame,
              const std::string& in) {
  const std::size_t N = m.mesh.points.size(), M = m.mesh.tets.size();
  x << in << "<Grid Name=\"tets\" GridType=\"Uniform\">\n"
    << in << "  <Topology TopologyType=\"Tetrahedron\" NumberOfElements=\"" << M << "\">\n"
    << in << "    " << data_item(h5, "/tets", std::to_string(M) + " 4", "Int", 4) << "\n"
    << in << "  </Topology>\n"
    << in << "  <Geometry GeometryType=\"XYZ\">\n"
    << in << "    " << data_item(h5, "/points", std::to_string(N) + " 3", "Float", 8) << "\n"
    << in << "  </Geometry>\n";
  // Plain quantity name (no unit in brackets) so that it stays usable in ParaView's Calculator.
  if (frame)
    cell_attribute(x, in + "  ", quantity_name(m.medium_quantity),
                   data_item(h5, frame_dataset(*frame), std::to_string(M), "Float", 8));
  x << in << "</Grid>\n";
}

void boundary_grid(std::ostringstream& x, const MeshFile& m, const std::string& h5, const std::string& in) {
  const std::size_t N = m.mesh.points.size(), F = m.mesh.boundary_faces.size();
  x << in << "<Grid Name=\"boundary\" GridType=\"Uniform\">\n"
    << in << "  <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << F << "\">\n"
    << in << "    " << data_item(h5, "/boundary/faces", std::to_string(F) + " 3", "Int", 4) << "\n"
    << in << "  </Topology>\n"
    << in << "  <Geometry GeometryType=\"XYZ\">\n"
    << in << "    " << data_item(h5, "/points", std::to_string(N) + " 3", "Float", 8) << "\n"
    << in << "  </Geometry>\n";
  cell_attribute(x, in + "  ", "patch", data_item(h5, "/boundary/patch", std::to_string(F), "Int", 4));
  cell_attribute(x, in + "  ", "material", data_item(h5, "/boundary/material", std::to_string(F), "Int", 4));
  x << in << "</Grid>\n";
}

}  // namespace

std::string xdmf_text(const MeshFile& m, const std::string& h5) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<Xdmf Version=\"3.0\">\n"
    << "  <Domain>\n";
  if (m.medium_times.empty()) {
    x << "    <Grid Name=\"mesh\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
    tet_grid(x, m, h5, std::nullopt, "      ");
    boundary_grid(x, m, h5, "      ");
    x << "    </Grid>\n";
  } else {
    x << "    <Grid Name=\"mesh\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t f = 0; f < m.medium_times.size(); ++f) {
      char time[40];
      std::snprintf(time, sizeof time, "%.17g", m.medium_times[f]);  // 17 digits round-trip a double
      x << "      <Grid Name=\"frame_" << f << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "        <Time Value=\"" << time << "\"/>\n";
      tet_grid(x, m, h5, f, "        ");
      boundary_grid(x, m, h5, "        ");
      x << "      </Grid>\n";
    }
    x << "    </Grid>\n";
  }
  x << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

}  // namespace vst::mesh::mesh_layout
