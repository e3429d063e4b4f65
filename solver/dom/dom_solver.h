#pragma once
// Discrete-ordinates (DOM) solver on the tetrahedra: the collided field L_c of one frame
// (solver/transport/problem.h) by upwind finite-volume sweeps over an angular set, with
// scattering and diffuse wall reflection coupled in one Krylov-accelerated iteration.
// docs/dom.md describes the method, its validation and measured errors.
//
// Settings (DomSettings; case keys in [solver], docs/case-format.md):
// | field          | case key        | unit | default       | meaning                                        |
// |----------------|-----------------|------|---------------|------------------------------------------------|
// | quadrature     | quadrature      | -    | S8            | angular set (angular_set.h): S2..S16, T1..T20, |
// |                |                 |      |               | FVM<a>x<b>, FDS<n> (FDS100: FDS's 104 angles)  |
// | scheme         | scheme          | -    | Exponential   | Step or Exponential (sweep.h), both positive   |
// | sh_order       | sh_order        | -    | 3             | SH order of the stored collided source when the |
// |                |                 |      |               | phase function is anisotropic (0 if isotropic) |
// | acceleration   | acceleration    | -    | Gmres         | Gmres (Krylov on the sweep) or None (source    |
// |                |                 |      |               | iteration)                                     |
// | tolerance      | tolerance       | -    | 1e-6          | relative residual of (I - K) x = b; each band's |
// |                |                 |      |               | collided energy balance must also be within    |
// |                |                 |      |               | 10 x tolerance, else the solve goes on with a  |
// |                |                 |      |               | tighter residual (at most 3 times; metric      |
// |                |                 |      |               | balance_tightenings)                           |
// | max_iterations | max_iterations  | -    | 500           | most sweeps (operator applications)            |
// | krylov_restart | krylov_restart  | -    | 30            | GMRES restart length                           |
// | first_collision_shape | -        | -    | true          | give the first-collision source its anisotropic |
// |                |                 |      |               | shape (problem.h); false: isotropic S_1 / 4 pi |
// | mirror_materials | - (API only)  | -    | {}            | material indices whose patches reflect          |
// |                |                 |      |               | specularly (symmetry planes; axis-aligned only) |
// |                |                 |      |               | instead of diffusely: the plane-layer cases     |
//
// Unknowns of the iteration x = (scattering state, wall radiosity J per boundary face, mirror
// inflow values, lagged cycle faces); scattering state = G per tet (isotropic phase) or the
// angular field L_m per tet (anisotropic: in-scattering by the renormalised phase matrix,
// phase_matrix.h). One operator application K x = one sweep of every direction (OpenMP over
// directions; reductions in a fixed order, so results do not depend on the thread count).
// Walls emit J / H_in per boundary face, H_in = sum_{s.n<0} w |s . n| the discrete half-range
// moment, so the flux entering from each face is exactly J A whatever the angular set.
#include <vector>

#include "core/case.h"
#include "core/progress.h"
#include "solver/dom/sweep.h"
#include "solver/transport/problem.h"

namespace vst::dom {

// The case's [solver] acceleration, one enum, no mapping.
using Acceleration = vst::DomAcceleration;

struct DomSettings {
  QuadratureSpec quadrature;  // S8
  Scheme scheme = Scheme::Exponential;
  int sh_order = 3;
  Acceleration acceleration = Acceleration::Gmres;
  double tolerance = 1e-6;
  int max_iterations = 500;
  int krylov_restart = 30;
  bool first_collision_shape = true;
  std::vector<int> mirror_materials;
};

DomSettings dom_settings(const vst::SolverSettings& s);

// Throws vst::Error(Numerical) naming the tet, direction and band if a radiance comes out
// negative or not finite.
vst::transport::TransportResult solve_dom(const vst::transport::TransportProblem& problem, const DomSettings& settings,
                                          vst::ProgressSink* progress = nullptr);

}  // namespace vst::dom
