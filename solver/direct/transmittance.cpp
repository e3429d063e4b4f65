#include "solver/direct/transmittance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::direct {
namespace {

template <class Visit>
mesh::WalkResult walk_from(const mesh::TetWalker& w, const ScenePoint& from, const glm::dvec3& dir, double distance,
                           Visit&& visit) {
  if (from.boundary_face >= 0) return w.walk_from_boundary(from.boundary_face, from.position, dir, distance, visit);
  return w.walk(from.position, dir, distance, from.tet, visit);
}

bool reached(const mesh::WalkResult& r, double distance, double tolerance) {
  if (r.end == mesh::WalkEnd::MaxDistance) return true;
  return r.end == mesh::WalkEnd::Boundary && r.t_exit >= distance * (1.0 - tolerance);
}

}  // namespace

Transmittance::Transmittance(const mesh::TetWalker& walker, const MediumOptics& medium, double tolerance)
    : walker_(walker), medium_(medium), tolerance_(tolerance) {
  require(tolerance >= 0 && tolerance < 1, "Transmittance: tolerance must lie in [0, 1)");
  require(medium.is_vacuum() || medium.num_tets() == walker.mesh().num_tets(),
          "Transmittance: medium and mesh differ in tet count");
}

BandSpectrum Transmittance::operator()(const ScenePoint& from, const glm::dvec3& to) const {
  const glm::dvec3 v = to - from.position;
  const double d = glm::length(v);
  if (!(d > 0)) return BandSpectrum(medium_.num_bands(), 1.0);
  return along(from, v / d, d);
}

BandSpectrum Transmittance::along(const ScenePoint& from, const glm::dvec3& dir, double distance) const {
  const int nb = medium_.num_bands();
  if (!(distance > 0)) return BandSpectrum(nb, 1.0);
  if (medium_.is_vacuum()) return BandSpectrum(nb, visible(from, dir, distance) ? 1.0 : 0.0);
  BandSpectrum tau(nb, 0.0);
  bool opaque = false;
  auto visit = [&](const mesh::RaySegment& s) {
    // Exact for piecewise-constant coefficients: tau = sum beta_tet * chord (Beer-Lambert).
    const double len = s.t1 - s.t0;
    const double* e = medium_.extinction_row(s.tet);
    double least = std::numeric_limits<double>::infinity();
    for (int b = 0; b < nb; ++b) {
      tau[b] += e[b] * len;
      least = std::min(least, tau[b]);
    }
    if (least > kMaxOpticalDepth) opaque = true;
    return !opaque;
  };
  const mesh::WalkResult r = walk_from(walker_, from, dir, distance, visit);
  if (opaque || !reached(r, distance, tolerance_)) return BandSpectrum(nb, 0.0);
  BandSpectrum t(nb);
  for (int b = 0; b < nb; ++b) t[b] = std::exp(-tau[b]);
  return t;
}

bool Transmittance::visible(const ScenePoint& from, const glm::dvec3& dir, double distance) const {
  if (!(distance > 0)) return true;
  const mesh::WalkResult r = walk_from(walker_, from, dir, distance, [](const mesh::RaySegment&) { return true; });
  return reached(r, distance, tolerance_);
}

}  // namespace vst::direct
