#pragma once
// Direct exchange areas of the zone method by ray shooting through the tetrahedra with exact
// piecewise-constant transmittance (Hottel & Sarofim 1967, ch. 14; Modest, Radiative Heat
// Transfer, 3rd ed., eqs. 18.9-18.11):
//
//   s_i s_j = ∫_Ai ∫_Aj tau cos th_i cos th_j / (pi r^2) dA_j dA_i
//   s_i g_j = ∫_Ai ∫_Vj tau beta cos th_i / (pi r^2) dV_j dA_i
//   g_i g_j = ∫_Vi ∫_Vj tau beta_i beta_j / (pi r^2) dV_j dV_i
//
// EXTINCTION-based (beta = kappa + sigma_s): with isotropic scattering the gas zones carry a
// radiosity of emitted + scattered light, so what a gas zone intercepts is everything it
// extinguishes (Modest sec. 18.5). Conservation (closed enclosure, openings are zones too):
//   sum_j s_i s_j + sum_j s_i g_j = A_i,     sum_j g_i s_j + sum_j g_i g_j = 4 beta_i V_i.
//
// | input / result      | unit | meaning                                                        |
// |---------------------|------|----------------------------------------------------------------|
// | rays_per_zone       | -    | rays from each zone (surface and gas)                          |
// | seed                | -    | base of the per-zone Cranley-Patterson rotations               |
// | S[c](i, j)          | m^2  | raw estimate, row = emitting zone i, column = receiving zone j; |
// |                     |      | zones 0..np-1 patches, np.. gas zones; one matrix per extinction|
// |                     |      | class c (bands with identical beta in every tet share it)      |
// | target[c](i)        | m^2  | A_i or 4 sum_t beta_t V_t: the exact row sum                    |
//
// Estimator: each ray carries its share w of the zone's area (A_i / N, or 4 beta V / N for gas
// with origins drawn with density beta V). Per tet segment the expected EXTINGUISHED fraction
// e^{-tau0} (1 - e^{-beta l}) goes to the tet's gas zone, and what reaches the wall, e^{-tau},
// to the patch hit: no hit/miss noise in the optical depth, only in the geometry. Samples are a
// 4-D (surfaces: point on the patch, cosine direction) or 5-D (gas: point in the zone,
// direction) Halton sequence (bases 2, 3, 5, 7, 11) with a per-zone random shift
// (Cranley-Patterson), so results do not depend on the thread count.
// Rays that the walker cannot finish (a broken mesh; never on a valid one) are counted, and
// their share is restored by the smoothing.
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "core/progress.h"
#include "solver/transport/problem.h"
#include "solver/zone/zones.h"

namespace vst::zone {

struct ExtinctionClasses {
  std::vector<int> class_of_band;  // [band]
  std::vector<int> band_of_class;  // representative band of each class
  int size() const { return int(band_of_class.size()); }
};
// Bands whose beta agrees in every tet share a class (grey soot in rgb: one class).
ExtinctionClasses extinction_classes(const transport::TransportProblem& p);

struct ExchangeAreas {
  std::size_t num_patches = 0, num_gas = 0;
  std::vector<Eigen::MatrixXd> S;       // [class] N x N, m^2
  std::vector<Eigen::VectorXd> target;  // [class] N, m^2
  std::uint64_t rays = 0, lost = 0;
  std::size_t size() const { return num_patches + num_gas; }
};

struct RaySettings {
  int rays_per_zone = 2000;
  std::uint64_t seed = 1;
};

ExchangeAreas direct_exchange_areas(const transport::TransportProblem& p, const GasZones& zones, const PatchFaces& faces,
                                    const ExtinctionClasses& classes, const RaySettings& rs,
                                    ProgressSink* progress = nullptr);

// The final gather: the same rays (same seeds), each carrying its zone's leaving flux x[z, b]
// (W/m^2: J of a patch, the gas radiosity J_g of a gas zone) times its share w, tally per tet
// the power-weighted track length ∫ e^{-tau} ds (→ G V) and its direction (→ q V).
struct TetGather {
  std::vector<double> GV;  // [tet * bands + b], W m (G_c V)
  std::vector<double> qV;  // [(tet * bands + b) * 3 + axis], W m
};
TetGather gather_tets(const transport::TransportProblem& p, const GasZones& zones, const PatchFaces& faces,
                      const ExtinctionClasses& classes, const RaySettings& rs, const std::vector<double>& x,
                      ProgressSink* progress = nullptr);

}  // namespace vst::zone
