#include "mesh/stage/mesh_stage.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cfenv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <glm/geometric.hpp>
#include <sstream>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "mesh/field/medium_mapping.h"
#include "mesh/geometry/boundary.h"
#include "mesh/geometry/tetrahedralise.h"
#include "core/atomic_file.h"
#include "mesh/fds/fds_case.h"
#include "mesh/io/grid_file.h"

namespace vst::mesh {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

namespace {

// Nominal extinction (1/m) of a medium value, for refinement only: the solver's optics decide
// the real coefficients per band, so changing optics never re-meshes.
double nominal_extinction(const Case& c, double value) {
  return c.medium.quantity == MediumSettings::Quantity::SootDensity ? c.mesh.mass_extinction * value : value;
}

double longest_edge(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& cc, const glm::dvec3& d) {
  const glm::dvec3 p[4] = {a, b, cc, d};
  double e = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) e = std::max(e, glm::length(p[i] - p[j]));
  return e;
}

// Selects the requested frames (by time, within 1 ms: FDS-style output times are never exact
// multiples, so users give the stored time as printed by `vst check`).
GridField select_frames(GridField g, const std::vector<double>& wanted, const SourceLocation& where) {
  if (wanted.empty()) return g;
  GridField out = g;
  out.times.clear();
  out.frames.clear();
  for (double t : wanted) {
    std::size_t best = 0;
    for (std::size_t f = 1; f < g.times.size(); ++f)
      if (std::abs(g.times[f] - t) < std::abs(g.times[best] - t)) best = f;
    if (std::abs(g.times[best] - t) > 1e-3) {
      std::ostringstream s;
      s << "no frame at t = " << t << " s in " << g.source << " (stored:";
      for (double x : g.times) s << ' ' << x;
      s << ")";
      SourceLocation w = where;
      w.key += ".frames";
      throw Error(ErrorCategory::CaseFile, s.str(), w);
    }
    out.times.push_back(g.times[best]);
    out.frames.push_back(g.frames[best]);
  }
  return out;
}

// The mesh must be a function of the case alone, but the exact booleans' filters, the
// remesher's constructions and TetGen all compute in the calling thread's floating-point
// environment, which a library used earlier in the process may have changed (rounding
// direction; flush-to-zero / denormals-are-zero in MXCSR). The stage runs under the default
// environment and restores the caller's afterwards; a changed one is logged.
class DefaultFloatingPoint {
public:
  DefaultFloatingPoint() {
    std::fegetenv(&saved_);
#if defined(__SSE__)
    saved_csr_ = _mm_getcsr();
    if ((saved_csr_ & ~kCsrFlags) != (kDefaultCsr & ~kCsrFlags))
      spdlog::warn(
          "mesh: the floating-point control word was {:#x} (flush-to-zero, denormals or rounding changed by an "
          "earlier library call); the mesh stage runs with the default {:#x}",
          saved_csr_, kDefaultCsr);
#endif
    if (std::fegetround() != FE_TONEAREST)
      spdlog::warn("mesh: the rounding direction was not to-nearest; reset for the mesh stage");
    std::fesetenv(FE_DFL_ENV);
#if defined(__SSE__)
    _mm_setcsr(kDefaultCsr);
#endif
  }
  ~DefaultFloatingPoint() {
    std::fesetenv(&saved_);
#if defined(__SSE__)
    _mm_setcsr(saved_csr_);
#endif
  }
  DefaultFloatingPoint(const DefaultFloatingPoint&) = delete;
  DefaultFloatingPoint& operator=(const DefaultFloatingPoint&) = delete;

private:
  std::fenv_t saved_{};
#if defined(__SSE__)
  static constexpr unsigned kDefaultCsr = 0x1F80;  // all exceptions masked, to nearest, no FTZ / DAZ
  static constexpr unsigned kCsrFlags = 0x3F;      // the sticky exception flags, not control bits
  unsigned saved_csr_ = kDefaultCsr;
#endif
};

}  // namespace

