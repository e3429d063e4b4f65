#include "validation/vtk_writer.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace vst::validation::vtk {

namespace {

void write_grid(const std::filesystem::path& file, const mesh::TetMesh& m, const std::vector<CellField>& fields,
                const std::string& title, bool tets) {
  const std::size_t nc = tets ? m.tets.size() : m.boundary_faces.size();
  for (const CellField& f : fields) {
    if (f.values.size() != nc)
      throw Error(ErrorCategory::Internal,
                  "VTK field '" + f.name + "' has " + std::to_string(f.values.size()) + " values for " + std::to_string(nc) +
                      " cells");
    if (f.name.empty() || f.name.find_first_of(" \t\n") != std::string::npos)
      throw Error(ErrorCategory::Internal, "VTK field name '" + f.name + "' must be one token");
  }
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp);
    if (!out) throw Error(ErrorCategory::Io, "cannot open for writing", {tmp.string()});
    out.precision(9);
    std::string t = title.substr(0, 255);  // the header line is at most 256 characters
    for (char& ch : t)
      if (ch == '\n') ch = ' ';
    out << "# vtk DataFile Version 3.0\n" << t << "\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    out << "POINTS " << m.points.size() << " double\n";
    for (const auto& p : m.points) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
    const int nv = tets ? 4 : 3;
    out << "CELLS " << nc << ' ' << nc * std::size_t(nv + 1) << '\n';
    for (std::size_t c = 0; c < nc; ++c) {
      out << nv;
      for (int k = 0; k < nv; ++k) out << ' ' << (tets ? m.tets[c][std::size_t(k)] : m.boundary_faces[c][std::size_t(k)]);
      out << '\n';
    }
    out << "CELL_TYPES " << nc << '\n';
    for (std::size_t c = 0; c < nc; ++c) out << (tets ? 10 : 5) << '\n';
    if (!fields.empty()) out << "CELL_DATA " << nc << '\n';
    for (const CellField& f : fields) {
      out << "SCALARS " << f.name << " double 1\nLOOKUP_TABLE default\n";
      for (double v : f.values) out << (std::isfinite(v) ? v : f.missing) << '\n';
    }
    out.flush();
    if (!out) throw Error(ErrorCategory::Io, "write failed", {tmp.string()});
  });
}

}  // namespace

void write_tets(const std::filesystem::path& file, const mesh::TetMesh& m, const std::vector<CellField>& fields,
                const std::string& title) {
  write_grid(file, m, fields, title, true);
}

void write_boundary(const std::filesystem::path& file, const mesh::TetMesh& m, const std::vector<CellField>& fields,
                    const std::string& title) {
  write_grid(file, m, fields, title, false);
}

}  // namespace vst::validation::vtk
