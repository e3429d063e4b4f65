#include "solver/dom/dom_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Dense>  // serial (EIGEN_DONT_PARALLELIZE, CMakeLists.txt): fixed-size row chunks below
#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/parallel.h"
#include "solver/dom/angular_set.h"
#include "solver/dom/krylov.h"
#include "solver/dom/phase_matrix.h"
#include "solver/solution.h"

namespace vst::dom {

DomSettings dom_settings(const vst::SolverSettings& s) {
  DomSettings d;
  d.quadrature = s.quadrature;
  d.scheme = s.scheme;
  d.sh_order = s.sh_order;
  d.acceleration = s.acceleration;
  d.tolerance = s.tolerance;
  d.max_iterations = s.max_iterations;
  d.krylov_restart = s.krylov_restart;
  return d;
}

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFourPi = 4 * std::numbers::pi;

// What all bands share: geometry, angles, sweep orders, boundary bookkeeping.
struct Context {
  Context(const transport::TransportProblem& p, const DomSettings& s)
      : problem(p), settings(s), geo(*p.mesh), q(make_angular_set(s.quadrature)) {
    const std::size_t M = q.size(), nbf = geo.num_boundary_faces();
    orders.resize(M);
    parallel_for(0, std::int64_t(M), Schedule::dynamic(1),
                 [&](std::int64_t m) { orders[std::size_t(m)] = sweep_order(geo, q.dir[std::size_t(m)]); });
    lag_offset.assign(M + 1, 0);
    for (std::size_t m = 0; m < M; ++m) lag_offset[m + 1] = lag_offset[m] + orders[m].lagged.size();
    // Discrete half-range moments per boundary face (wall emission renormalisation).
    h_in.assign(nbf, 0.0);
    for (std::size_t b = 0; b < nbf; ++b)
      for (std::size_t m = 0; m < M; ++m) {
        const double a = face_flux(q.dir[m], geo.boundary_normal[b]);
        if (a < 0) h_in[b] += q.w[m] * -a;
      }
    // Mirror faces and the ordinate reflected about each axis.
    const auto& mesh = *p.mesh;
    for (std::size_t b = 0; b < nbf; ++b) {
      const int mat = mesh.patches[std::size_t(mesh.boundary_face_patch[b])].material;
      if (std::find(s.mirror_materials.begin(), s.mirror_materials.end(), mat) == s.mirror_materials.end()) continue;
      const glm::dvec3 n = geo.boundary_normal[b];
      int axis = -1;
      for (int a = 0; a < 3; ++a)
        if (std::abs(n[a]) > 1 - 1e-9) axis = a;
      if (axis < 0)
        throw Error(ErrorCategory::CaseFile,
                    "DOM: a mirror boundary face is not axis-aligned (boundary face " + std::to_string(b) + ")");
      mirror_face.push_back(b);
      mirror_axis.push_back(axis);
    }
    if (!mirror_face.empty()) {
      reflect.assign(3, std::vector<int>(M, -1));
      for (int a = 0; a < 3; ++a)
        for (std::size_t m = 0; m < M; ++m) {
          glm::dvec3 r = q.dir[m];
          r[a] = -r[a];
          for (std::size_t k = 0; k < M; ++k)
            if (glm::length(q.dir[k] - r) < 1e-9) reflect[std::size_t(a)][m] = int(k);
          require(reflect[std::size_t(a)][m] >= 0, "DOM: angular set not symmetric about an axis plane");
        }
    }
    for (std::size_t b = 0; b < nbf; ++b) face_is_mirror.push_back(0);
    for (std::size_t b : mirror_face) face_is_mirror[b] = 1;
  }

