#include "tests/solver/direct/scenes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/lights/make_light.h"
#include "solver/optics/phase.h"

namespace vst::direct::testing {

mesh::TetMesh box_mesh(glm::ivec3 cells, glm::dvec3 corner, glm::dvec3 size, const std::vector<Box>& obstructions,
                       double node_jitter, std::uint64_t seed) {
  mesh::testing::StructuredDomainOptions o;
  o.cells = cells;
  o.corner = corner;
  o.size = size;
  o.node_jitter = obstructions.empty() ? node_jitter : 0.0;
  o.seed = seed;
  mesh::TetMesh m = mesh::testing::make_structured_domain(o).mesh;
  if (obstructions.empty()) return m;
  // Drop the tets of cells inside an obstruction (a Kuhn tet's centroid lies in its cell).
  std::vector<std::array<std::int32_t, 4>> kept;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const glm::dvec3 c = m.tet_centroid(t);
    bool inside = false;
    for (const Box& b : obstructions)
      inside = inside || (c.x > b.lo.x && c.x < b.hi.x && c.y > b.lo.y && c.y < b.hi.y && c.z > b.lo.z && c.z < b.hi.z);
    if (!inside) kept.push_back(m.tets[t]);
  }
  mesh::TetMesh out;
  out.points = m.points;
  out.tets = std::move(kept);
  mesh::build_connectivity(out);
  // One patch per wall plane (axis, coordinate, side of the fluid), as the structured generator does.
  struct Plane {
    int axis;
    double x;
    int side;
  };
  std::vector<Plane> planes;
  for (std::size_t b = 0; b < out.boundary_faces.size(); ++b) {
    const auto& f = out.boundary_faces[b];
    const glm::dvec3 p0 = out.points[std::size_t(f[0])], p1 = out.points[std::size_t(f[1])],
                     p2 = out.points[std::size_t(f[2])];
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (p0[a] == p1[a] && p0[a] == p2[a]) axis = a;
    if (axis < 0) throw std::logic_error("box_mesh: boundary face not axis-aligned");
    const int side = out.tet_centroid(std::size_t(out.boundary_face_tet[b]))[axis] > p0[axis] ? 1 : -1;
    auto it = std::find_if(planes.begin(), planes.end(),
                           [&](const Plane& p) { return p.axis == axis && p.x == p0[axis] && p.side == side; });
    if (it == planes.end()) {
      planes.push_back({axis, p0[axis], side});
      mesh::Patch patch;
      patch.material = 0;
      patch.normal[axis] = -side;
      out.patches.push_back(patch);
      it = planes.end() - 1;
    }
    const std::size_t p = std::size_t(it - planes.begin());
    out.boundary_face_patch[b] = std::int32_t(p);
    out.patches[p].area += out.boundary_face_area(b);
  }
  mesh::validate_topology(out);
  return out;
}

MediumOptics grey_medium(std::size_t num_tets, double kappa, double sigma_s, double g) {
  std::vector<optics::PhaseFunction> phase{g == 0 ? optics::PhaseFunction(optics::IsotropicPhase{})
                                                  : optics::PhaseFunction(optics::HenyeyGreensteinPhase(g))};
  const double k[1] = {kappa}, s[1] = {sigma_s};
  return MediumOptics::homogeneous(num_tets, k, s, std::move(phase));
}

std::vector<PathSegment> walk_path(const mesh::TetWalker& walker, const glm::dvec3& o, const glm::dvec3& d) {
  std::vector<PathSegment> path;
  walker.walk(o, d, 1e9, -1, [&](const mesh::RaySegment& s) {
    if (s.t1 > s.t0) path.push_back({s.tet, s.t0, s.t1});
    return true;
  });
  return path;
}

SceneLights panel_lights(const glm::dvec3& lo, const glm::dvec3& hi, double luminance, const glm::dvec3& normal,
                         const optics::BandSet& bands, const std::string& texture) {
  SurfaceRegion region;
  region.name = "panel";
  region.lo = lo;
  region.hi = hi;
  Material mat;
  mat.name = "panel";
  mat.luminance = luminance;
  mat.texture = texture;
  SceneLights lights;
  lights.add(lights::make_surface_emitter(region, mat, normal, bands));
  return lights;
}

double corner_view_factor(double a, double b, double c) {
  const double A = a / c, B = b / c, sa = std::sqrt(1 + A * A), sb = std::sqrt(1 + B * B);
  return (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2 * std::numbers::pi);
}

}  // namespace vst::direct::testing
