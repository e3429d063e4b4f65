#include "validation/fds_compare_solve.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "solver/dom/dom_solver.h"
#include "solver/optics/thermal.h"
#include "solver/zone/zone_solver.h"

namespace vst::validation::fds_compare {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Material& patch_material(const Case& c, const mesh::MeshFile& file, std::size_t p) {
  const mesh::Patch& mp = file.mesh.patches[p];
  if (mp.material < 0 || std::size_t(mp.material) >= file.material_names.size())
    throw Error(ErrorCategory::Internal, "mesh patch " + std::to_string(p) + " has no material name");
  const int mi = c.material_index(file.material_names[std::size_t(mp.material)]);
  if (mi < 0)
    throw Error(ErrorCategory::CaseFile,
                "the mesh names material '" + file.material_names[std::size_t(mp.material)] + "', which the case lacks",
                {c.file.string()});
  return c.materials[std::size_t(mi)];
}

}  // namespace

FrameFields map_frame(const FdsRadiation& f, const TetSamples& samples, const std::vector<FaceMatch>& faces,
                      const mesh::MeshFile& file, const Case& c, std::size_t frame) {
  const mesh::TetMesh& m = file.mesh;
  FrameFields out;
  out.time = f.times[frame];
  // Gas: <kappa>, <kappa T^4> (the emitted power density), <G> over each tet's samples.
  std::vector<double> kT4(f.num_cells()), T4(f.num_cells());
  for (std::size_t i = 0; i < kT4.size(); ++i) {
    const double T = f.temperature[frame][i];
    T4[i] = T * T * T * T;
    kT4[i] = f.kappa[frame][i] * T4[i];
  }
  out.kappa = tet_average(f, samples, f.kappa[frame]);
  out.G_fds = tet_average(f, samples, f.G[frame]);
  const std::vector<double> kT4_tet = tet_average(f, samples, kT4), T4_tet = tet_average(f, samples, T4);
  out.temperature.resize(m.num_tets());
  out.emission.resize(m.num_tets());
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    out.temperature[t] = std::pow(out.kappa[t] > 0 ? kT4_tet[t] / out.kappa[t] : T4_tet[t], 0.25);
    out.emission[t] = optics::kStefanBoltzmann * kT4_tet[t] / std::numbers::pi;
  }
  const std::vector<double> scale = flame_correction(f, frame, out.flame_C, out.flame_cells);
  if (!scale.empty()) {
    for (std::size_t i = 0; i < kT4.size(); ++i) kT4[i] *= scale[i];
    const std::vector<double> kT4_fc = tet_average(f, samples, kT4);
    out.emission_fc.resize(m.num_tets());
    for (std::size_t t = 0; t < m.num_tets(); ++t)
      out.emission_fc[t] = optics::kStefanBoltzmann * kT4_fc[t] / std::numbers::pi;
  }
  // Walls: area averages over each patch's faces of T_w^4 and q_inc (boundary-file frames of
  // this slice time).
  const std::size_t np = m.patches.size();
  std::vector<double> T4A(np, 0.0), qA(np, 0.0), A(np, 0.0), Aq(np, 0.0);
  out.face_q_inc_fds.assign(m.boundary_faces.size(), kNaN);
  const std::size_t wf = f.wall_frame[frame], qf = f.flux_frame[frame];
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const std::size_t p = std::size_t(m.boundary_face_patch[b]);
    const Material& mat = patch_material(c, file, p);
    if (mat.open) continue;
    const double a = m.boundary_face_area(b);
    double Tw = mat.temperature;
    if (faces[b].fds_patch >= 0) {
      Tw = boundary_value(f, f.wall_temperature, wf, faces[b].fds_patch, faces[b].point) + kCelsiusToKelvin;
      const int qp = find_boundary_patch(f, f.incident_flux, faces[b].point, m.boundary_face_normal(b));
      if (qp >= 0) {
        const double q = 1e3 * boundary_value(f, f.incident_flux, qf, qp, faces[b].point);
        out.face_q_inc_fds[b] = q;
        qA[p] += q * a;
        Aq[p] += a;
      }
    } else {
      ++out.fallback_faces;
    }
    T4A[p] += Tw * Tw * Tw * Tw * a;
    A[p] += a;
  }
  out.wall_temperature.assign(np, kNaN);
  out.q_inc_fds.assign(np, kNaN);
  for (std::size_t p = 0; p < np; ++p) {
    if (A[p] > 0) out.wall_temperature[p] = std::pow(T4A[p] / A[p], 0.25);
    if (Aq[p] > 0) out.q_inc_fds[p] = qA[p] / Aq[p];
  }
  return out;
}

