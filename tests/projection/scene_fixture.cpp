#include "tests/projection/scene_fixture.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "solver/lights/point_light.h"

namespace vst::projection::testing {

BoxScene make_box_scene(const BoxSceneOptions& o) {
  BoxScene s;
  mesh::testing::StructuredDomainOptions d;
  d.cells = o.cells;
  d.size = o.size;
  d.node_jitter = o.node_jitter;
  d.boxes = o.obstructions;
  s.domain = mesh::testing::make_structured_domain(d);
  s.file.mesh = s.domain.mesh;
  for (mesh::Patch& p : s.file.mesh.patches) p.material = 0;
  Material wall;
  wall.name = "wall";
  wall.reflectance = Rgb(0.0);
  wall.emissivity = 1.0;
  wall.temperature = 0.0;
  s.c.materials.push_back(wall);
  s.file.material_names = {"wall"};
  s.c.title = "projection test box";
  s.c.solver.bands = o.bands;
  if (o.extinction >= 0) {
    s.c.medium.type = MediumSettings::Type::Homogeneous;
    s.c.medium.quantity = MediumSettings::Quantity::Extinction;
    s.c.medium.value = o.extinction;
    s.c.medium.albedo = o.albedo;
    s.c.medium.asymmetry = o.asymmetry;
    s.c.medium.temperature = o.gas_temperature;
    s.file.medium_quantity = MediumSettings::Quantity::Extinction;
    s.file.medium_times = {0.0};
    s.file.medium_frames = {std::vector<double>(s.file.mesh.num_tets(), o.extinction)};
  }
  return s;
}

int add_material(BoxScene& s, const Material& m) {
  s.c.materials.push_back(m);
  s.file.material_names.push_back(m.name);
  return static_cast<int>(s.c.materials.size()) - 1;
}

void set_wall_material(BoxScene& s, int axis, double coordinate, int material) {
  for (std::size_t p = 0; p < s.domain.patch_planes.size(); ++p) {
    const auto& plane = s.domain.patch_planes[p];
    if (plane.axis == axis && std::abs(plane.coordinate - coordinate) < 1e-12) s.file.mesh.patches[p].material = material;
  }
}

int add_region(BoxScene& s, const std::string& name, const glm::dvec3& lo, const glm::dvec3& hi, int material) {
  SurfaceRegion r;
  r.name = name;
  r.lo = lo;
  r.hi = hi;
  r.material = s.c.materials[static_cast<std::size_t>(material)].name;
  s.c.surfaces.push_back(r);
  const int region = static_cast<int>(s.c.surfaces.size()) - 1;
  const int axis = r.normal_axis();
  mesh::TetMesh& m = s.file.mesh;
  int patch = -1;
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const auto& f = m.boundary_faces[b];
    const glm::dvec3 c = (m.points[static_cast<std::size_t>(f[0])] + m.points[static_cast<std::size_t>(f[1])] +
                          m.points[static_cast<std::size_t>(f[2])]) /
        3.0;
    bool inside = std::abs(c[axis] - lo[axis]) < 1e-12;
    for (int a = 0; a < 3; ++a)
      if (a != axis) inside = inside && c[a] > lo[a] && c[a] < hi[a];
    if (!inside) continue;
    if (patch < 0) {
      mesh::Patch p = m.patches[static_cast<std::size_t>(m.boundary_face_patch[b])];
      p.material = material;
      p.region = region;
      p.area = 0;
      m.patches.push_back(p);
      patch = static_cast<int>(m.patches.size()) - 1;
    }
    m.patches[static_cast<std::size_t>(m.boundary_face_patch[b])].area -= m.boundary_face_area(b);
    m.boundary_face_patch[b] = patch;
    m.patches[static_cast<std::size_t>(patch)].area += m.boundary_face_area(b);
  }
  return region;
}

Camera pinhole(const std::string& name, glm::dvec3 position, glm::dvec3 look_at, double fov, int w, int h, int spp) {
  Camera c;
  c.name = name;
  c.position = position;
  c.look_at = look_at;
  c.up = {0, 0, 1};
  c.fov = fov;
  c.resolution = {w, h};
  c.samples_per_pixel = spp;
  return c;
}

std::unique_ptr<LitBoxScene> make_lit_box_scene(BoxScene s, const glm::dvec3& lamp, double intensity) {
  auto sc = std::make_unique<LitBoxScene>();
  sc->s = std::move(s);
  sc->walker = std::make_unique<mesh::TetWalker>(sc->s.file.mesh);
  sc->medium = direct::MediumOptics::from_mesh_file(sc->s.file, 0, sc->s.c.medium, sc->bands);
  sc->lights.add(std::make_unique<lights::PointLight>("lamp", lamp, intensity, sc->bands.emission(Rgb(1.0), 1.0)));
  sc->engine = std::make_unique<direct::DirectLight>(*sc->walker, sc->medium, sc->lights);
  sc->depth = std::make_unique<direct::LightDepth>(*sc->walker, sc->medium, sc->lights);
  sc->view = std::make_unique<direct::ViewDirect>(*sc->walker, sc->medium, sc->lights, *sc->depth);
  sc->surfaces = std::make_unique<SurfaceShading>(sc->s.c, sc->s.file, sc->bands);
  GatherScene g;
  g.walker = sc->walker.get();
  g.medium = &sc->medium;
  g.surfaces = sc->surfaces.get();
  g.direct = sc->engine.get();
  sc->stochastic = std::make_unique<Gatherer>(g);
  g.view_direct = sc->view.get();
  sc->deterministic = std::make_unique<Gatherer>(g);
  return sc;
}

}  // namespace vst::projection::testing
