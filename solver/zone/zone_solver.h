#pragma once
// Hottel's zone method for the collided light of one frame (Hottel & Sarofim, Radiative
// Transfer, 1967, ch. 14; Modest, Radiative Heat Transfer, 3rd ed., ch. 18): surface zones are
// the patches, gas zones clusters of tets (zones.h); direct exchange areas by ray shooting with
// exact transmittance (exchange.h), smoothed to reciprocity and conservation (smoothing.h); one
// linear system per band for wall radiosities J and gas radiosities J_g with diffuse walls and
// isotropic scattering (radiosity.h); then a per-tet gather for G, q and the source.
//
// ZoneSettings ([solver] keys of the case where named):
// | field           | unit | default | meaning                                                   |
// |-----------------|------|---------|-----------------------------------------------------------|
// | zone_size       | m    | 0.5     | solver.zone_size: edge of the cells that group tets into  |
// |                 |      |         | gas zones                                                 |
// | rays_per_zone   | -    | 2000    | solver.rays_per_zone: rays shot from every zone           |
// | tolerance       | -    | 1e-6    | solver.tolerance: relative residual of the linear solve   |
// | max_iterations  | -    | 500     | solver.max_iterations: iterative solver cap (reached:     |
// |                 |      |         | converged = false)                                        |
// | seed            | -    | 1       | solver.seed: base of the per-zone sample shifts           |
// | dense_threshold | -    | 4000    | unknowns up to which LU (and LDLT in the smoothing) is used|
// | tet_gather      | -    | true    | per-tet final gather (else each tet gets its zone's G, q=0)|
// | skip_unneeded   | -    | true    | drop known rows (black walls, non-scattering gas) from the |
// |                 |      |         | system; false only to test that skipping changes nothing  |
// | smoothing       | -    | true    | least-squares smoothing of the exchange areas              |
// | max_memory      | B    | 8e9     | refuse (CaseFile, solver.zone_size) a zone count whose     |
// |                 |      |         | dense matrices would need more                             |
//
// Results (TransportResult, COLLIDED parts; problem.h): patch_irradiance E_c = sum_j S_ij x_j /
// A_i, patch_radiance rho E_c / pi, tet_fluence G_c, tet_flux q_c, tet_source order 0 with
// c_0 = sqrt(4 pi) (sigma_s G_c / (4 pi) + kappa B).
// Per-tet values: the final gather re-shoots the exchange rays (same seeds) carrying the solved
// radiosities and tallies the track length per tet, ∫ e^{-tau} ds (the collision-free estimator
// of G V), and its direction (q V); inside each gas zone it is scaled so that sum_t beta_t G_t
// V_t equals the zone's extinguished power from the smoothed system. So G varies smoothly inside
// a zone (better images: the projection integrates tet_source along view rays), clear tets
// (beta = 0) get G too, and the energy balance still closes to the solver tolerance (exactly so
// when the albedo is uniform inside each zone, as soot optics make it).
// Metrics: zone counts, rays (total, lost), smoothing correction sizes (max and rms relative),
// raw conservation/reciprocity errors, seconds per step.
#include "core/case.h"
#include "core/progress.h"
#include "solver/transport/problem.h"

namespace vst::zone {

struct ZoneSettings {
  double zone_size = 0.5;
  int rays_per_zone = 2000;
  double tolerance = 1e-6;
  int max_iterations = 500;
  std::uint64_t seed = 1;
  int dense_threshold = 4000;
  bool tet_gather = true;
  bool skip_unneeded = true;
  bool smoothing = true;
  double max_memory = 8e9;
};

ZoneSettings zone_settings(const vst::SolverSettings& s);

vst::transport::TransportResult solve_zone(const vst::transport::TransportProblem& p, const ZoneSettings& s,
                                           vst::ProgressSink* progress = nullptr);

}  // namespace vst::zone