  const transport::TransportProblem& problem;
  const DomSettings& settings;
  SweepGeometry geo;
  AngularSet q;
  std::vector<SweepOrder> orders;
  std::vector<std::size_t> lag_offset;
  std::vector<double> h_in;
  std::vector<std::size_t> mirror_face;
  std::vector<int> mirror_axis;
  std::vector<char> face_is_mirror;
  std::vector<std::vector<int>> reflect;
};

// One band's fixed-point map x -> K x (+ b): one sweep of every direction.
class BandSystem {
public:
  BandSystem(const Context& c, int band) : c_(c), band_(band) {
    const auto& p = c.problem;
    const std::size_t T = c.geo.num_tets(), M = c.q.size(), nbf = c.geo.num_boundary_faces();
    const int nb = p.num_bands;
    beta_.assign(T, 0.0);
    sigma_.assign(T, 0.0);
    emis_.assign(T, 0.0);
    s1iso_.assign(T, 0.0);
    s1col_.assign(T, 0.0);
    qhat_.assign(T, glm::dvec3(0));
    scatters_ = false;
    for (std::size_t t = 0; t < T; ++t) {
      beta_[t] = p.medium->extinction(std::int32_t(t), band);
      sigma_[t] = p.medium->sigma_s(std::int32_t(t), band);
      emis_[t] = p.medium->emission(std::int32_t(t), band);
      scatters_ = scatters_ || sigma_[t] > 0;
    }
    const auto& phase = p.medium->is_vacuum() ? iso_phase_ : p.medium->phase(band);
    isotropic_ = phase.isotropic();
    if (p.has_tet_direct()) {
      for (std::size_t t = 0; t < T; ++t) {
        const double S1 = p.tet_direct.source(t, band), G = p.tet_direct.fluence(t, band);
        const std::size_t k = (t * std::size_t(nb) + std::size_t(band)) * 3;
        const glm::dvec3 qd{p.tet_direct.flux[k], p.tet_direct.flux[k + 1], p.tet_direct.flux[k + 2]};
        const double f = (!isotropic_ && c.settings.first_collision_shape && G > 0 && glm::length(qd) > 0)
            ? std::clamp(glm::length(qd) / G, 0.0, 1.0)
            : 0.0;
        s1iso_[t] = S1 * (1 - f) / kFourPi;
        if (f > 0) {
          qhat_[t] = glm::normalize(qd);
          double norm = 0;  // discrete normalisation: sum_m w_m p(s_m . q^) = 1 conserves S_1
          for (std::size_t m = 0; m < M; ++m) norm += c.q.w[m] * phase.eval(glm::dot(c.q.dir[m], qhat_[t]));
          s1col_[t] = S1 * f / norm;
        }
      }
    }
    phase_ = &phase;
    rho_.assign(nbf, 0.0);
    jext_.assign(nbf, 0.0);
    reflects_ = !c.mirror_face.empty();
    for (std::size_t b = 0; b < nbf; ++b) {
      const std::size_t patch = std::size_t(p.mesh->boundary_face_patch[b]);
      const std::size_t k = patch * std::size_t(nb) + std::size_t(band);
      if (c.face_is_mirror[b]) {
        if (p.reflectance[k] != 1.0 || p.exitance[k] != 0.0)
          throw Error(ErrorCategory::CaseFile, "DOM: a mirror patch must have reflectance 1 and no exitance");
        continue;
      }
      rho_[b] = p.reflectance[k];
      jext_[b] = p.exitance[k] + (p.has_patch_direct() ? rho_[b] * p.patch_direct.irradiance(patch, band) : 0.0);
      reflects_ = reflects_ || rho_[b] > 0;
    }
    if (scatters_ && !isotropic_) pm_ = make_phase_matrix(c.q, phase);
    // Layout of x.
    scat_size_ = !scatters_ ? 0 : isotropic_ ? T : T * M;
    j_off_ = scat_size_;
    j_size_ = reflects_ ? nbf : 0;
    mir_off_ = j_off_ + j_size_;
    mir_size_ = c.mirror_face.size() * M;
    lag_off_ = mir_off_ + mir_size_;
    size_ = lag_off_ + c.lag_offset.back();
    psi_.assign(T * M, 0.0);
    bout_.assign(nbf * M, 0.0);
    E_.assign(nbf, 0.0);
  }

  std::size_t size() const { return size_; }
  bool scatters() const { return scatters_; }
  bool isotropic() const { return isotropic_; }
  bool reflects() const { return reflects_; }
  const PhaseMatrix& phase_matrix() const { return pm_; }
  const std::vector<double>& psi() const { return psi_; }
  const std::vector<double>& irradiance() const { return E_; }
  std::size_t updates() const { return updates_; }
  int sweeps() const { return sweeps_; }

