#include "mesh/fds/medium.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mesh/fds/plot3d_file.h"
#include "mesh/fds/slice_file.h"
#include "mesh/fds/smoke3d_file.h"

namespace vst::mesh::fds {
namespace {

// Stored frames of one source, already picked: times and per-frame raw values at cells
// (cell_centred) or nodes, i fastest.
struct RawSeries {
  std::vector<double> times;
  std::vector<std::vector<double>> frames;  // only the needed ones are filled
  bool cell_centred = false;
  MediumQuantity quantity = MediumQuantity::SootDensity;
  std::vector<std::string> files;
};

const SliceEntry* find_3d_slice(const SmvCase& smv, int mesh, MediumQuantity q, bool cell_centred) {
  for (const auto& s : smv.slices)
    if (s.mesh == mesh && s.cell_centred == cell_centred && s.ior == 0 && medium_quantity_from_label(s.label) == q)
      return &s;
  return nullptr;
}

void check_units(const OutputEntry& e, MediumQuantity q) {
  if (e.units != fds_units(q))
    throw Error(ErrorCategory::InputFile, "'" + e.label + "' is in '" + e.units + "', expected '" + fds_units(q) + "'",
                {e.file});
}

std::array<int, 6> whole_mesh(const Mesh& m) { return {0, m.ibar, 0, m.jbar, 0, m.kbar}; }

RawSeries read_slice_series(const SliceEntry& e, const Mesh& m, MediumQuantity q, const TimeSelection& sel,
                            std::vector<FramePick>& picks) {
  check_units(e, q);
  const SliceFile header = read_slice_header(e.file);
  // SLCC and SLCF both list 0..IBAR etc. for a whole-mesh slice (SLCC index 0 = ghost cell).
  if (header.ijk != whole_mesh(m))
    throw Error(
        ErrorCategory::InputFile,
        "3D slice covers only part of mesh " + std::to_string(m.number) + " (indices differ from 0 IBAR 0 JBAR 0 KBAR)",
        {e.file});
  const SliceFile times_only = read_slice_file(e.file, {std::size_t(-1)});  // checks every record, keeps none
  picks = pick_frames(times_only.times, sel, e.file);
  const SliceFile s = read_slice_file(e.file, frames_needed(picks));
  RawSeries r;
  r.times = s.times;
  r.cell_centred = e.cell_centred;
  r.quantity = q;
  r.files = {e.file};
  r.frames.resize(s.frames.size());
  for (std::size_t f : frames_needed(picks)) {
    const auto& src = s.frames[f];
    auto& dst = r.frames[f];
    if (!e.cell_centred) {
      dst.assign(src.begin(), src.end());
      continue;
    }
    // Drop the ghost layer at index 0 of each axis: data index i is FDS cell i (1..IBAR).
    dst.resize(std::size_t(m.ibar) * m.jbar * m.kbar);
    for (int k = 1; k <= m.kbar; ++k)
      for (int j = 1; j <= m.jbar; ++j)
        for (int i = 1; i <= m.ibar; ++i)
          dst[std::size_t(i - 1) + std::size_t(m.ibar) * (std::size_t(j - 1) + std::size_t(m.jbar) * (k - 1))] =
              src[std::size_t(i) + std::size_t(s.ni()) * (std::size_t(j) + std::size_t(s.nj()) * k)];
  }
  return r;
}

RawSeries read_plot3d_series(const SmvCase& smv, const Mesh& m, MediumQuantity q, const TimeSelection& sel,
                             std::vector<FramePick>& picks) {
  std::vector<std::pair<const Plot3dEntry*, int>> entries;  // entry, column of q
  for (const auto& e : smv.plot3d) {
    if (e.mesh != m.number) continue;
    for (int n = 0; n < kPlot3dQuantities; ++n)
      if (medium_quantity_from_label(e.quantities[n].label) == q) {
        check_units(e.quantities[n], q);
        entries.push_back({&e, n});
        break;
      }
  }
  std::sort(entries.begin(), entries.end(), [](auto& a, auto& b) { return a.first->time < b.first->time; });
  RawSeries r;
  r.quantity = q;
  if (entries.empty()) return r;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i > 0 && !(entries[i].first->time > r.times.back()))
      throw Error(
          ErrorCategory::InputFile,
          "two PLOT3D files of mesh " + std::to_string(m.number) + " have time " + std::to_string(r.times.back()) + " s",
          {entries[i].first->file});
    r.times.push_back(entries[i].first->time);
  }
  picks = pick_frames(r.times, sel, smv.path + " (PLOT3D files of mesh " + std::to_string(m.number) + ")");
  r.frames.resize(entries.size());
  for (std::size_t f : frames_needed(picks)) {
    const Plot3dSolution s = read_plot3d_solution(entries[f].first->file);
    if (s.nodes != std::array<int, 3>{m.ibar + 1, m.jbar + 1, m.kbar + 1})
      throw Error(ErrorCategory::InputFile, "PLOT3D grid disagrees with mesh " + std::to_string(m.number), {s.path});
    const auto& col = s.q[std::size_t(entries[f].second)];
    r.frames[f].assign(col.begin(), col.end());
    r.files.push_back(s.path);
  }
  return r;
}

