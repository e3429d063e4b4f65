#include "tests/solver/zone/zone_scene.h"

#include <cmath>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>

#include "solver/optics/phase.h"
#include "tests/mesh/field/structured_mesh.h"

namespace vst::zone::testing {

mesh::TetMesh zone_box(glm::ivec3 cells, glm::dvec3 size, int split, double node_jitter, std::uint64_t seed) {
  mesh::testing::StructuredDomainOptions o;
  o.cells = cells;
  o.size = size;
  o.node_jitter = node_jitter;
  o.seed = seed;
  mesh::TetMesh m = mesh::testing::make_structured_domain(o).mesh;
  // Re-cut: (old wall patch, cell u, cell v) of the face centroid on the wall's two other axes.
  std::map<std::tuple<int, int, int>, int> id;
  std::vector<int> patch_of_face(m.boundary_faces.size());
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const auto& f = m.boundary_faces[b];
    const glm::dvec3 c = (m.points[std::size_t(f[0])] + m.points[std::size_t(f[1])] + m.points[std::size_t(f[2])]) / 3.0;
    const glm::dvec3 n = m.boundary_face_normal(b);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(n[a]) > std::abs(n[axis])) axis = a;
    const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
    const int iu = std::min(split - 1, int(std::floor(c[ua] / size[ua] * split)));
    const int iv = std::min(split - 1, int(std::floor(c[va] / size[va] * split)));
    const auto key = std::make_tuple(m.boundary_face_patch[b], iu, iv);
    auto it = id.find(key);
    if (it == id.end()) it = id.emplace(key, int(id.size())).first;
    patch_of_face[b] = it->second;
  }
  m.patches.assign(id.size(), mesh::Patch{});
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    mesh::Patch& p = m.patches[std::size_t(patch_of_face[b])];
    const auto& f = m.boundary_faces[b];
    const double A = m.boundary_face_area(b);
    const glm::dvec3 c = (m.points[std::size_t(f[0])] + m.points[std::size_t(f[1])] + m.points[std::size_t(f[2])]) / 3.0;
    p.material = 0;
    p.area += A;
    p.normal += A * m.boundary_face_normal(b);
    p.centroid += A * c;
    m.boundary_face_patch[b] = patch_of_face[b];
  }
  for (auto& p : m.patches) {
    p.normal = glm::normalize(p.normal);
    p.centroid /= p.area;
  }
  return m;
}

direct::MediumOptics homogeneous(std::size_t num_tets, std::vector<double> kappa, std::vector<double> sigma_s,
                                 std::vector<double> emission) {
  std::vector<optics::PhaseFunction> phase(kappa.size(), optics::PhaseFunction(optics::IsotropicPhase{}));
  return direct::MediumOptics::homogeneous(num_tets, kappa, sigma_s, std::move(phase), emission);
}

Scene::Scene(mesh::TetMesh m, direct::MediumOptics med) : mesh(std::move(m)), medium(std::move(med)) {
  walker = std::make_unique<mesh::TetWalker>(mesh);
  problem.mesh = &mesh;
  problem.walker = walker.get();
  problem.medium = &medium;
  problem.num_bands = medium.num_bands();
  uniform_walls(0, 0);
}

void Scene::uniform_walls(double rho, double exitance) {
  const std::size_t n = mesh.patches.size() * std::size_t(problem.num_bands);
  problem.reflectance.assign(n, rho);
  problem.exitance.assign(n, exitance);
  problem.open.assign(mesh.patches.size(), 0);
}

}  // namespace vst::zone::testing
