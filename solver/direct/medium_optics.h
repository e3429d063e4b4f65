#pragma once
// The medium as the transport code sees it, for one frame: per tetrahedron and band the
// absorption and scattering coefficients and the volume emission, per band the phase function.
//
// | quantity     | symbol     | unit                         | layout / meaning                             |
// |--------------|------------|------------------------------|----------------------------------------------|
// | kappa        | kappa      | 1/m                          | [tet * bands + band], absorption             |
// | sigma_s      | sigma_s    | 1/m                          | [tet * bands + band], scattering             |
// | extinction   | beta       | 1/m                          | kappa + sigma_s (stored, the walk reads it)  |
// | emission     | kappa B    | band radiance per m          | [tet * bands + band]: the isotropic volume    |
// |              |            | (W m^-3 sr^-1 grey; cd/m^3)  | source j of dL/ds = -beta L + j + in-scatter |
// | phase(band)  | p(mu)      | 1/sr                         | one per band, the same in every tet (soot     |
// |              |            |                              | optics depend on the particles, not on their |
// |              |            |                              | density); mu = cos of the scattering angle   |
//
// Built from a stored frame (MeshFile::medium_frames[f]: kg/m^3 soot or 1/m extinction) through
// SootOptics (solver/optics/soot_optics.h). Emission: in the grey thermal band set the gas
// emits kappa sigma T^4 / pi at [medium] temperature (Modest, Radiative Heat Transfer, eq. 10.5);
// in photometric band sets soot at room temperature emits nothing visible, so emission is 0.
// vacuum(): no medium (every coefficient 0, no per-tet storage; is_vacuum() lets walks skip
// the per-segment sums).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "solver/optics/bands.h"
#include "solver/optics/phase.h"
#include "solver/optics/soot_optics.h"

namespace vst::direct {

class MediumOptics {
public:
  MediumOptics() = default;  // vacuum with 0 bands: only for default-constructed holders

  static MediumOptics vacuum(int num_bands);
  // Per-tet arrays [tet * num_bands + band]; emission may be empty (zero). phase: one per band.
  MediumOptics(int num_bands, std::vector<double> kappa, std::vector<double> sigma_s,
               std::vector<optics::PhaseFunction> phase, std::vector<double> emission = {});
  // The same coefficients (per band) in each of num_tets tets.
  static MediumOptics homogeneous(std::size_t num_tets, std::span<const double> kappa, std::span<const double> sigma_s,
                                  std::vector<optics::PhaseFunction> phase, std::span<const double> emission = {});
  // One stored frame (per tet, in `soot`'s settings().quantity) through the soot optics.
  // gas_temperature (K) > 0 adds grey emission when `bands` is the grey band set.
  static MediumOptics from_stored(std::span<const double> stored, const optics::SootOptics& soot,
                                  const optics::BandSet& bands, double gas_temperature = 0);
  // Frame `frame` of a mesh file with the case's medium settings (the quantity is the file's).
  // A file without frames, or [medium] type = none, gives vacuum().
  static MediumOptics from_mesh_file(const mesh::MeshFile& file, std::size_t frame, const MediumSettings& medium,
                                     const optics::BandSet& bands);

  int num_bands() const { return bands_; }
  std::size_t num_tets() const { return vacuum_ || bands_ == 0 ? 0 : extinction_.size() / std::size_t(bands_); }
  bool is_vacuum() const { return vacuum_; }
  bool scatters() const { return scatters_; }  // some sigma_s > 0
  bool emits() const { return !emission_.empty(); }

  double kappa(std::int32_t tet, int band) const { return vacuum_ ? 0.0 : kappa_[index(tet, band)]; }
  double sigma_s(std::int32_t tet, int band) const { return vacuum_ ? 0.0 : sigma_s_[index(tet, band)]; }
  double extinction(std::int32_t tet, int band) const { return vacuum_ ? 0.0 : extinction_[index(tet, band)]; }
  double emission(std::int32_t tet, int band) const { return emission_.empty() ? 0.0 : emission_[index(tet, band)]; }
  // The num_bands() extinction values of one tet (not for vacuum).
  const double* extinction_row(std::int32_t tet) const { return extinction_.data() + index(tet, 0); }
  const optics::PhaseFunction& phase(int band) const { return phase_[std::size_t(band)]; }

private:
  std::size_t index(std::int32_t tet, int band) const { return std::size_t(tet) * std::size_t(bands_) + std::size_t(band); }
  int bands_ = 0;
  bool vacuum_ = true, scatters_ = false;
  std::vector<double> kappa_, sigma_s_, extinction_, emission_;
  std::vector<optics::PhaseFunction> phase_;
};

}  // namespace vst::direct
