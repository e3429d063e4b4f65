#pragma once
// The zones of Hottel's zone method (Hottel & Sarofim, Radiative Transfer, 1967, ch. 14;
// Modest, Radiative Heat Transfer, 3rd ed., sec. 18.2): surface zones are the mesh stage's
// patches; volume (gas) zones are clusters of tetrahedra, so the zone count follows the
// target zone size, not the tet count.
//
// | quantity             | unit | meaning                                                        |
// |----------------------|------|----------------------------------------------------------------|
// | zone_size            | m    | edge of the cubic clustering cells (tets grouped by centroid)  |
// | zone_of_tet[t]       | -    | gas zone of tet t, -1 where the tet has beta = 0 in every band |
// | V[g]                 | m^3  | zone volume, sum of its tets                                    |
// | beta_V[g * bands + b]| m^2  | sum_t beta_t V_t: 4 beta V is the zone's extinction "area"      |
// | kappa_V, sigma_V     | m^2  | the same sums of kappa and sigma_s                               |
// | source[g * bands + b]| W    | sum_t (S_1 + 4 pi kappa B)_t V_t: the zone's first-collision    |
// |                      |      | (tet_direct.source) and emitted power (band units)              |
// | omega[g * bands + b] | -    | sigma_V / beta_V, the zone's single-scattering albedo           |
//
// Why cubic cells over centroids: deterministic, O(tets), and the zones stay compact in space
// (a zone is the unit that carries one isotropic gas radiosity). A cell cut by an obstruction
// may hold tets on both sides; their exchange areas are still exact per tet (the rays see each
// tet's own beta), only the zone's radiosity is shared.
// Coefficients are volume averages (kappa_V / V ...), as the zone method assumes one state per
// zone; the exchange areas themselves are tallied with each tet's exact beta.
#include <cstdint>
#include <vector>

#include "solver/transport/problem.h"

namespace vst::zone {

struct GasZones {
  int bands = 0;
  std::vector<std::int32_t> zone_of_tet;        // [tet], -1: not in any gas zone
  std::vector<std::vector<std::int32_t>> tets;  // tets of each zone, ascending
  std::vector<double> V, beta_V, kappa_V, sigma_V, source;
  std::size_t size() const { return tets.size(); }
  double omega(std::size_t g, int b) const {
    const double bv = beta_V[g * std::size_t(bands) + std::size_t(b)];
    return bv > 0 ? sigma_V[g * std::size_t(bands) + std::size_t(b)] / bv : 0.0;
  }
};

// Clusters the tets with beta > 0 (some band) into cells of edge zone_size (m). A vacuum
// medium gives no zones.
GasZones make_gas_zones(const transport::TransportProblem& p, double zone_size);
// The clustering alone: each tet's gas zone (-1: beta = 0 in every band), numbered in cell
// order; *count gets the number of zones.
std::vector<std::int32_t> gas_zone_of_tet(const mesh::TetMesh& m, const direct::MediumOptics& medium, double zone_size,
                                          std::size_t* count);

// Bytes of the dense matrices the zone method keeps for N zones and `classes` extinction
// classes: per class S; during smoothing S0, H, W and the normal matrix; then the solve's A.
inline double dense_exchange_bytes(std::size_t N, std::size_t classes) {
  return 8.0 * double(N) * double(N) * (double(classes) + 4.0);
}

// Boundary faces of each patch (ascending) and their areas, for sampling ray origins.
struct PatchFaces {
  std::vector<std::vector<std::int32_t>> faces;  // [patch] -> boundary faces
};
PatchFaces patch_faces(const mesh::TetMesh& m);

}  // namespace vst::zone
