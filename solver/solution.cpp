#include "solver/solution.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vst::solver {

Solution::Solution(int num_bands, std::size_t num_patches, std::size_t num_tets, int sh_order, std::vector<double> times,
                   std::string method)
    : bands_(num_bands), order_(sh_order), patches_(num_patches), tets_(num_tets), method_(std::move(method)) {
  require(num_bands > 0 && sh_order >= 0 && sh_order <= 16, "Solution: bands > 0 and 0 <= sh_order <= 16");
  const std::size_t nb = std::size_t(num_bands), k = std::size_t(sh_coefficients());
  for (double t : times) {
    FrameSolution f;
    f.time = t;
    f.patch_radiance.assign(num_patches * nb, 0.0);
    f.patch_irradiance.assign(num_patches * nb, 0.0);
    f.tet_source.assign(num_tets * nb * k, 0.0);
    f.tet_fluence.assign(num_tets * nb, 0.0);
    f.tet_flux.assign(num_tets * nb * 3, 0.0);
    frames.push_back(std::move(f));
  }
}

int Solution::frame_for_time(double time) const {
  int best = -1;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (best < 0 || std::abs(frames[i].time - time) < std::abs(frames[std::size_t(best)].time - time)) best = int(i);
  return best;
}

double Solution::patch_radiance(std::size_t frame, std::size_t patch, int band) const {
  return frames[frame].patch_radiance[patch * std::size_t(bands_) + std::size_t(band)];
}

double Solution::source(std::size_t frame, std::size_t tet, int band, const glm::dvec3& w) const {
  const std::size_t k = std::size_t(sh_coefficients());
  const double* c = frames[frame].tet_source.data() + (tet * std::size_t(bands_) + std::size_t(band)) * k;
  if (order_ == 0) return c[0] * 0.5 / std::sqrt(std::numbers::pi);
  double y[17 * 17];
  real_sh(order_, w, y);
  double s = 0;
  for (std::size_t i = 0; i < k; ++i) s += c[i] * y[i];
  return s;
}

void Solution::validate() const {
  const std::size_t nb = std::size_t(bands_), k = std::size_t(sh_coefficients());
  for (const FrameSolution& f : frames) {
    require(f.patch_radiance.size() == patches_ * nb && f.patch_irradiance.size() == patches_ * nb &&
                f.tet_source.size() == tets_ * nb * k && f.tet_fluence.size() == tets_ * nb &&
                f.tet_flux.size() == tets_ * nb * 3,
            "Solution: a frame's arrays do not match its sizes");
    for (const auto* v : {&f.patch_radiance, &f.patch_irradiance, &f.tet_source, &f.tet_fluence, &f.tet_flux})
      require(std::all_of(v->begin(), v->end(), [](double x) { return std::isfinite(x); }), "Solution: non-finite value");
  }
}

void real_sh(int order, const glm::dvec3& w, double* out) {
  require(order >= 0 && order <= 16, "real_sh: order must lie in [0, 16]");
  const double len = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
  const double x = len > 0 ? w.z / len : 1.0;
  const double phi = std::atan2(w.y, w.x);
  const double sx = std::sqrt(std::max(0.0, 1.0 - x * x));
  for (int m = 0; m <= order; ++m) {
    // Associated Legendre P_l^m without the Condon-Shortley phase, by the standard recurrences.
    double pmm = 1.0;
    for (int i = 1; i <= m; ++i) pmm *= double(2 * i - 1) * sx;
    double p_prev = 0, p = pmm;
    for (int l = m; l <= order; ++l) {
      if (l == m + 1) {
        p_prev = pmm;
        p = x * double(2 * m + 1) * pmm;
      } else if (l > m + 1) {
        const double next = (double(2 * l - 1) * x * p - double(l + m - 1) * p_prev) / double(l - m);
        p_prev = p;
        p = next;
      }
      double ratio = 1.0;  // (l - m)! / (l + m)!
      for (int i = l - m + 1; i <= l + m; ++i) ratio /= double(i);
      const double nlm = std::sqrt(double(2 * l + 1) / (4.0 * std::numbers::pi) * ratio);
      if (m == 0) {
        out[l * (l + 1)] = nlm * p;
      } else {
        out[l * (l + 1) + m] = std::numbers::sqrt2 * nlm * p * std::cos(m * phi);
        out[l * (l + 1) - m] = std::numbers::sqrt2 * nlm * p * std::sin(m * phi);
      }
    }
  }
}

}  // namespace vst::solver
