// Evaluators for the image (view-ray) comparisons of validation/manifest.toml.
#include <cmath>
#include <glm/geometric.hpp>

#include "mesh/field/tet_walker.h"
#include "mesh/stage/mesh_stage.h"
#include "projection/camera.h"
#include "projection/gather.h"
#include "projection/surfaces.h"
#include "solver/direct/medium_optics.h"
#include "solver/optics/bands.h"
#include "validation/scene.h"
#include "validation/validate.h"

namespace vst::validation {

// Luminance of every pixel centre of the case's first camera looking at the emitting wall
// x = x_max of the enclosure, against Beer-Lambert: L_Y = L e^{-K d}, with d the exact
// distance from the camera to the plane along the pixel ray and K the homogeneous extinction.
Evaluation view_emitting_wall(const Case& c) {
  if (c.cameras.empty() || c.enclosures.size() != 1 || c.medium.type == MediumSettings::Type::Grid)
    throw Error(ErrorCategory::CaseFile, "view_emitting_wall needs one enclosure, a camera and no grid medium",
                {c.file.string()});
  double L = -1;
  for (const auto& m : c.materials)
    if (m.luminance > 0) L = m.luminance;
  if (L <= 0) throw Error(ErrorCategory::CaseFile, "view_emitting_wall needs an emitting material", {c.file.string()});
  const double K = homogeneous_extinction(c);
  const ValidationScene scene(c);
  const projection::Gatherer gatherer(scene.gather_scene(false));
  const projection::CameraModel camera(c.cameras[0]);
  const std::int32_t start = scene.walker.locate(c.cameras[0].position);
  if (start < 0) throw Error(ErrorCategory::CaseFile, "the camera is outside the domain", c.cameras[0].where);
  const double x_wall = c.enclosures[0].hi.x;
  Evaluation ev;
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) {
      const auto ray = camera.ray(x + 0.5, y + 0.5);
      const double d = (x_wall - ray.origin.x) / ray.dir.x;  // exact distance to the wall plane
      const auto s = gatherer.trace(ray.origin, ray.dir, start, std::uint64_t(y) * 65536u + std::uint64_t(x));
      ev.computed.push_back(scene.bands.luminance(s.radiance));
      ev.reference.push_back(L * std::exp(-K * d));
    }
  ev.note = std::to_string(ev.computed.size()) + " pixels, " + std::to_string(scene.file.mesh.num_tets()) + " tets";
  return ev;
}

}  // namespace vst::validation

namespace vst::validation {

namespace {
// Distance from o along unit d to the inside wall of the box [lo, hi] (o inside).
double exit_distance(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi) {
  double t = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 0) t = std::min(t, (hi[a] - o[a]) / d[a]);
    if (d[a] < 0) t = std::min(t, (lo[a] - o[a]) / d[a]);
  }
  return t;
}
}  // namespace

// Single scattering of the case's point light in homogeneous isotropic smoke seen along each
// pixel ray of its first camera (black walls: nothing else reaches the eye), against the 1-D
// single-scatter integral L = ∫_0^d e^{-K s} sigma_s p I e^{-K r(s)} / r(s)^2 ds, p = 1/(4 pi),
// evaluated by composite Simpson in the equiangular variable s = t* + h tan(theta), which makes
// the integrand smooth (4000 intervals: quadrature error < 1e-8 relative).
Evaluation view_single_scatter(const Case& c) {
  if (c.cameras.empty() || c.lights.size() != 1 || c.lights[0].type != Light::Type::Point ||
      c.medium.type != MediumSettings::Type::Homogeneous || c.medium.asymmetry != 0 || c.enclosures.size() != 1)
    throw Error(ErrorCategory::CaseFile, "view_single_scatter needs one box, one point light, isotropic homogeneous smoke",
                {c.file.string()});
  const double K = homogeneous_extinction(c);
  const ValidationScene scene(c);
  const projection::Gatherer gatherer(scene.gather_scene(true));
  const projection::CameraModel camera(c.cameras[0]);
  const std::int32_t start = scene.walker.locate(c.cameras[0].position);
  const double sigma_s = c.medium.albedo * K, I = c.lights[0].intensity;
  const glm::dvec3 xl = c.lights[0].position;
  const int spp = c.cameras[0].samples_per_pixel;
  Evaluation ev;
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) {
      const auto ray = camera.ray(x + 0.5, y + 0.5);
      const double d = exit_distance(ray.origin, ray.dir, c.enclosures[0].lo, c.enclosures[0].hi);
      const double t_star = glm::dot(xl - ray.origin, ray.dir);
      const double h = glm::length(ray.origin + t_star * ray.dir - xl);
      const double a = std::atan2(-t_star, h), b = std::atan2(d - t_star, h);
      const int n = 4000;
      double sum = 0;
      for (int i = 0; i <= n; ++i) {
        const double th = a + (b - a) * i / n;
        const double s = t_star + h * std::tan(th), r = h / std::cos(th);
        // ds / r^2 = dtheta / h
        const double f = std::exp(-K * (s + r)) * sigma_s / (4 * M_PI) * I / h;
        sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
      }
      ev.reference.push_back(sum * (b - a) / (3 * n));
      double mean = 0;
      for (int k = 0; k < spp; ++k) {
        const auto s = gatherer.trace(ray.origin, ray.dir, start,
                                      (std::uint64_t(y) * 4096u + std::uint64_t(x)) * 1024u + std::uint64_t(k));
        mean += scene.bands.luminance(s.radiance) / spp;
      }
      ev.computed.push_back(mean);
    }
  ev.note = std::to_string(ev.computed.size()) + " pixels x " + std::to_string(spp) + " samples, " +
      std::to_string(scene.file.mesh.num_tets()) + " tets";
  return ev;
}

}  // namespace vst::validation