  // y = K x (+ b if external). x and y sized size().
  void apply(const std::vector<double>& x, bool external, std::vector<double>& y) {
    const std::size_t T = c_.geo.num_tets(), M = c_.q.size(), nbf = c_.geo.num_boundary_faces();
    // Step 1: the in-scattering source of the state.
    std::vector<double> scat;
    if (scatters_ && !isotropic_) {
      scat.assign(T * M, 0.0);
      Eigen::Map<const Eigen::MatrixXd> Psi(x.data(), Eigen::Index(T), Eigen::Index(M));
      Eigen::Map<const Eigen::MatrixXd> PT(pm_.P.data(), Eigen::Index(M), Eigen::Index(M));  // PT(j, i) = P_ij
      Eigen::Map<Eigen::MatrixXd> S(scat.data(), Eigen::Index(T), Eigen::Index(M));
      constexpr std::size_t kRows = 256;
      const std::size_t chunks = (T + kRows - 1) / kRows;
      // Eigen's product may allocate its blocking buffers (std::bad_alloc).
      parallel_for(0, std::int64_t(chunks), Schedule::static_blocks(), [&](std::int64_t chi) {
        const std::size_t ch = std::size_t(chi);
        const Eigen::Index r0 = Eigen::Index(ch * kRows), n = Eigen::Index(std::min(kRows, T - ch * kRows));
        S.middleRows(r0, n).noalias() = Psi.middleRows(r0, n) * PT;
      });
    }
    // Step 2: sweep every direction.
    std::size_t updates = 0;
    ExceptionCapture capture;  // per-thread buffers and sweeps may throw (bad_alloc, require)
#pragma omp parallel reduction(+ : updates)
    {
      std::vector<double> src, face, bin;
      capture.run([&] {
        src.resize(T);
        face.resize(T);
        bin.resize(nbf);
      });
#pragma omp for schedule(dynamic, 1)
      for (std::size_t m = 0; m < M; ++m)
        capture.run(std::int64_t(m), [&] {
          const glm::dvec3 s = c_.q.dir[m];
          for (std::size_t t = 0; t < T; ++t) {
            double v = 0;
            if (scatters_) v = sigma_[t] * (isotropic_ ? x[t] / kFourPi : scat[m * T + t]);
            if (external) {
              v += emis_[t] + s1iso_[t];
              if (s1col_[t] > 0) v += s1col_[t] * phase_->eval(glm::dot(s, qhat_[t]));
            }
            src[t] = v;
          }
          // Diffuse walls emit J / H_in (the flux entering is exactly J A); J is an unknown where
          // walls reflect, else the fixed exitance.
          for (std::size_t b = 0; b < nbf; ++b)
            bin[b] = c_.face_is_mirror[b] ? 0.0
                : reflects_               ? x[j_off_ + b] / c_.h_in[b]
                : external                ? jext_[b] / c_.h_in[b]
                                          : 0.0;
          for (std::size_t k = 0; k < c_.mirror_face.size(); ++k) bin[c_.mirror_face[k]] = x[mir_off_ + k * M + m];
          updates += sweep_direction(c_.geo, c_.orders[m], c_.settings.scheme, s, src.data(), beta_.data(), bin.data(),
                                     x.data() + lag_off_ + c_.lag_offset[m], psi_.data() + m * T, face.data(),
                                     bout_.data() + m * nbf, y.data() + lag_off_ + c_.lag_offset[m]);
        });
    }
    capture.rethrow();
    updates_ += updates;
    ++sweeps_;
    // Step 3: reductions in a fixed order (independent of the thread count).
    if (scatters_ && isotropic_) {
      // Bare pragma: arithmetic on preallocated arrays only, nothing in it can throw.
#pragma omp parallel for schedule(static)
      for (std::size_t t = 0; t < T; ++t) {
        double G = 0;
        for (std::size_t m = 0; m < M; ++m) G += c_.q.w[m] * psi_[m * T + t];
        y[t] = G;
      }
    } else if (scatters_) {
      std::copy(psi_.begin(), psi_.end(), y.begin());
    }
    // Bare pragma: arithmetic on preallocated arrays only, nothing in it can throw.
#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < nbf; ++b) {
      double E = 0;
      for (std::size_t m = 0; m < M; ++m) {
        const double a = face_flux(c_.q.dir[m], c_.geo.boundary_normal[b]);
        if (a > 0) E += c_.q.w[m] * a * bout_[m * nbf + b];
      }
      E_[b] = E;
    }
    if (reflects_)
      for (std::size_t b = 0; b < nbf; ++b)
        y[j_off_ + b] = c_.face_is_mirror[b] ? 0.0 : rho_[b] * E_[b] + (external ? jext_[b] : 0.0);
    for (std::size_t k = 0; k < c_.mirror_face.size(); ++k) {
      const std::size_t b = c_.mirror_face[k];
      const auto& refl = c_.reflect[std::size_t(c_.mirror_axis[k])];
      for (std::size_t m = 0; m < M; ++m) {
        const double a = face_flux(c_.q.dir[m], c_.geo.boundary_normal[b]);
        y[mir_off_ + k * M + m] = a < 0 ? bout_[std::size_t(refl[m]) * nbf + b] : 0.0;
      }
    }
  }

private:
  const Context& c_;
  int band_;
  optics::PhaseFunction iso_phase_;
  const optics::PhaseFunction* phase_ = nullptr;
  std::vector<double> beta_, sigma_, emis_, s1iso_, s1col_, rho_, jext_;
  std::vector<glm::dvec3> qhat_;
  bool scatters_ = false, isotropic_ = true, reflects_ = false;
  PhaseMatrix pm_;
  std::size_t scat_size_ = 0, j_off_ = 0, j_size_ = 0, mir_off_ = 0, mir_size_ = 0, lag_off_ = 0, size_ = 0;
  std::vector<double> psi_, bout_, E_;
  std::size_t updates_ = 0;
  int sweeps_ = 0;
};