Case load_stage_case(const fs::path& file, const std::vector<std::string>& overrides, std::vector<std::string>* notes) {
  Case c = load_case(file, overrides);
  fds::resolve_fds_case(c, notes);
  return c;
}

MeshFile build_mesh(const Case& c, ProgressSink* progress, const std::vector<GradingLight>& lights) {
  const DefaultFloatingPoint default_floating_point;
  const auto t_start = Clock::now();
  MeshFile out;
  std::vector<std::string> left_out;
  for (const auto& m : c.materials) out.material_names.push_back(m.name);

  // Step 1: the medium, first, because it steers refinement. A grid file is one field; an FDS
  // run gives one per FDS mesh (the meshes do not overlap, so the tet averages add up).
  std::vector<GridField> grids;
  std::vector<std::unique_ptr<FieldRangeQuery>> ranges;
  RefineTest refine;
  const MeshSettings& ms = c.mesh;
  MeshSettings mesh_settings = c.mesh;  // what TetGen gets (the medium may tighten it)
  if (c.medium.type == MediumSettings::Type::Grid)
    grids.push_back(select_frames(read_grid_file(c.medium.file), c.medium.frames, c.medium.where));
  if (c.medium.type == MediumSettings::Type::Fds) {
    std::vector<std::string> notes;
    grids = fds::fds_medium_fields(c, &notes);
    for (const auto& n : notes) spdlog::info("mesh: medium from {}", n);
    for (std::size_t i = 1; i < grids.size(); ++i)
      if (grids[i].times != grids[0].times)
        throw Error(ErrorCategory::InputFile, "the FDS meshes' outputs have different times", {c.medium.file.string()});
  }
  if (!grids.empty()) {
    double smallest = std::numeric_limits<double>::infinity();
    for (const GridField& g : grids) {
      ranges.push_back(std::make_unique<FieldRangeQuery>(g));
      smallest = std::min(smallest, ranges.back()->smallest_cell_edge());
    }
    // Refining below the CFD cell size adds nothing: the field is constant per cell there.
    const double h_floor = std::max(ms.min_edge, 0.5 * smallest);
    const auto* qs = &ranges;
    refine = [&c, qs, h_floor, ms](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& cc, const glm::dvec3& d) {
      const double h = longest_edge(a, b, cc, d);
      if (h <= h_floor) return false;
      const glm::dvec3 lo = glm::min(glm::min(a, b), glm::min(cc, d)), hi = glm::max(glm::max(a, b), glm::max(cc, d));
      double v_max = 0, v_min = std::numeric_limits<double>::infinity();
      for (const auto& q : *qs) {
        const auto r = q->range(lo, hi);
        if (r[0] == 0 && r[1] == 0) continue;  // misses this grid (or all solid)
        v_max = std::max(v_max, r[1]);
        v_min = std::min(v_min, r[0]);
      }
      if (!(v_min <= v_max)) return false;
      const double k_max = nominal_extinction(c, v_max), k_min = nominal_extinction(c, v_min);
      return k_max * h > ms.max_cell_tau || (k_max - k_min) * h > ms.max_tau_jump;
    };
  } else if (c.medium.type == MediumSettings::Type::Homogeneous) {
    const double k = nominal_extinction(c, c.medium.value);
    // Uniformly thick smoke: every tet must be optically thin, so the size bound is uniform
    // too and goes into TetGen's volume bound (a regular tet of edge h has V = h^3 / (6 sqrt 2))
    // rather than the per-tet callback, which is for fields that vary.
    const double h = std::max(ms.min_edge, ms.max_cell_tau / std::max(k, 1e-300));
    const double v = h * h * h / (6.0 * std::sqrt(2.0));
    if (v < ms.max_tet_volume) {
      mesh_settings.max_tet_volume = v;
      std::ostringstream s;
      s << "max_tet_volume lowered to " << v << " m^3 (edge ~" << h << " m) so that K h <= " << ms.max_cell_tau;
      out.provenance["homogeneous_refinement"] = s.str();
      spdlog::info("mesh: {}", s.str());
    } else {
      left_out.push_back("optical-thickness refinement: the homogeneous medium is optically thin on the clear-air mesh");
    }
    left_out.push_back("medium mapping: the medium is homogeneous (one constant value per tet)");
  } else if (grids.empty()) {
    left_out.push_back("medium: none given; no optical-thickness refinement, no medium frames");
  }

  // Step 2: the exact boundary surface, then TetGen and the patches.
  auto t0 = Clock::now();
  BoundarySurface boundary;
  {
    ProgressStep step(progress, "boundary surface (exact booleans, remeshing)");
    boundary = build_boundary(c);
  }
  const LightGrading grading{lights, c.mesh.light_grading, c.mesh.patch_size / 16};
  if (grading.active()) {
    const std::size_t triangles = boundary.triangles.size();
    const std::size_t bisections = refine_boundary_near_lights(boundary, grading);
    std::ostringstream s;
    s << grading.lights.size() << " point-like lights, light_grading " << grading.grading << ", floor "
      << grading.floor_size << " m: " << bisections << " bisections, boundary triangles " << triangles << " -> "
      << boundary.triangles.size();
    out.provenance["light_grading"] = s.str();
    spdlog::info("mesh: walls graded near lights: {}", s.str());
  } else if (!c.lights.empty()) {
    left_out.push_back(c.mesh.light_grading > 0
                           ? "wall grading near lights: no point-like light with flux was given to the mesh stage"
                           : "wall grading near lights: [mesh] light_grading = 0");
  }
  out.stats.seconds_geometry = seconds_since(t0);
  t0 = Clock::now();
  {
    ProgressStep step(progress, "tetrahedralisation (TetGen)");
    out.mesh = tetrahedralise(boundary, mesh_settings, refine);
    build_patches(out.mesh, boundary, c, grading);
  }
  out.stats.seconds_tetgen = seconds_since(t0);
  validate_topology(out.mesh);

  // Step 3: the medium on the tets.
  t0 = Clock::now();
  out.medium_quantity = c.medium.quantity;
  if (c.medium.type == MediumSettings::Type::Homogeneous) {
    out.medium_times = {0.0};
    out.medium_frames = {std::vector<double>(out.mesh.num_tets(), c.medium.value)};
  } else if (!grids.empty()) {
    ProgressStep step(progress, "medium mapping (exact tet-cell overlap)", grids[0].frames.size());
    double integral_error = 0;
    for (std::size_t gi = 0; gi < grids.size(); ++gi) {
      MappingReport report;
      std::vector<std::vector<double>> frames = map_field_to_tets(out.mesh, grids[gi], &report);
      integral_error = std::max(integral_error, report.integral_rel_error);
      if (gi == 0) {
        out.medium_frames = std::move(frames);
      } else {
        for (std::size_t f = 0; f < frames.size(); ++f)
          for (std::size_t t = 0; t < frames[f].size(); ++t) out.medium_frames[f][t] += frames[f][t];
      }
      // With one grid, tets outside it are clear air; with several, each tet lies partly
      // outside most of them by construction, so only the single-grid case warns.
      if (grids.size() == 1 && report.tets_partly_outside > 0)
        spdlog::warn(
            "{} tets lie partly outside the medium grid (up to {:.1f} % of a tet's volume); that part counts "
            "as clear air",
            report.tets_partly_outside, 100 * report.max_uncovered_fraction);
    }
    out.medium_times = grids[0].times;
    std::ostringstream s;
    s << integral_error;
    out.provenance["medium_mapping_integral_rel_error"] = s.str();
  }
  out.stats.seconds_medium = seconds_since(t0);

  // Step 4: statistics and provenance.
  out.stats.fluid_volume_exact = boundary.exact_volume;
  out.stats.boundary_area_exact = boundary.exact_area;
  fill_mesh_statistics(out.mesh, out.stats);
  out.stats.seconds_total = seconds_since(t_start);
  out.provenance["case_file"] = fs::absolute(c.file).string();
  for (const auto& f : c.input_files()) out.provenance["hash:" + f.filename().string()] = file_hash(f);
  std::ostringstream settings;
  settings << "patch_size=" << ms.patch_size << " surface_edge=" << ms.surface_edge
           << " max_tet_volume=" << ms.max_tet_volume << " radius_edge_ratio=" << ms.radius_edge_ratio
           << " min_dihedral=" << ms.min_dihedral << " max_cell_tau=" << ms.max_cell_tau
           << " max_tau_jump=" << ms.max_tau_jump << " min_edge=" << ms.min_edge
           << " mass_extinction=" << ms.mass_extinction << " light_grading=" << ms.light_grading;
  out.provenance["mesh_settings"] = settings.str();
  out.provenance["stage_key"] = to_text(mesh_key(c));
  std::string lo;
  for (const auto& s : left_out) lo += (lo.empty() ? "" : "; ") + s;
  out.provenance["left_out"] = lo;
  for (const auto& s : left_out) spdlog::info("left out: {}", s);
  const auto& st = out.stats;
  spdlog::info("mesh: {} tets, {} points, {} boundary faces, {} patches", st.num_tets, st.num_points, st.num_boundary_faces,
               st.num_patches);
  spdlog::info("mesh: dihedral angles {:.2f}..{:.2f} deg, radius-edge ratio <= {:.3f}, tet volume {:.3g}..{:.3g} m^3",
               st.min_dihedral_deg, st.max_dihedral_deg, st.max_radius_edge_ratio, st.min_tet_volume, st.max_tet_volume);
  spdlog::info(
      "mesh: fluid volume {:.9g} m^3 (exact {:.9g}, rel. error {:.2e}); boundary area {:.9g} m^2 (rel. error {:.2e})",
      st.tet_volume_sum, st.fluid_volume_exact, st.volume_rel_error, st.boundary_area_sum, st.area_rel_error);
  spdlog::info("mesh: {:.2f} s (boundary {:.2f} s, TetGen + patches {:.2f} s, medium {:.2f} s)", st.seconds_total,
               st.seconds_geometry, st.seconds_tetgen, st.seconds_medium);
  return out;
}

