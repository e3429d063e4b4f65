// The stiff and extreme matrix (stiff.h) and its markdown table (validation/stiff.md). Each row
// is a case file of validation/cases/stiff_* and -D overrides, so one row can be rerun alone:
//   vst validate --stiff NAME          (all methods on that row)
//   vst solve -D medium.value=7e4 validation/cases/stiff_box/case.toml   (one method, the stage)
// Box rows: the mesh does not depend on K (max_cell_tau = 1e9), its tets' longest edges h
// average 0.146 m, so K = 7e-6 .. 7e4 1/m gives a mean K h from 1e-6 to 1e4 (the table gives
// the measured mean and maximum).
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "validation/stiff.h"

namespace vst::validation::stiff {

const std::vector<StiffCase>& matrix() {
  static const std::vector<StiffCase> m = [] {
    const std::string box = "cases/stiff_box/case.toml";
    std::vector<StiffCase> v;
    // Per-cell optical thickness, albedo 0.5.
    for (const char* k : {"7e-6", "7e-3", "7", "7e2", "7e4"})
      v.push_back({std::string("box_K_") + k,
                   std::string("K = ") + k + " 1/m, albedo 0.5",
                   box,
                   {std::string("medium.value=") + k},
                   true});
    // Albedo at K h ~ 1 (box optical size 5).
    for (const char* a : {"0", "0.9", "0.99", "0.9999"})
      v.push_back({std::string("box_albedo_") + a,
                   std::string("K = 7 1/m, albedo ") + a,
                   box,
                   {"medium.value=7", std::string("medium.albedo=") + a},
                   true});
    // Anisotropy at albedo 0.9.
    for (const char* g : {"-0.5", "0.5", "0.9", "0.98"})
      v.push_back({std::string("box_g_") + g,
                   std::string("K = 7 1/m, albedo 0.9, g = ") + g,
                   box,
                   {"medium.value=7", "medium.albedo=0.9", std::string("medium.asymmetry=") + g},
                   true});
    // All at once: optically thick (box size 500), nearly conservative, forward peaked, and the
    // coarse S4 set (S8 takes 3 x as long: ~270 GMRES sweeps). A photon random-walks ~500^2
    // collisions before it reaches a wall: no Monte Carlo.
    v.push_back({"box_thick_conservative",
                 "K = 500 1/m, albedo 0.9999, g = 0.98, S4",
                 box,
                 {"medium.value=500", "medium.albedo=0.9999", "medium.asymmetry=0.98", "solver.quadrature=S4"},
                 false});
    v.push_back({"luminance_ratio_1e8",
                 "luminaire 1e6 cd/m^2 and sign 1e-2 cd/m^2, RGB",
                 "cases/stiff_luminance_ratio/case.toml",
                 {},
                 true});
    v.push_back({"sliver_tets", "5 mm slab, radius-edge bound 100", "cases/stiff_sliver/case.toml", {}, true});
    v.push_back({"corridor_100m",
                 "100 x 1 x 1 m corridor, open end, tau 30 end to end",
                 "cases/stiff_corridor/case.toml",
                 {},
                 true});
    return v;
  }();
  return m;
}

namespace {

std::string num(const char* f, double v) {
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string cell(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

}  // namespace

std::string markdown(const std::vector<StiffCase>& cases, const std::vector<CaseInfo>& infos,
                     const std::vector<StiffResult>& results, double total_seconds) {
  std::size_t failures = 0;
  for (const auto& r : results) failures += !r.pass;
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", &tm);
  std::ostringstream md;
  md << "# Stiff and extreme cases\n\n"
     << "Written by `vst validate --stiff` (validation/stiff.h), " << date << ", " << num("%.1f", total_seconds)
     << " s: " << results.size() - failures << " of " << results.size() << " results pass"
     << (cases.size() < matrix().size() ? " (only " + std::to_string(cases.size()) + " of the matrix's " +
                 std::to_string(matrix().size()) + " cases were run)"
                                        : std::string())
     << ".\n\n"
     << "Every case is solved by the zone method, discrete ordinates and (where a few thousand paths are "
     << "affordable) the Monte Carlo path tracer on the same frame problem. A result fails if a collided "
     << "output (patch E_c and L_c, tet G_c, the order-0 source coefficient) is not finite or negative, the "
     << "solve did not converge, the collided energy balance (recomputed from the outputs) is off by more "
     << "than " << num("%.0e", kBalanceTolerance) << ", the solver threw, or a Monte Carlo path was lost or "
     << "capped. Monte Carlo is not iterative: no convergence or balance; its iteration count is the paths "
     << "traced. The notes compare each solver's area-mean collided wall irradiance with the path tracer's: "
     << "information, not a criterion (the zone method scatters isotropically, the solvers carry their "
     << "discretisation errors, and a few thousand paths leave standard errors of several per cent at high "
     << "albedo). Rerun one case with `vst validate --stiff NAME`.\n\n"
     << "| case | overrides | tets | K h mean / max | min dihedral (deg) | setup (s) |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < cases.size() && i < infos.size(); ++i) {
    std::string ov;
    for (const auto& o : cases[i].overrides) ov += (ov.empty() ? "`-D " : " `-D ") + o + "`";
    md << "| " << cases[i].name << " (" << cell(cases[i].what) << ") | `" << cases[i].case_file << "` " << ov << " | "
       << infos[i].tets << " | " << num("%.1e", infos[i].tau_cell_mean) << " / " << num("%.1e", infos[i].tau_cell_max)
       << " | " << num("%.2f", infos[i].min_dihedral_deg) << " | " << num("%.2f", infos[i].seconds_setup) << " |\n";
  }
  md << "\n| case | method | converged | iterations | finite | non-negative | balance rel. error | time (s) | result | "
        "note |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    std::string note = r.note;
    if (!r.error.empty()) note = "**" + r.error + "**" + (note.empty() ? "" : "; " + note);
    md << "| " << r.case_name << " | " << r.method << " | " << (r.iterative ? (r.converged ? "yes" : "**no**") : "-")
       << " | " << r.iterations << " | " << (r.finite ? "yes" : "**no**") << " | " << (r.non_negative ? "yes" : "**no**")
       << " | " << (r.iterative && r.ran ? num("%.1e", r.balance) : std::string("-")) << " | " << num("%.2f", r.seconds)
       << " | " << (r.pass ? "pass" : "**FAIL**") << " | " << cell(note) << " |\n";
  }
  return md.str();
}

}  // namespace vst::validation::stiff