// ---- the driver's phases, in the order solve_dom runs them ---------------------------------

bool any_anisotropic(const transport::TransportProblem& p) {
  bool any_aniso = false;
  for (int b = 0; b < p.num_bands && !p.medium->is_vacuum(); ++b) any_aniso = any_aniso || !p.medium->phase(b).isotropic();
  return any_aniso;
}

// Phase 1, set up: the stored SH order (anisotropic scattering in any band needs the
// expansion, isotropic stores order 0) and zeroed collided fields of the frame.
transport::TransportResult empty_result(const transport::TransportProblem& p, const DomSettings& s, const Context& c) {
  const std::size_t T = c.geo.num_tets(), np = p.num_patches();
  const int nb = p.num_bands;
  transport::TransportResult r;
  r.sh_order = any_anisotropic(p) ? s.sh_order : 0;
  const int K = (r.sh_order + 1) * (r.sh_order + 1);
  auto& f = r.frame;
  f.time = p.time;
  f.patch_radiance.assign(np * std::size_t(nb), 0.0);
  f.patch_irradiance.assign(np * std::size_t(nb), 0.0);
  f.tet_source.assign(T * std::size_t(nb) * std::size_t(K), 0.0);
  f.tet_fluence.assign(T * std::size_t(nb), 0.0);
  f.tet_flux.assign(T * std::size_t(nb) * 3, 0.0);
  r.converged = true;
  return r;
}

// SH values of the ordinates, [m * K + k]: project the angular field onto the stored source.
std::vector<double> sh_table(const Context& c, int sh_order) {
  const std::size_t M = c.q.size(), K = std::size_t((sh_order + 1) * (sh_order + 1));
  std::vector<double> Y(M * K);
  for (std::size_t m = 0; m < M; ++m) solver::real_sh(sh_order, c.q.dir[m], Y.data() + m * K);
  return Y;
}

// What every band reports and the driver sums up for the metrics and left-out notes.
struct Totals {
  std::size_t updates = 0, sweeps = 0;  // cell-direction updates and operator applications so far
  bool any_scatter = false, any_reflect = false;
  double max_energy_err = 0, max_asym_err = 0, max_raw_asym = 0;  // of the phase matrices
  int tightenings = 0;  // most balance-driven tolerance tightenings of a band (phase 5)
};

