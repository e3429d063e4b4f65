// FDS values -> GridField cells for one mesh: unit conversion (quantity.h), the node-to-cell
// mean for node-based sources, obstruction masking and time interpolation (medium.h).
#include <sstream>

#include "mesh/fds/medium.h"

namespace vst::mesh::fds {
namespace {

struct Converter {
  MediumQuantity from;
  const MediumConversion& conv;
  std::string file;
  std::size_t capped = 0;

  double operator()(double v, double time, const std::string& where) {
    double out = 0;
    if (!convert_medium_value(v, from, conv, out)) {
      std::ostringstream m;
      m << "visibility " << v << " m at t = " << time << " s, " << where
        << " has no extinction coefficient (0 is what FDS writes where there is no gas)";
      throw Error(ErrorCategory::InputFile, m.str(), {file});
    }
    if (from == MediumQuantity::Visibility && v >= conv.max_visibility * (1 - 1e-6)) ++capped;
    return out;
  }
};

std::string cell_text(const char* kind, int i, int j, int k) {
  return std::string(kind) + " (i,j,k) = (" + std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + ")";
}

}  // namespace

MediumImport convert_series(const Mesh& m, const std::vector<double>& times, const std::vector<std::vector<double>>& frames,
                            bool cell_centred, MediumQuantity q, const std::vector<FramePick>& picks,
                            const MediumConversion& conv, const std::string& source_file) {
  MediumImport imp;
  imp.mesh = m.number;
  GridField& g = imp.field;
  g.x = m.x;
  g.y = m.y;
  g.z = m.z;
  g.quantity = conv.target;
  g.source = source_file;
  g.solid = solid_cell_mask(m);
  const int nx = m.ibar, ny = m.jbar, nz = m.kbar;
  const std::size_t ncell = g.num_cells();
  Converter convert{q, conv, source_file};

  // Target-quantity values of one stored frame, per cell; solid cells 0.
  auto cells_of = [&](std::size_t f) {
    const auto& raw = frames[f];
    std::vector<double> out(ncell, 0.0);
    if (cell_centred) {
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            const std::size_t c = g.index(i, j, k);
            if (!g.solid[c]) out[c] = convert(raw[c], times[f], cell_text("cell", i + 1, j + 1, k + 1));
          }
      return out;
    }
    // Node-based: convert at nodes, then each fluid cell is the mean of its 8 corners. Nodes
    // that only touch solid cells carry FDS's ambient value and are never a fluid cell's corner.
    const std::size_t px = std::size_t(nx) + 1, py = std::size_t(ny) + 1;
    std::vector<double> node(raw.size(), 0.0);
    std::vector<std::uint8_t> done(raw.size(), 0);
    auto node_value = [&](int i, int j, int k) {
      const std::size_t n = std::size_t(i) + px * (std::size_t(j) + py * std::size_t(k));
      if (!done[n]) {
        node[n] = convert(raw[n], times[f], cell_text("node", i, j, k));
        done[n] = 1;
      }
      return node[n];
    };
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t c = g.index(i, j, k);
          if (g.solid[c]) continue;
          double sum = 0;
          for (int dk = 0; dk < 2; ++dk)
            for (int dj = 0; dj < 2; ++dj)
              for (int di = 0; di < 2; ++di) sum += node_value(i + di, j + dj, k + dk);
          out[c] = sum / 8.0;
        }
    return out;
  };

  std::vector<std::vector<double>> converted(frames.size());
  for (std::size_t f : frames_needed(picks)) converted[f] = cells_of(f);
  for (const FramePick& p : picks) {
    g.times.push_back(p.time);
    if (p.lo == p.hi) {
      g.frames.push_back(converted[p.lo]);
      continue;
    }
    std::vector<double> blend(ncell);
    for (std::size_t c = 0; c < ncell; ++c) blend[c] = (1 - p.w) * converted[p.lo][c] + p.w * converted[p.hi][c];
    g.frames.push_back(std::move(blend));
  }
  imp.visibility_capped_values = convert.capped;
  g.validate();  // names the cell and time of a negative value
  return imp;
}

}  // namespace vst::mesh::fds
