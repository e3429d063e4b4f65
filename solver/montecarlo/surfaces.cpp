#include "solver/montecarlo/surfaces.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vst::montecarlo {

SurfaceProperties SurfaceProperties::black(std::size_t patches, int bands) {
  SurfaceProperties s;
  s.num_bands = bands;
  s.reflectance.assign(patches * std::size_t(bands), 0.0);
  s.emission.assign(patches * std::size_t(bands), 0.0);
  s.open.assign(patches, 0);
  return s;
}

SurfaceProperties SurfaceProperties::from_problem(const transport::TransportProblem& p) {
  SurfaceProperties s = black(p.num_patches(), p.num_bands);
  s.reflectance = p.reflectance;
  s.open = p.open;
  // A diffuse emitter of exitance M_e has radiance M_e / pi in every direction.
  for (std::size_t i = 0; i < p.exitance.size(); ++i) s.emission[i] = p.exitance[i] / std::numbers::pi;
  return s;
}

void SurfaceProperties::validate(std::size_t patches) const {
  const std::size_t n = patches * std::size_t(num_bands);
  require(num_bands > 0, "SurfaceProperties: no bands");
  require(open.size() == patches && reflectance.size() == n && emission.size() == n,
          "SurfaceProperties: array sizes do not match the mesh patches");
  for (std::size_t i = 0; i < n; ++i) {
    require(std::isfinite(reflectance[i]) && reflectance[i] >= 0 && reflectance[i] <= 1,
            "SurfaceProperties: reflectance must lie in [0, 1]");
    require(std::isfinite(emission[i]) && emission[i] >= 0, "SurfaceProperties: emission must be finite and >= 0");
  }
}

}  // namespace vst::montecarlo