// The phase matrix's normalisation errors go into the metrics; a failed asymmetry
// renormalisation is said, since the band then keeps only energy.
void note_phase_matrix(const BandSystem& sys, int band, Totals& tot, transport::TransportResult& r) {
  tot.any_scatter = tot.any_scatter || sys.scatters();
  tot.any_reflect = tot.any_reflect || sys.reflects();
  if (!sys.scatters() || sys.isotropic()) return;
  tot.max_energy_err = std::max(tot.max_energy_err, sys.phase_matrix().energy_error);
  tot.max_asym_err = std::max(tot.max_asym_err, sys.phase_matrix().asymmetry_error);
  tot.max_raw_asym = std::max(tot.max_raw_asym, sys.phase_matrix().raw_asymmetry_error);
  if (!sys.phase_matrix().asymmetry_conserved)
    r.left_out.push_back("band " + std::to_string(band) +
                         ": phase-matrix asymmetry renormalisation did not converge; energy-only normalisation used");
}

// Where one band's iteration stands.
struct BandIteration {
  int iterations = 0;   // operator applications (sweeps) of this band
  double residual = 0;  // relative residual of (I - K) x = b
  bool converged = true;
};

// Phase 3, iterate: solves (I - K) x = b to `tolerance`, continuing from the x of an earlier
// attempt, by GMRES on the sweep or by plain source iteration; stops at max_iterations. A
// tightening (attempt > 0) that runs out of sweeps still meets the user's tolerance.
void iterate(BandSystem& sys, const DomSettings& s, const std::vector<double>& bvec, double tolerance, int attempt,
             std::size_t sweeps_before, ProgressStep& step, std::vector<double>& x, std::vector<double>& y,
             BandIteration& it) {
  const std::size_t n = sys.size();
  if (s.acceleration == Acceleration::Gmres) {
    LinearOperator A = [&](const std::vector<double>& in, std::vector<double>& out) {
      sys.apply(in, false, out);
      for (std::size_t i = 0; i < n; ++i) out[i] = in[i] - out[i];
    };
    const int done = it.iterations;
    const auto kr = gmres(A, bvec, x, s.krylov_restart, std::max(1, s.max_iterations - done), tolerance,
                          [&](int a) { step.advance(sweeps_before + std::size_t(done + a)); });
    it.iterations += kr.applications + (attempt == 0 ? 1 : 0);
    it.residual = kr.residual;
    it.converged = kr.converged || (attempt > 0 && kr.residual <= s.tolerance);
  } else {
    const double bn = norm(bvec);
    if (attempt == 0) {
      x = bvec;
      it.iterations = 1;
    }
    while (true) {
      sys.apply(x, true, y);
      ++it.iterations;
      double d = 0;
      for (std::size_t i = 0; i < n; ++i) d += (y[i] - x[i]) * (y[i] - x[i]);
      it.residual = bn > 0 ? std::sqrt(d) / bn : 0.0;
      x.swap(y);
      step.advance(sweeps_before + std::size_t(it.iterations));
      if (it.residual <= tolerance) break;
      if (it.iterations >= s.max_iterations) {
        it.converged = attempt > 0 && it.residual <= s.tolerance;
        break;
      }
    }
  }
  // A converged x is non-negative up to the tolerance; clamp so the output sweep is positive.
  for (double& v : x) v = std::max(v, 0.0);
}

// Every ordinate's radiance of the final sweep must be finite and non-negative: a failure
// names tet, direction and band instead of reaching an image.
void check_positive(const Context& c, const std::vector<double>& psi, int band) {
  const std::size_t T = c.geo.num_tets(), M = c.q.size();
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t t = 0; t < T; ++t) {
      const double v = psi[m * T + t];
      if (!std::isfinite(v) || v < 0) {
        std::ostringstream os;
        os << "DOM: radiance " << v << " in tet " << t << ", direction " << m << " (" << c.q.dir[m].x << ", " << c.q.dir[m].y
           << ", " << c.q.dir[m].z << "), band " << band;
        throw Error(ErrorCategory::Numerical, os.str());
      }
    }
}

