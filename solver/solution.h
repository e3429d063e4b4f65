#pragma once
// The solver's product for the projection: the part of the light field the direct-light
// engine does not compute (solver/direct/direct_light.h), per frame. An empty Solution (no
// frames) means "direct light only"; a hand-made one drives projection tests.
//
// | field (per frame)  | layout                               | unit            | meaning                          |
// |--------------------|--------------------------------------|-----------------|----------------------------------|
// | patch_radiance     | [patch * bands + band]               | cd/m^2 (band)   | INDIRECT outgoing diffuse        |
// |                    |                                      |                 | radiance: rho E_indirect / pi. It |
// |                    |                                      |                 | excludes emission and reflected  |
// |                    |                                      |                 | direct light (the projection adds |
// |                    |                                      |                 | both, sharp, at the hit point)   |
// | tet_source         | [(tet * bands + band) * K + k],      | cd/m^3 (band    | COLLIDED in-scattering + volume  |
// |                    | K = (order + 1)^2 real orthonormal   | radiance per m) | emission j(w) in dL/ds = -beta L |
// |                    | SH coefficients, k = l (l + 1) + m   |                 | + j(w) + (direct single scatter),|
// |                    |                                      |                 | j(w) = sum_k c_k Y_k(w), w the    |
// |                    |                                      |                 | propagation direction            |
// | patch_irradiance   | [patch * bands + band]               | lx              | total incident E (direct +        |
// |                    |                                      |                 | indirect), patch mean: wall flux  |
// |                    |                                      |                 | for heat-transfer comparisons     |
// | tet_fluence        | [tet * bands + band]                 | lx              | total G (direct + indirect), for  |
// |                    |                                      |                 | comparisons and ParaView          |
// | tet_flux           | [(tet * bands + band) * 3 + axis]    | lx              | total radiative flux vector       |
//
// Order 0 (the zone method: isotropic) has one coefficient c_0 and j = c_0 Y_00 = c_0 / sqrt(4 pi).
// Real SH convention: Y_l^m = sqrt(2) N_l^|m| P_l^|m|(cos th) cos(m ph) (m > 0), sin(|m| ph)
// (m < 0), N_l^0 P_l(cos th) (m = 0), N_l^m = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!), without the
// Condon-Shortley phase; th, ph the polar and azimuth angles of w about +z, ph from +x.
#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vst::solver {

struct FrameSolution {
  double time = 0;  // s, the medium frame this solves
  std::vector<double> patch_radiance, patch_irradiance, tet_source, tet_fluence, tet_flux;
};

class Solution {
public:
  Solution() = default;
  // Zero-filled frames, one per time: fill the vectors, then validate().
  Solution(int num_bands, std::size_t num_patches, std::size_t num_tets, int sh_order, std::vector<double> times,
           std::string method = "none");

  bool empty() const { return frames.empty(); }
  int num_bands() const { return bands_; }
  std::size_t num_patches() const { return patches_; }
  std::size_t num_tets() const { return tets_; }
  int sh_order() const { return order_; }
  int sh_coefficients() const { return (order_ + 1) * (order_ + 1); }
  const std::string& method() const { return method_; }

  // Index of the frame stored for `time` (the nearest one), or -1 if empty.
  int frame_for_time(double time) const;
  double patch_radiance(std::size_t frame, std::size_t patch, int band) const;
  // j(w) of one tet and band, w unit propagation direction (cd/m^3 per band).
  double source(std::size_t frame, std::size_t tet, int band, const glm::dvec3& w) const;
  // Throws vst::Error(Internal) if a frame's vectors have the wrong sizes or non-finite values.
  void validate() const;

  std::vector<FrameSolution> frames;

private:
  int bands_ = 0, order_ = 0;
  std::size_t patches_ = 0, tets_ = 0;
  std::string method_ = "none";
};

// Real orthonormal spherical harmonics Y_k(w), k = 0 .. (order+1)^2 - 1, as above (order <= 16).
void real_sh(int order, const glm::dvec3& w, double* out);

}  // namespace vst::solver
