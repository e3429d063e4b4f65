#include "tests/solver/montecarlo/mc_scene.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "solver/optics/phase.h"

namespace vst::montecarlo::testing {

std::int32_t wall_face(const mesh::TetMesh& m, const glm::dvec3& p) {
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const auto& f = m.boundary_faces[b];
    const glm::dvec3 a = m.points[std::size_t(f[0])], c = m.points[std::size_t(f[1])], d = m.points[std::size_t(f[2])];
    const glm::dvec3 n = glm::cross(c - a, d - a);
    const double area2 = glm::length(n);
    if (std::abs(glm::dot(p - a, n)) > 1e-12 * area2) continue;
    const double w0 = glm::dot(glm::cross(c - p, d - p), n), w1 = glm::dot(glm::cross(d - p, a - p), n),
                 w2 = glm::dot(glm::cross(a - p, c - p), n);
    if (w0 >= 0 && w1 >= 0 && w2 >= 0) return std::int32_t(b);
  }
  return -1;
}

std::int32_t patch_with_normal(const mesh::TetMesh& m, const glm::dvec3& n) {
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    if (glm::dot(m.patches[p].normal, n) > 0.999) return std::int32_t(p);
  return -1;
}

direct::MediumOptics band_medium(std::size_t tets, const std::vector<double>& kappa, const std::vector<double>& sigma_s,
                                 const std::vector<double>& g, const std::vector<double>& emission) {
  std::vector<optics::PhaseFunction> phase;
  for (double gi : g)
    phase.push_back(gi == 0 ? optics::PhaseFunction(optics::IsotropicPhase{})
                            : optics::PhaseFunction(optics::HenyeyGreensteinPhase(gi)));
  return direct::MediumOptics::homogeneous(tets, kappa, sigma_s, std::move(phase), emission);
}

double corner_rectangle_irradiance(double a, double b, double h) {
  const double X = a / h, Y = b / h;
  const double sx = std::sqrt(1 + X * X), sy = std::sqrt(1 + Y * Y);
  const double F = (X / sx * std::atan(Y / sx) + Y / sy * std::atan(X / sy)) / (2 * std::numbers::pi);
  return std::numbers::pi * F;
}

}  // namespace vst::montecarlo::testing
