// `vst compare`: the report (compare.md), the VTK difference fields and the plots
// (fds_compare.h). Units in every output: kW/m^2 for G and fluxes (FDS's), K, 1/m, m.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/field/tet_walker.h"
#include "solver/optics/thermal.h"
#include "validation/fds_compare.h"
#include "validation/plot.h"
#include "validation/vtk_writer.h"

namespace vst::validation::fds_compare {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSigma = optics::kStefanBoltzmann;

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string pct(double v) { return fmt("%+.1f %%", 100 * v); }
std::string time_tag(double t) { return fmt("%.2f", t); }

// Net radiative gain of the gas, sum kappa (G - 4 sigma T^4) V (W): FDS's cells (from its own
// outputs, i.e. without its flame-zone correction) or VST's tets; `plume_only` restricts it.
double fds_net_gain(const FdsRadiation& f, std::size_t frame, bool plume_only, double* emission = nullptr,
                    double* absorbed = nullptr) {
  double gain = 0, e = 0, a = 0;
  for (int k = 0; k < f.nz(); ++k)
    for (int j = 0; j < f.ny(); ++j)
      for (int i = 0; i < f.nx(); ++i) {
        const std::size_t c = f.index(i, j, k);
        const glm::dvec3 p{0.5 * (f.x[std::size_t(i)] + f.x[std::size_t(i) + 1]),
                           0.5 * (f.y[std::size_t(j)] + f.y[std::size_t(j) + 1]),
                           0.5 * (f.z[std::size_t(k)] + f.z[std::size_t(k) + 1])};
        if (f.solid[c] || (plume_only && !in_plume(p))) continue;
        const double V = (f.x[std::size_t(i) + 1] - f.x[std::size_t(i)]) * (f.y[std::size_t(j) + 1] - f.y[std::size_t(j)]) *
            (f.z[std::size_t(k) + 1] - f.z[std::size_t(k)]);
        const double T = f.temperature[frame][c], K = f.kappa[frame][c];
        e += 4 * K * kSigma * T * T * T * T * V;
        a += K * f.G[frame][c] * V;
      }
  gain = a - e;
  if (emission) *emission = e;
  if (absorbed) *absorbed = a;
  return gain;
}

double vst_net_gain(const mesh::TetMesh& m, const FrameFields& ff, const MethodResult& r, bool plume_only,
                    double* emission = nullptr) {
  const std::vector<double>& em = flame_corrected(r.method) ? ff.emission_fc : ff.emission;
  double a = 0, e = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    if (plume_only && !in_plume(m.tet_centroid(t))) continue;
    const double V = m.tet_volume(t);
    a += ff.kappa[t] * r.G[t] * V;
    e += 4 * std::numbers::pi * em[t] * V;
  }
  if (emission) *emission = e;
  return a - e;
}

void stats_table(std::ostringstream& md, const std::vector<RegionStats>& rows, const char* what) {
  md << "| region | method | " << what << " FDS (kW/m²) | " << what
     << " VST (kW/m²) | mean rel. diff. | RMS rel. diff. | count |\n|---|---|---|---|---|---|---|\n";
  for (const RegionStats& s : rows)
    md << "| " << s.region << " | " << s.method << " | " << fmt("%.3f", s.mean_fds / 1e3) << " | "
       << fmt("%.3f", s.mean_vst / 1e3) << " | " << pct(s.mean_rel) << " | " << fmt("%.1f %%", 100 * s.rms_rel) << " | "
       << s.count << " |\n";
}

const RegionStats* find_stats(const std::vector<RegionStats>& v, const std::string& region, const std::string& method) {
  for (const RegionStats& s : v)
    if (s.region == region && s.method == method) return &s;
  return nullptr;
}

// The boundary face whose triangle holds p (a point on an axis plane with outward normal n).
int face_at(const mesh::TetMesh& m, const glm::dvec3& p, int axis, double sign) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const glm::dvec3 n = m.boundary_face_normal(b);
    if (n[axis] * sign < 0.99) continue;
    const auto& f = m.boundary_faces[b];
    const glm::dvec3 a = m.points[std::size_t(f[0])], bb = m.points[std::size_t(f[1])], c = m.points[std::size_t(f[2])];
    if (std::abs(a[axis] - p[axis]) > 1e-6) continue;
    auto cross2 = [&](const glm::dvec3& o, const glm::dvec3& q, const glm::dvec3& r) {
      return (q[u] - o[u]) * (r[v] - o[v]) - (q[v] - o[v]) * (r[u] - o[u]);
    };
    const double d1 = cross2(a, bb, p), d2 = cross2(bb, c, p), d3 = cross2(c, a, p);
    const bool neg = d1 < 0 || d2 < 0 || d3<0, pos = d1> 0 || d2 > 0 || d3 > 0;
    if (!(neg && pos)) return int(b);
  }
  return -1;
}

