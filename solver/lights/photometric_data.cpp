#include "solver/lights/photometric_data.h"

#include <algorithm>

#include "core/error.h"

namespace vst::lights {

double TiltTable::factor(double tilt_deg) const {
  require(!angles.empty() && angles.size() == factors.size(), "tilt table is empty");
  if (tilt_deg <= angles.front()) return factors.front();
  if (tilt_deg >= angles.back()) return factors.back();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(angles.begin(), angles.end(), tilt_deg) - angles.begin()) - 1;
  double t = (tilt_deg - angles[i]) / (angles[i + 1] - angles[i]);
  return (1 - t) * factors[i] + t * factors[i + 1];
}

}  // namespace vst::lights