FrameTransport::FrameTransport(const Case& c, const mesh::MeshFile& file, const mesh::TetWalker& walker,
                               const FrameFields& fields, bool flame_corrected)
    : medium(1, fields.kappa, std::vector<double>(fields.kappa.size(), 0.0), {optics::PhaseFunction{}},
             flame_corrected ? fields.emission_fc : fields.emission) {
  if (flame_corrected && fields.emission_fc.empty())
    throw Error(ErrorCategory::InputFile,
                "FDS's flame correction needs the run's HRRPUV SMOKE3D output and its "
                "radiative fraction (CHID.out): the run lacks them");
  problem.mesh = &file.mesh;
  problem.walker = &walker;
  problem.medium = &medium;
  problem.num_bands = 1;
  problem.time = fields.time;
  const std::size_t np = file.mesh.patches.size();
  problem.reflectance.assign(np, 0.0);
  problem.exitance.assign(np, 0.0);
  problem.open.assign(np, 0);
  const double ambient = optics::kStefanBoltzmann * std::pow(kAmbientTemperature, 4);
  for (std::size_t p = 0; p < np; ++p) {
    const Material& mat = patch_material(c, file, p);
    if (mat.open) {
      // FDS's OPEN boundary: the intensity entering is the ambient blackbody sigma T_inf^4 / pi.
      problem.open[p] = 1;
      problem.exitance[p] = ambient;
      continue;
    }
    const double Tw = std::isfinite(fields.wall_temperature[p]) ? fields.wall_temperature[p] : mat.temperature;
    problem.reflectance[p] = 1.0 - mat.emissivity;
    problem.exitance[p] = mat.emissivity * optics::kStefanBoltzmann * std::pow(Tw, 4);
  }
  problem.validate();
}

bool flame_corrected(const std::string& method) { return method.size() > 3 && method.ends_with("_fc"); }

namespace {
std::string base_method(const std::string& method) {
  return flame_corrected(method) ? method.substr(0, method.size() - 3) : method;
}
}  // namespace

bool known_method(const std::string& method) {
  const std::string m = base_method(method);
  return m == "zone" || m == "dom" || m == "dom_fds";
}

MethodResult solve_method(const std::string& name, const Case& c, const transport::TransportProblem& p) {
  MethodResult r;
  r.method = name;
  const std::string method = base_method(name);
  const auto t0 = std::chrono::steady_clock::now();
  transport::TransportResult tr;
  char buf[256];
  if (method == "zone") {
    const zone::ZoneSettings s = zone::zone_settings(c.solver);
    std::snprintf(buf, sizeof buf, "zone_size %.3g m, %d rays per zone, tolerance %.0e", s.zone_size, s.rays_per_zone,
                  s.tolerance);
    tr = zone::solve_zone(p, s);
  } else if (method == "dom" || method == "dom_fds") {
    dom::DomSettings s = dom::dom_settings(c.solver);
    if (method == "dom_fds") {
      s.quadrature = parse_quadrature("FDS104");
      s.scheme = dom::Scheme::Step;
    }
    std::snprintf(buf, sizeof buf, "%s, %s scheme, tolerance %.0e", to_string(s.quadrature).c_str(), to_string(s.scheme),
                  s.tolerance);
    tr = dom::solve_dom(p, s);
  } else {
    throw Error(ErrorCategory::Usage,
                "unknown comparison method '" + name + "': expected zone, dom or dom_fds, each optionally with _fc");
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.settings = std::string(buf) + (flame_corrected(name) ? "; FDS's flame-zone emission correction" : "");
  r.G = tr.frame.tet_fluence;
  r.q_inc = tr.frame.patch_irradiance;
  r.balance = tr.balance.rel_error;
  r.residual = tr.residual;
  r.iterations = tr.iterations;
  r.converged = tr.converged;
  return r;
}

}  // namespace vst::validation::fds_compare