void write_plots(const CompareResult& r, const std::filesystem::path& dir) {
  const FrameReport& fr = r.frames.back();
  const mesh::TetMesh& m = r.file.mesh;
  const mesh::TetWalker walker(m);
  const std::size_t f = [&] {
    for (std::size_t i = 0; i < r.fds.times.size(); ++i)
      if (std::abs(r.fds.times[i] - fr.time) < 1e-9) return i;
    return r.fds.times.size() - 1;
  }();
  // G against height through the DEVC point.
  const glm::dvec3 d = r.fds.devc_point;
  std::vector<plot::Series> series;
  plot::Series fds_s{"FDS (cells)", {}, {}, true, true};
  const auto dc = r.fds.cell_of(d);
  for (int k = 0; k < r.fds.nz(); ++k) {
    const std::size_t c = r.fds.index(dc[0], dc[1], k);
    if (r.fds.solid[c]) continue;
    fds_s.x.push_back(0.5 * (r.fds.z[std::size_t(k)] + r.fds.z[std::size_t(k) + 1]));
    fds_s.y.push_back(r.fds.G[f][c] / 1e3);
  }
  series.push_back(fds_s);
  for (std::size_t mi = 0; mi < r.methods.size(); ++mi) {
    plot::Series s{"VST " + r.methods[mi], {}, {}, true, false};
    for (double z = 0.01; z < r.fds.z.back(); z += 0.02) {
      const std::int32_t t = walker.locate({d.x, d.y, z});
      s.x.push_back(z);
      s.y.push_back(t >= 0 ? fr.results[mi].G[std::size_t(t)] / 1e3 : kNaN);
    }
    series.push_back(s);
  }
  if (std::isfinite(fr.devc_G)) series.push_back({"FDS DEVC G_X205 (1 s mean)", {d.z}, {fr.devc_G / 1e3}, false, true});
  plot::write_png(dir / "compare.png",
                  {"G at x = " + fmt("%.2f", d.x) + ", y = " + fmt("%.2f", d.y) + " m, t = " + time_tag(fr.time) + " s",
                   "height z (m)", "G (kW/m2)"},
                  series);
  // Ceiling incident flux along y = 1.0 m (clear of the luminaires at y 0.4-0.8).
  series.clear();
  const double zc = r.fds.z.back(), yc = 1.0;
  plot::Series q_fds{"FDS INCIDENT HEAT FLUX", {}, {}, true, false};
  std::vector<plot::Series> q_vst;
  for (const std::string& name : r.methods) q_vst.push_back({"VST " + name, {}, {}, true, false});
  for (double x = 0.025; x < r.fds.x.back(); x += 0.05) {
    const glm::dvec3 p{x, yc, zc};
    const int fp = find_boundary_patch(r.fds, r.fds.incident_flux, p, {0, 0, 1});
    q_fds.x.push_back(x);
    q_fds.y.push_back(fp >= 0 ? boundary_value(r.fds, r.fds.incident_flux, r.fds.flux_frame[f], fp, p) : kNaN);
    const int b = face_at(m, p, 2, 1.0);
    for (std::size_t mi = 0; mi < r.methods.size(); ++mi) {
      q_vst[mi].x.push_back(x);
      q_vst[mi].y.push_back(b >= 0 ? fr.results[mi].q_inc[std::size_t(m.boundary_face_patch[std::size_t(b)])] / 1e3 : kNaN);
    }
  }
  series.push_back(q_fds);
  for (auto& s : q_vst) series.push_back(s);
  plot::write_png(dir / "compare_walls.png",
                  {"Ceiling q_inc along y = 1.0 m, t = " + time_tag(fr.time) + " s", "x (m)", "q_inc (kW/m2)"}, series);
}

}  // namespace

