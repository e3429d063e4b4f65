#include "solver/transport/problem.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vst::transport {

namespace {
bool finite_non_negative(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && x >= 0; });
}
}  // namespace

void TransportProblem::validate() const {
  require(mesh && walker && medium, "TransportProblem: mesh, walker and medium are required");
  require(num_bands > 0 && medium->num_bands() == num_bands, "TransportProblem: band count disagrees with the medium");
  require(medium->is_vacuum() || medium->num_tets() == num_tets(), "TransportProblem: medium of another mesh");
  const std::size_t n = num_patches() * std::size_t(num_bands);
  require(reflectance.size() == n && exitance.size() == n && open.size() == num_patches(),
          "TransportProblem: patch arrays have the wrong size");
  require(finite_non_negative(exitance), "TransportProblem: negative or non-finite exitance");
  require(std::all_of(reflectance.begin(), reflectance.end(), [](double r) { return r >= 0 && r <= 1; }),
          "TransportProblem: reflectance outside [0, 1]");
  if (has_patch_direct()) {
    require(patch_direct.irradiance.bands == num_bands && patch_direct.irradiance.size() == num_patches(),
            "TransportProblem: direct patch irradiance of another mesh or band set");
    require(finite_non_negative(patch_direct.irradiance.values), "TransportProblem: negative direct irradiance");
  }
  if (has_tet_direct()) {
    require(tet_direct.source.bands == num_bands && tet_direct.source.size() == num_tets() &&
                tet_direct.fluence.size() == num_tets() && tet_direct.flux.size() == num_tets() * std::size_t(num_bands) * 3,
            "TransportProblem: first-collision source of another mesh or band set");
    require(finite_non_negative(tet_direct.source.values) && finite_non_negative(tet_direct.fluence.values),
            "TransportProblem: negative first-collision source");
  }
}

namespace {

struct BandSums {
  double source = 0, absorbed_walls = 0, absorbed_gas = 0, escaped = 0;
  double rel_error() const {
    const double sinks = absorbed_walls + absorbed_gas + escaped;
    return std::abs(source - sinks) / std::max({source, sinks, 1e-300});
  }
};

// Sources from the problem, sinks from the collided field of band b (patch_irradiance and
// tet_fluence of f; the other bands are not read).
BandSums band_sums(const TransportProblem& p, const solver::FrameSolution& f, int b) {
  const int nb = p.num_bands;
  const std::size_t np = p.num_patches(), nt = p.num_tets();
  require(f.patch_irradiance.size() == np * std::size_t(nb) && f.tet_fluence.size() == nt * std::size_t(nb),
          "compute_energy_balance: the result lacks patch_irradiance or tet_fluence");
  BandSums e;
  const auto& patches = p.mesh->patches;
  for (std::size_t i = 0; i < np; ++i) {
    const double A = patches[i].area;
    const std::size_t k = i * std::size_t(nb) + std::size_t(b);
    const double rho = p.reflectance[k];
    double src = p.exitance[k] * A;
    if (p.has_patch_direct()) src += rho * p.patch_direct.irradiance(i, b) * A;
    e.source += src;
    const double Ec = f.patch_irradiance[k];
    if (p.open[i]) e.escaped += Ec * A;
    else e.absorbed_walls += (1.0 - rho) * Ec * A;
  }
  if (!p.medium->is_vacuum()) {
    for (std::size_t t = 0; t < nt; ++t) {
      const double V = p.mesh->tet_volume(t);
      double src = 4.0 * std::numbers::pi * p.medium->emission(std::int32_t(t), b) * V;
      if (p.has_tet_direct()) src += p.tet_direct.source(t, b) * V;
      e.source += src;
      e.absorbed_gas += p.medium->kappa(std::int32_t(t), b) * f.tet_fluence[t * std::size_t(nb) + std::size_t(b)] * V;
    }
  }
  return e;
}

}  // namespace

void compute_energy_balance(const TransportProblem& p, TransportResult& r) {
  const int nb = p.num_bands;
  EnergyBalance& e = r.balance;
  e = EnergyBalance{};
  for (int b = 0; b < nb; ++b) {
    const BandSums s = band_sums(p, r.frame, b);
    e.source.push_back(s.source);
    e.absorbed_walls.push_back(s.absorbed_walls);
    e.absorbed_gas.push_back(s.absorbed_gas);
    e.escaped.push_back(s.escaped);
    e.rel_errors.push_back(s.rel_error());
    e.rel_error = std::max(e.rel_error, s.rel_error());
  }
}

double band_balance_error(const TransportProblem& p, const solver::FrameSolution& f, int band) {
  return band_sums(p, f, band).rel_error();
}

}  // namespace vst::transport
