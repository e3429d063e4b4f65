#include "solver/direct/medium_optics.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "solver/optics/thermal.h"

namespace vst::direct {

MediumOptics MediumOptics::vacuum(int num_bands) {
  require(num_bands > 0 && num_bands <= optics::kMaxBands, "MediumOptics: band count out of range");
  MediumOptics m;
  m.bands_ = num_bands;
  m.vacuum_ = true;
  m.phase_.assign(std::size_t(num_bands), optics::PhaseFunction(optics::IsotropicPhase{}));
  return m;
}

MediumOptics::MediumOptics(int num_bands, std::vector<double> kappa, std::vector<double> sigma_s,
                           std::vector<optics::PhaseFunction> phase, std::vector<double> emission)
    : bands_(num_bands),
      vacuum_(false),
      kappa_(std::move(kappa)),
      sigma_s_(std::move(sigma_s)),
      emission_(std::move(emission)),
      phase_(std::move(phase)) {
  require(num_bands > 0 && num_bands <= optics::kMaxBands, "MediumOptics: band count out of range");
  require(kappa_.size() == sigma_s_.size() && kappa_.size() % std::size_t(num_bands) == 0,
          "MediumOptics: kappa and sigma_s need tets x bands values");
  require(emission_.empty() || emission_.size() == kappa_.size(), "MediumOptics: emission needs tets x bands values");
  require(phase_.size() == std::size_t(num_bands), "MediumOptics: one phase function per band");
  extinction_.resize(kappa_.size());
  for (std::size_t i = 0; i < kappa_.size(); ++i) {
    require(kappa_[i] >= 0 && sigma_s_[i] >= 0 && std::isfinite(kappa_[i]) && std::isfinite(sigma_s_[i]),
            "MediumOptics: coefficients must be finite and >= 0");
    extinction_[i] = kappa_[i] + sigma_s_[i];
    scatters_ = scatters_ || sigma_s_[i] > 0;
  }
  if (std::all_of(emission_.begin(), emission_.end(), [](double e) { return e == 0; })) emission_.clear();
}

MediumOptics MediumOptics::homogeneous(std::size_t num_tets, std::span<const double> kappa, std::span<const double> sigma_s,
                                       std::vector<optics::PhaseFunction> phase, std::span<const double> emission) {
  const std::size_t nb = kappa.size();
  require(sigma_s.size() == nb && (emission.empty() || emission.size() == nb), "MediumOptics: one value per band");
  std::vector<double> k(num_tets * nb), s(num_tets * nb), e(emission.empty() ? 0 : num_tets * nb);
  for (std::size_t t = 0; t < num_tets; ++t)
    for (std::size_t b = 0; b < nb; ++b) {
      k[t * nb + b] = kappa[b];
      s[t * nb + b] = sigma_s[b];
      if (!e.empty()) e[t * nb + b] = emission[b];
    }
  return MediumOptics(int(nb), std::move(k), std::move(s), std::move(phase), std::move(e));
}

MediumOptics MediumOptics::from_stored(std::span<const double> stored, const optics::SootOptics& soot,
                                       const optics::BandSet& bands, double gas_temperature) {
  const int nb = bands.size();
  require(soot.size() == nb, "MediumOptics: soot optics and band set differ in band count");
  std::vector<double> k(stored.size() * std::size_t(nb)), s(k.size()), e;
  const bool thermal = bands.mode() == optics::BandSet::Mode::Grey && gas_temperature > 0;
  if (thermal) e.resize(k.size());
  const double b_gas = thermal ? optics::blackbody_radiance(gas_temperature) : 0.0;
  for (std::size_t t = 0; t < stored.size(); ++t)
    for (int b = 0; b < nb; ++b) {
      const auto c = soot.coefficients(stored[t], b);
      const std::size_t i = t * std::size_t(nb) + std::size_t(b);
      k[i] = c.kappa;
      s[i] = c.sigma_s;
      if (thermal) e[i] = c.kappa * b_gas;  // grey_gas_emission: kappa sigma T^4 / pi
    }
  std::vector<optics::PhaseFunction> phase;
  for (int b = 0; b < nb; ++b) phase.push_back(soot.band(b).phase);
  return MediumOptics(nb, std::move(k), std::move(s), std::move(phase), std::move(e));
}

MediumOptics MediumOptics::from_mesh_file(const mesh::MeshFile& file, std::size_t frame, const MediumSettings& medium,
                                          const optics::BandSet& bands) {
  if (medium.type == MediumSettings::Type::None || file.medium_frames.empty()) return vacuum(bands.size());
  require(frame < file.medium_frames.size(), "MediumOptics: frame index out of range");
  require(file.medium_frames[frame].size() == file.mesh.num_tets(), "MediumOptics: frame size differs from tet count");
  MediumSettings settings = medium;
  settings.quantity = file.medium_quantity;  // the file says what it stores
  const optics::SootOptics soot(settings, bands);
  return from_stored(file.medium_frames[frame], soot, bands, medium.temperature);
}

}  // namespace vst::direct