std::string compare_markdown(const CompareResult& r, const Case& c) {
  const FdsRadiation& log = r.fds;
  const mesh::TetMesh& m = r.file.mesh;
  std::ostringstream md;
  md << "# VST against FDS's own grey radiation solution\n\n"
     << "Written by `vst compare " << c.file.filename().string() << "` (docs/fds-compare.md). FDS run: `"
     << std::filesystem::path(r.fds.smv_path).filename().string() << "` (" << r.fds.nx() << "×" << r.fds.ny() << "×"
     << r.fds.nz() << " cells of 0.1 m). VST: " << m.num_tets() << " tets, " << m.patches.size()
     << " patches. kappa and T from FDS's cell-centred slices (volume averages over " << kSamplesPerTet
     << " points per tet), sigma_s = 0, emission kappa sigma T^4 / pi; walls eps = 0.9 at FDS's WALL "
        "TEMPERATURE; openings at sigma T_inf^4 (20 °C). Compared: G (FDS INTEGRATED INTENSITY, sampled like kappa) "
        "and the incident wall flux (FDS INCIDENT HEAT FLUX, area mean per VST patch).\n\n";
  md << "Methods:\n";
  if (!r.frames.empty())
    for (const MethodResult& mr : r.frames.front().results) md << "- `" << mr.method << "`: " << mr.settings << "\n";
  md << "\nRegions: plume = column x 0.6–1.5, y 0.2–1.1 m (the snapped burner x 0.8–1.3, y 0.4–0.9 widened by "
        "0.2 m); upper / lower layer = outside the plume above / below z_layer, the height where FDS's horizontally "
        "averaged temperature (outside the plume) crosses the mean of its top and bottom values (no layer when they "
        "differ by < 5 K: all of it counts as lower layer). Relative differences are (VST − FDS) / FDS per tet "
        "(volume-weighted) or per patch (area-weighted).\n\n";
  md << "Times: FDS read " << fmt("%.2f", r.seconds_read) << " s, mesh " << fmt("%.2f", r.seconds_mesh) << " s, total "
     << fmt("%.1f", r.seconds_total) << " s.\n\n";
  for (const std::string& n : r.notes) md << "Note: " << n << "\n\n";
  for (const FrameReport& fr : r.frames) {
    md << "## t = " << time_tag(fr.time) << " s\n\n";
    md << "Layer: T_top " << fmt("%.1f", fr.t_top - kCelsiusToKelvin) << " °C, T_bottom "
       << fmt("%.1f", fr.t_bottom - kCelsiusToKelvin) << " °C, z_layer "
       << (std::isfinite(fr.layer_height) ? fmt("%.2f m", fr.layer_height) : std::string("none (isothermal)")) << ".\n\n";
    md << "### G in the gas\n\n";
    stats_table(md, fr.gas, "mean G");
    md << "\n### Incident wall flux\n\n";
    stats_table(md, fr.walls, "mean q_inc");
    md << "\n### The DEVC point (" << fmt("%.2f", r.fds.devc_point.x) << ", " << fmt("%.2f", r.fds.devc_point.y) << ", "
       << fmt("%.2f", r.fds.devc_point.z) << ") m\n\n| G_X205 DEVC (1 s mean) | FDS cell | ";
    for (const std::string& n : r.methods) md << "VST " << n << " | ";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < r.methods.size(); ++i) md << "---|";
    md << "\n| " << fmt("%.3f", fr.devc_G / 1e3) << " | " << fmt("%.3f", fr.cell_G / 1e3) << " | ";
    for (double g : fr.method_G_at_devc) md << fmt("%.3f", g / 1e3) << " | ";
    md << "\n\nkW/m². DEVC kappa " << fmt("%.4f", fr.devc_kappa) << " 1/m, T " << fmt("%.1f", fr.devc_T - kCelsiusToKelvin)
       << " °C.\n\n### Solver runs\n\n| method | seconds | iterations | residual | energy balance "
          "|\n|---|---|---|---|---|\n";
    for (const MethodResult& mr : fr.results)
      md << "| " << mr.method << " | " << fmt("%.2f", mr.seconds) << " | " << mr.iterations << " | "
         << fmt("%.1e", mr.residual) << " | " << fmt("%.1e", mr.balance) << " |\n";
    // The gas's net radiative gain: FDS's Q_RADI (with its flame correction) against what its
    // own kappa, T and G imply without it, and VST's.
    const std::size_t f = [&] {
      for (std::size_t i = 0; i < r.fds.times.size(); ++i)
        if (std::abs(r.fds.times[i] - fr.time) < 1e-9) return i;
      return std::size_t(0);
    }();
    double e_all = 0, a_all = 0, e_pl = 0, a_pl = 0;
    const double gain_all = fds_net_gain(r.fds, f, false, &e_all, &a_all);
    const double gain_pl = fds_net_gain(r.fds, f, true, &e_pl, &a_pl);
    const DevcSeries* qr = find_series(r.fds.hrr, "Q_RADI");
    const DevcSeries* hrr = find_series(r.fds.hrr, "HRR");
    md << "\n### Radiative energy of the gas (kW)\n\n| quantity | all gas | plume |\n|---|---|---|\n"
       << "| FDS Q_RADI (_hrr.csv, 1 s mean, with the flame correction) | " << fmt("%.2f", qr ? qr->at(fr.time) / 1e3 : kNaN)
       << " | |\n"
       << "| FDS cells: emission ∑ 4 kappa sigma T^4 V | " << fmt("%.2f", e_all / 1e3) << " | " << fmt("%.2f", e_pl / 1e3)
       << " |\n| FDS cells: absorption ∑ kappa G V | " << fmt("%.2f", a_all / 1e3) << " | " << fmt("%.2f", a_pl / 1e3)
       << " |\n| FDS cells: net gain without the correction | " << fmt("%.2f", gain_all / 1e3) << " | "
       << fmt("%.2f", gain_pl / 1e3) << " |\n";
    for (std::size_t mi = 0; mi < fr.results.size(); ++mi) {
      double e = 0, ep = 0;
      const double g = vst_net_gain(m, fr.fields, fr.results[mi], false, &e);
      const double gp = vst_net_gain(m, fr.fields, fr.results[mi], true, &ep);
      md << "| VST " << fr.results[mi].method << ": net gain (emission " << fmt("%.2f", e / 1e3) << " / "
         << fmt("%.2f", ep / 1e3) << ") | " << fmt("%.2f", g / 1e3) << " | " << fmt("%.2f", gp / 1e3) << " |\n";
    }
    if (hrr && std::isfinite(log.radiative_fraction))
      md << "\nHRR " << fmt("%.1f", hrr->at(fr.time) / 1e3) << " kW, chi_r " << fmt("%.3f", log.radiative_fraction)
         << ". FDS's flame-zone correction (RTE_SOURCE_CORRECTION, radi.f90): " << fr.fields.flame_cells
         << " cells with chi_r q''' > 10 kW/m³ (q''' from the HRRPUV SMOKE3D), C = ∑ (chi_r q''' + kappa G) V / ∑ 4 "
            "kappa sigma T^4 V = "
         << fmt("%.2f", fr.fields.flame_C) << " (the `_fc` methods multiply their emission by it).\n";
    md << "\n";
  }
  // DOM with FDS's settings against the case's DOM, last frame.
  const FrameReport& last = r.frames.back();
  bool have_dom = false, have_fds = false;
  for (const std::string& n : r.methods) {
    have_dom |= n == "dom";
    have_fds |= n == "dom_fds";
  }
  md << "## Why they differ\n\n";
  if (have_dom && have_fds) {
    md << "DOM with FDS's angular set and scheme (`dom_fds`) against the case's DOM (`dom`), t = " << time_tag(last.time)
       << " s: change of the mean relative difference to FDS\n\n| region | dom | dom_fds | change |\n|---|---|---|---|\n";
    for (const auto* rows : {&last.gas, &last.walls})
      for (const RegionStats& s : *rows) {
        if (s.method != "dom") continue;
        const RegionStats* o = find_stats(*rows, s.region, "dom_fds");
        if (!o) continue;
        md << "| " << s.region << " | " << pct(s.mean_rel) << " | " << pct(o->mean_rel) << " | "
           << fmt("%+.1f points", 100 * (o->mean_rel - s.mean_rel)) << " |\n";
      }
    md << "\n";
  }
  for (const std::string& base : {std::string("zone"), std::string("dom"), std::string("dom_fds")}) {
    bool have_b = false, have_c = false;
    for (const std::string& n : r.methods) {
      have_b |= n == base;
      have_c |= n == base + "_fc";
    }
    if (!have_b || !have_c) continue;
    md << "FDS's flame-zone correction in VST (`" << base << "_fc`) against VST as given (`" << base
       << "`): mean relative difference to FDS per frame\n\n| t (s) | region | " << base << " | " << base
       << "_fc |\n|---|---|---|---|\n";
    for (const FrameReport& fr : r.frames)
      for (const auto* rows : {&fr.gas, &fr.walls})
        for (const RegionStats& s : *rows) {
          if (s.method != base) continue;
          const RegionStats* o = find_stats(*rows, s.region, base + "_fc");
          if (o && s.count > 0)
            md << "| " << time_tag(fr.time) << " | " << s.region << " | " << pct(s.mean_rel) << " | " << pct(o->mean_rel)
               << " |\n";
        }
    md << "\n";
  }
  md << "FDS settings from its log: " << log.angles << " control angles, TIME_STEP_INCREMENT " << log.time_step_increment
     << ", ANGLE_INCREMENT " << log.angle_increment << ", prescribed radiative fraction "
     << fmt("%.3f", log.radiative_fraction) << ".";
  if (!r.fds.step_size.t.empty() && log.time_step_increment > 0 && log.angle_increment > 0)
    md << " A full angular sweep takes " << log.time_step_increment * log.angle_increment << " time steps, "
       << fmt("%.2f", r.fds.step_size.at(last.time) * log.time_step_increment * log.angle_increment)
       << " s at t = " << time_tag(last.time) << " s (step " << fmt("%.4f", r.fds.step_size.at(last.time))
       << " s): FDS's G at an output time mixes intensities up to that old.";
  md << "\n";
  return md.str();
}

