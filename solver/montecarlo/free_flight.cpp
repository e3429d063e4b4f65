#include "solver/montecarlo/free_flight.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vst::montecarlo {

Flight free_flight(const mesh::TetWalker& walker, const direct::MediumOptics& medium, const direct::ScenePoint& from,
                   const glm::dvec3& dir, int hero, double u, std::vector<direct::PathSegment>* record) {
  const int nb = medium.num_bands();
  const bool vacuum = medium.is_vacuum();
  Flight f;
  f.tau = optics::BandSpectrum(nb);
  if (record) record->clear();
  // -log1p(-u): exact for small u, finite for u < 1.
  const double target = -std::log1p(-std::min(u, 1.0 - 0x1.0p-53));
  double tau_h = 0;
  bool collided = false;
  // After the collision (record only): the optical depth of every band, for the cut-off.
  optics::BandSpectrum tau_all(nb);
  auto visit = [&](const mesh::RaySegment& s) {
    ++f.steps;
    if (!collided) f.tet = s.tet;
    if (record) {
      record->push_back({s.tet, s.t0, s.t1});
      f.t_end = s.t1;
    }
    if (vacuum) return true;
    const double l = s.t1 - s.t0;
    if (!(l > 0)) return true;
    const double* beta = medium.extinction_row(s.tet);
    if (collided) {
      double least = std::numeric_limits<double>::infinity();
      for (int b = 0; b < nb; ++b) least = std::min(least, tau_all[b] += beta[b] * l);
      return least <= direct::Transmittance::kMaxOpticalDepth;
    }
    const double bh = beta[hero];
    if (bh > 0 && tau_h + bh * l >= target) {
      // The collision lies in this segment: invert tau_h linearly (beta_h constant here).
      const double t = std::clamp(s.t0 + (target - tau_h) / bh, s.t0, s.t1);
      const double dl = t - s.t0;
      for (int b = 0; b < nb; ++b) {
        tau_all[b] = f.tau[b] + beta[b] * l;
        f.tau[b] += beta[b] * dl;
      }
      f.t = t;
      collided = true;
      return record != nullptr;
    }
    tau_h += bh * l;
    for (int b = 0; b < nb; ++b) f.tau[b] += beta[b] * l;
    return true;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const mesh::WalkResult w = from.boundary_face >= 0
      ? walker.walk_from_boundary(from.boundary_face, from.position, dir, inf, visit)
      : walker.walk(from.position, dir, inf, from.tet, visit);
  if (collided) {
    f.end = Flight::End::Collision;
  } else if (w.end == mesh::WalkEnd::Boundary && w.exit_face >= 0) {
    f.end = Flight::End::Wall;
    f.face = w.exit_face;
    f.t = w.t_exit;
  } else {
    f.end = Flight::End::Lost;
  }
  return f;
}

}  // namespace vst::montecarlo