RawSeries read_smoke3d_series(const SmvCase& smv, const Mesh& m, const TimeSelection& sel, std::vector<FramePick>& picks) {
  for (const auto& e : smv.smoke3d) {
    if (e.mesh != m.number || medium_quantity_from_label(e.label) != MediumQuantity::SootDensity) continue;
    if (e.density_file.empty() || e.size_file.empty()) continue;
    const Smoke3dDensity d = read_smoke3d_density(e.density_file, e.size_file);
    if (d.nodes != std::array<int, 3>{m.ibar + 1, m.jbar + 1, m.kbar + 1})
      throw Error(ErrorCategory::InputFile, "3D smoke grid disagrees with mesh " + std::to_string(m.number),
                  {e.density_file});
    RawSeries r;
    r.quantity = MediumQuantity::SootDensity;
    r.times = d.times;
    r.frames = d.frames;
    r.files = {e.density_file, e.size_file};
    picks = pick_frames(r.times, sel, e.density_file);
    return r;
  }
  return {};
}

std::string available_sources(const SmvCase& smv, int mesh) {
  std::ostringstream s;
  s << "mesh " << mesh << " lists:";
  int n = 0;
  for (const auto& e : smv.slices)
    if (e.mesh == mesh && e.ior == 0)
      s << (n++ ? "," : "") << " 3D " << (e.cell_centred ? "SLCC" : "SLCF") << " '" << e.label << "'";
  for (const auto& e : smv.plot3d)
    if (e.mesh == mesh && n++ == 0) s << " PLOT3D";
  for (const auto& e : smv.smoke3d)
    if (e.mesh == mesh && !e.density_file.empty()) s << (n++ ? "," : "") << " SMOKE3D density '" << e.label << "'";
  if (n == 0) s << " no 3D slice, PLOT3D or SMOKE3D density output";
  return s.str();
}

}  // namespace

const char* to_string(MediumSource s) {
  switch (s) {
    case MediumSource::Auto: return "auto";
    case MediumSource::CellCentredSlice: return "3D cell-centred slice";
    case MediumSource::NodeSlice: return "3D node-based slice";
    case MediumSource::Plot3d: return "PLOT3D";
    case MediumSource::Smoke3dDensity: return "SMOKE3D soot density";
  }
  return "?";
}

std::vector<std::uint8_t> solid_cell_mask(const Mesh& m) {
  std::vector<std::uint8_t> solid(std::size_t(m.ibar) * m.jbar * m.kbar, 0);
  for (const auto& o : m.obstructions)
    for (int k = o.ijk[4]; k < o.ijk[5]; ++k)
      for (int j = o.ijk[2]; j < o.ijk[3]; ++j)
        for (int i = o.ijk[0]; i < o.ijk[1]; ++i)
          solid[std::size_t(i) + std::size_t(m.ibar) * (j + std::size_t(m.jbar) * k)] = 1;
  return solid;
}

// Builds the field of one mesh from its raw series (medium_convert.cpp).
MediumImport convert_series(const Mesh& m, const std::vector<double>& times, const std::vector<std::vector<double>>& frames,
                            bool cell_centred, MediumQuantity q, const std::vector<FramePick>& picks,
                            const MediumConversion& conv, const std::string& source_file);

std::vector<MediumImport> import_fds_medium(const SmvCase& smv, const MediumRequest& req) {
  if (!(req.conversion.mass_extinction > 0) || !(req.conversion.visibility_factor > 0) ||
      !(req.conversion.max_visibility > 0))
    throw Error(ErrorCategory::CaseFile, "mass extinction, visibility factor and maximum visibility must be > 0");
  std::vector<MediumImport> out;
  for (const Mesh& m : smv.meshes) {
    std::vector<FramePick> picks;
    RawSeries raw;
    MediumSource used = MediumSource::Auto;
    auto want = [&](MediumSource s) { return req.source == MediumSource::Auto || req.source == s; };
    if (want(MediumSource::CellCentredSlice))
      if (const SliceEntry* e = find_3d_slice(smv, m.number, req.quantity, true)) {
        raw = read_slice_series(*e, m, req.quantity, req.times, picks);
        used = MediumSource::CellCentredSlice;
      }
    if (used == MediumSource::Auto && want(MediumSource::NodeSlice))
      if (const SliceEntry* e = find_3d_slice(smv, m.number, req.quantity, false)) {
        raw = read_slice_series(*e, m, req.quantity, req.times, picks);
        used = MediumSource::NodeSlice;
      }
    if (used == MediumSource::Auto && want(MediumSource::Plot3d)) {
      raw = read_plot3d_series(smv, m, req.quantity, req.times, picks);
      if (!raw.times.empty()) used = MediumSource::Plot3d;
    }
    if (used == MediumSource::Auto && want(MediumSource::Smoke3dDensity) && req.quantity == MediumQuantity::SootDensity) {
      raw = read_smoke3d_series(smv, m, req.times, picks);
      if (!raw.times.empty()) used = MediumSource::Smoke3dDensity;
    }
    if (used == MediumSource::Auto)
      throw Error(ErrorCategory::InputFile,
                  std::string("no ") + to_string(req.source) + " source of " + to_string(req.quantity) + " for mesh " +
                      std::to_string(m.number) + " (" + m.id + "); " + available_sources(smv, m.number),
                  {smv.path});
    MediumImport imp = convert_series(m, raw.times, raw.frames, raw.cell_centred, raw.quantity, picks, req.conversion,
                                      raw.files.empty() ? smv.path : raw.files.front());
    imp.source = used;
    imp.files = raw.files;
    out.push_back(std::move(imp));
  }
  return out;
}

std::vector<GridField> load_fds_medium(const SmvCase& smv, const MediumRequest& request) {
  std::vector<GridField> fields;
  for (auto& imp : import_fds_medium(smv, request)) fields.push_back(std::move(imp.field));
  return fields;
}

}  // namespace vst::mesh::fds