StageKey mesh_key(const Case& c) {
  // The lights shape the walls when they grade them (light_grading.h).
  const bool graded = c.mesh.light_grading > 0 && !c.lights.empty();
  std::vector<std::string> unread{"title", "camera", "camera_path", "sensor", "solver", "output", "projection",
                                 "route", "area", "rules", "sign",  // issue 18: judged after the solve
                                 // the optics of soot and walls (the solver's; the mesh keeps names)
                                 "medium.albedo", "medium.asymmetry", "medium.temperature", "medium.optics",
                                 "material.*.reflectance", "material.*.luminance", "material.*.color",
                                 "material.*.texture", "material.*.emissivity", "material.*.temperature",
                                 "material.*.open_luminance"};
  if (!graded) unread.push_back("light");
  StageKey key = stated_keys(c, unread);
  std::vector<fs::path> files;
  for (const auto& g : c.geometry) files.push_back(g.file);
  if (!c.medium.file.empty()) files.push_back(c.medium.file);
  if (!c.fds.smv.empty()) files.push_back(c.fds.smv);
  if (graded)
    for (const auto& l : c.lights)
      if (!l.file.empty()) files.push_back(l.file);
  for (const fs::path& f : files) {
    const fs::path rel = f.lexically_relative(c.folder);
    key["file:" + (rel.empty() ? f : rel).generic_string()] = file_hash(f);
  }
  return key;
}

fs::path run_mesh_stage(const Case& c, const fs::path& out_dir, ProgressSink* progress,
                        const std::vector<GradingLight>& lights) {
  MeshFile m = build_mesh(c, progress, lights);
  const fs::path h5 = out_dir / "mesh.h5";
  refuse_overwrite_of_inputs(h5, c.input_files());
  {
    ProgressStep step(progress, "writing " + h5.string());
    write_mesh_file(out_dir, m, c.output.compression);
  }
  spdlog::info("wrote {} and {}", h5.string(), (out_dir / "mesh.xdmf").string());
  return h5;
}

}  // namespace vst::mesh
