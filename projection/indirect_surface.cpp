#include "projection/indirect_surface.h"

#include <algorithm>
#include <numbers>

#include <glm/geometric.hpp>

namespace vst::projection {

IndirectSurface::IndirectSurface(const mesh::TetMesh& mesh, const SurfaceShading& surfaces,
                                 const solver::FrameSolution& frame, int num_bands)
    : mesh_(&mesh), surfaces_(&surfaces), bands_(num_bands) {
  const std::size_t F = mesh.boundary_faces.size(), nb = std::size_t(num_bands);
  // Step 1: the faces around every vertex (CSR), boundary faces only.
  std::vector<std::uint32_t> start(mesh.points.size() + 1, 0);
  for (const auto& f : mesh.boundary_faces)
    for (std::int32_t v : f) ++start[std::size_t(v) + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<std::uint32_t> faces(start.back()), fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < F; ++f)
    for (std::int32_t v : mesh.boundary_faces[f]) faces[fill[std::size_t(v)]++] = std::uint32_t(f);

  // Step 2: per face and band the collided irradiance E_c = pi L / rho of its patch (rho > 0).
  std::vector<double> area(F), E(F * nb, 0.0), weight(F * nb, 0.0);
  for (std::size_t f = 0; f < F; ++f) {
    area[f] = mesh.boundary_face_area(f);
    const std::size_t p = std::size_t(mesh.boundary_face_patch[f]);
    const PatchShading& s = surfaces.patch(std::int32_t(p));
    for (std::size_t b = 0; b < nb; ++b) {
      const double rho = s.open ? 0.0 : s.reflectance[int(b)];
      if (rho > 0) {
        E[f * nb + b] = std::numbers::pi * frame.patch_radiance[p * nb + b] / rho;
        weight[f * nb + b] = area[f];
      }
    }
  }

  // Step 3: corner values, area-weighted over the faces of the same planar surface.
  corner_E_.assign(F * 3 * nb, 0.0);
  for (std::size_t f = 0; f < F; ++f) {
    const int surface = mesh.patches[std::size_t(mesh.boundary_face_patch[f])].surface;
    for (int c = 0; c < 3; ++c) {
      const std::size_t v = std::size_t(mesh.boundary_faces[f][std::size_t(c)]);
      for (std::size_t b = 0; b < nb; ++b) {
        double sum = 0, wsum = 0;
        for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
          const std::size_t g = faces[i];
          if (mesh.patches[std::size_t(mesh.boundary_face_patch[g])].surface != surface) continue;
          sum += weight[g * nb + b] * E[g * nb + b];
          wsum += weight[g * nb + b];
        }
        corner_E_[(f * 3 + std::size_t(c)) * nb + b] = wsum > 0 ? sum / wsum : E[f * nb + b];
      }
    }
  }
}

void IndirectSurface::add_radiance(std::int32_t face, const glm::dvec3& x, double* L) const {
  const auto& tri = mesh_->boundary_faces[std::size_t(face)];
  const glm::dvec3 a = mesh_->points[std::size_t(tri[0])], b = mesh_->points[std::size_t(tri[1])],
                   c = mesh_->points[std::size_t(tri[2])];
  // Barycentric coordinates of x (projected onto the triangle's plane), clamped to the
  // triangle: the hit point lies on it up to rounding.
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double nn = glm::dot(n, n);
  double w1 = nn > 0 ? glm::dot(glm::cross(x - a, c - a), n) / nn : 1.0 / 3;
  double w2 = nn > 0 ? glm::dot(glm::cross(b - a, x - a), n) / nn : 1.0 / 3;
  w1 = std::clamp(w1, 0.0, 1.0);
  w2 = std::clamp(w2, 0.0, 1.0 - w1);
  const double w0 = 1.0 - w1 - w2;
  const std::int32_t p = mesh_->boundary_face_patch[std::size_t(face)];
  const PatchShading& s = surfaces_->patch(p);
  if (s.open) return;
  const std::size_t nb = std::size_t(bands_), base = std::size_t(face) * 3 * nb;
  for (std::size_t k = 0; k < nb; ++k) {
    const double Ec = w0 * corner_E_[base + k] + w1 * corner_E_[base + nb + k] + w2 * corner_E_[base + 2 * nb + k];
    L[k] += s.reflectance[int(k)] * Ec / std::numbers::pi;
  }
}

}  // namespace vst::projection