void write_compare_outputs(const CompareResult& r, const Case& c, const std::filesystem::path& dir) {
  create_folder(dir);
  const mesh::TetMesh& m = r.file.mesh;
  for (const FrameReport& fr : r.frames) {
    std::vector<vtk::CellField> gas{{"G_fds", {}}, {"kappa", fr.fields.kappa}, {"T", fr.fields.temperature}};
    for (double g : fr.fields.G_fds) gas[0].values.push_back(g / 1e3);
    for (std::size_t mi = 0; mi < fr.results.size(); ++mi) {
      vtk::CellField G{"G_" + fr.results[mi].method, {}}, dG{"dG_" + fr.results[mi].method, {}};
      for (std::size_t t = 0; t < m.num_tets(); ++t) {
        G.values.push_back(fr.results[mi].G[t] / 1e3);
        dG.values.push_back((fr.results[mi].G[t] - fr.fields.G_fds[t]) / fr.fields.G_fds[t]);
      }
      dG.missing = 0;
      gas.push_back(std::move(G));
      gas.push_back(std::move(dG));
    }
    vtk::write_tets(dir / ("compare_" + time_tag(fr.time) + "s.vtk"), m, gas,
                    "vst compare t=" + time_tag(fr.time) + " s: G kW/m2, dG = (VST-FDS)/FDS, kappa 1/m, T K");
    const std::size_t nb = m.boundary_faces.size();
    std::vector<vtk::CellField> walls{{"q_inc_fds", {}}, {"q_inc_fds_patch", {}}, {"T_wall", {}}, {"patch", {}}};
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t p = std::size_t(m.boundary_face_patch[b]);
      walls[0].values.push_back(fr.fields.face_q_inc_fds[b] / 1e3);
      walls[1].values.push_back(fr.fields.q_inc_fds[p] / 1e3);
      walls[2].values.push_back(fr.fields.wall_temperature[p]);
      walls[3].values.push_back(double(p));
    }
    for (const MethodResult& mr : fr.results) {
      vtk::CellField q{"q_inc_" + mr.method, {}};
      for (std::size_t b = 0; b < nb; ++b) q.values.push_back(mr.q_inc[std::size_t(m.boundary_face_patch[b])] / 1e3);
      walls.push_back(std::move(q));
    }
    vtk::write_boundary(dir / ("walls_" + time_tag(fr.time) + "s.vtk"), m, walls,
                        "vst compare walls t=" + time_tag(fr.time) + " s: q_inc kW/m2 (-1: none, openings), T_wall K");
  }
  if (!r.frames.empty()) write_plots(r, dir);
  write_text_atomically(dir / "compare.md", compare_markdown(r, c));
}

}  // namespace vst::validation::fds_compare