// Phase 4, store: one band's G, q and SH source per tet (c_k = sigma_s chi_l L_k, plus the
// emission in c_0) and its wall irradiance and indirect radiance per patch, from the
// angular field psi of the final sweep.
void store_band(const transport::TransportProblem& p, const Context& c, const BandSystem& sys, int band, int sh_order,
                const std::vector<double>& Y, solver::FrameSolution& f) {
  const std::size_t T = c.geo.num_tets(), M = c.q.size(), nbf = c.geo.num_boundary_faces(), np = p.num_patches();
  const int nb = p.num_bands;
  const int K = (sh_order + 1) * (sh_order + 1);
  const auto& psi = sys.psi();
  const optics::PhaseFunction iso;
  const auto& phase = p.medium->is_vacuum() ? iso : p.medium->phase(band);
  std::vector<double> chi(std::size_t(sh_order) + 1);
  for (int l = 0; l <= sh_order; ++l) chi[std::size_t(l)] = phase.legendre_moment(l);
  parallel_for(0, std::int64_t(T), Schedule::static_blocks(), [&](std::int64_t ti) {  // L allocates
    const std::size_t t = std::size_t(ti);
    double G = 0;
    glm::dvec3 q(0);
    std::vector<double> L(std::size_t(K), 0.0);
    for (std::size_t m = 0; m < M; ++m) {
      const double wl = c.q.w[m] * psi[m * T + t];
      G += wl;
      q += wl * c.q.dir[m];
      for (int k = 0; k < K; ++k) L[std::size_t(k)] += wl * Y[m * std::size_t(K) + std::size_t(k)];
    }
    const std::size_t i = t * std::size_t(nb) + std::size_t(band);
    f.tet_fluence[i] = G;
    for (int a = 0; a < 3; ++a) f.tet_flux[i * 3 + std::size_t(a)] = q[a];
    const double sig = p.medium->sigma_s(std::int32_t(t), band);
    for (int l = 0, k = 0; l <= sh_order; ++l)
      for (int mm = -l; mm <= l; ++mm, ++k)
        f.tet_source[i * std::size_t(K) + std::size_t(k)] = sig * chi[std::size_t(l)] * L[std::size_t(k)];
    f.tet_source[i * std::size_t(K)] += std::sqrt(kFourPi) * p.medium->emission(std::int32_t(t), band);
  });
  const auto& E = sys.irradiance();
  for (std::size_t i = 0; i < np; ++i) f.patch_irradiance[i * std::size_t(nb) + std::size_t(band)] = 0;
  for (std::size_t b = 0; b < nbf; ++b) {
    const std::size_t patch = std::size_t(p.mesh->boundary_face_patch[b]);
    f.patch_irradiance[patch * std::size_t(nb) + std::size_t(band)] += E[b] * c.geo.area_norm[b];
  }
  for (std::size_t i = 0; i < np; ++i) {
    const std::size_t k = i * std::size_t(nb) + std::size_t(band);
    f.patch_irradiance[k] /= std::max(p.mesh->patches[i].area, 1e-300);
    f.patch_radiance[k] = p.reflectance[k] * f.patch_irradiance[k] / kPi;
  }
}

// The collided energy balance each band is held to, as a multiple of the residual tolerance.
constexpr double kBalanceFactor = 10;

// Phases 2 to 5 for one band: its system, iterate, store, and the balance check. A small
// residual need not mean a small energy error: near-conservative scattering makes (I - K)
// ill-conditioned (the error is ~ residual / (1 - spectral radius)). So after each solve the
// band's collided balance is checked, and if it exceeds 10 x tolerance the iteration goes on
// from x with a tighter residual tolerance (at most kMaxTightenings).
BandIteration solve_band(const Context& c, int band, int sh_order, const std::vector<double>& Y, ProgressStep& step,
                         Totals& tot, transport::TransportResult& r) {
  const transport::TransportProblem& p = c.problem;
  const DomSettings& s = c.settings;
  BandSystem sys(c, band);
  note_phase_matrix(sys, band, tot, r);
  const std::size_t n = sys.size();
  std::vector<double> x(n, 0.0), bvec(n, 0.0), y(n, 0.0);
  BandIteration it;
  if (n > 0) sys.apply(x, true, bvec);  // b = F(0)
  constexpr int kMaxTightenings = 3;
  const double balance_target = kBalanceFactor * s.tolerance;
  double tolerance = s.tolerance;
  for (int attempt = 0;; ++attempt) {
    if (n > 0) iterate(sys, s, bvec, tolerance, attempt, tot.sweeps, step, x, y, it);
    // The field of the solution, with the positivity check.
    y.assign(n, 0.0);
    sys.apply(x, true, y);
    ++it.iterations;
    check_positive(c, sys.psi(), band);
    store_band(p, c, sys, band, sh_order, Y, r.frame);
    // Phase 5, balance check (above).
    const double balance = transport::band_balance_error(p, r.frame, band);
    if (n == 0 || !it.converged || balance <= balance_target || attempt == kMaxTightenings ||
        it.iterations >= s.max_iterations)
      break;
    tolerance *= std::clamp(0.3 * balance_target / balance, 1e-3, 0.3);
    tot.tightenings = std::max(tot.tightenings, attempt + 1);
  }
  tot.updates += sys.updates();
  tot.sweeps += std::size_t(sys.sweeps());
  return it;
}

// Phase 6, report: what the scene did not need and the solver's figures (docs/dom.md).
void report(const transport::TransportProblem& p, const Context& c, const Totals& tot, double seconds,
            transport::TransportResult& r) {
  const std::size_t T = c.geo.num_tets(), M = c.q.size();
  if (!tot.any_scatter) r.left_out.push_back("no scattering: no iteration on the gas source");
  if (!tot.any_reflect && c.mirror_face.empty())
    r.left_out.push_back("black walls: no wall-radiosity unknowns (exitance enters as a fixed boundary value)");
  if (!any_anisotropic(p)) r.left_out.push_back("isotropic phase function: tet_source stored at SH order 0");
  if (!p.has_tet_direct()) r.left_out.push_back("no first-collision source (no light of the direct engine)");
  std::size_t lagged = c.lag_offset.back();
  r.metrics = {{"angles", double(M)},
               {"cells", double(T)},
               {"sweeps", double(tot.sweeps)},
               {"cycles_broken", double(lagged)},
               {"seconds", seconds},
               {"cell_direction_updates", double(tot.updates)},
               {"cell_direction_updates_per_s", seconds > 0 ? double(tot.updates) / seconds : 0.0},
               {"phase_energy_error", tot.max_energy_err},
               {"phase_asymmetry_error", tot.max_asym_err},
               {"phase_raw_asymmetry_error", tot.max_raw_asym},
               {"balance_tightenings", double(tot.tightenings)}};
}

}  // namespace

transport::TransportResult solve_dom(const transport::TransportProblem& p, const DomSettings& s,
                                     vst::ProgressSink* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  p.validate();
  require(s.sh_order >= 0 && s.sh_order <= 16, "solve_dom: sh_order outside 0..16");
  // Phase 1, set up ordinates: the angular set, sweep orders, wall moments, mirror pairs.
  Context c(p, s);
  transport::TransportResult r = empty_result(p, s, c);
  const std::vector<double> Y = sh_table(c, r.sh_order);

  ProgressStep step(progress, "DOM sweeps (" + c.q.name + ", " + std::to_string(c.q.size()) + " directions)", 0);
  Totals tot;
  r.tolerance = s.tolerance;
  r.balance_limit = kBalanceFactor * s.tolerance;
  for (int band = 0; band < p.num_bands; ++band) {
    const BandIteration it = solve_band(c, band, r.sh_order, Y, step, tot, r);
    r.bands.push_back({it.iterations, it.residual, it.converged});
    r.iterations = std::max(r.iterations, it.iterations);
    r.residual = std::max(r.residual, it.residual);
    r.converged = r.converged && it.converged;
  }
  transport::compute_energy_balance(p, r);
  report(p, c, tot, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), r);
  return r;
}

}  // namespace vst::dom
