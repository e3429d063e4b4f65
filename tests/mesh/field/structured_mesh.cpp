#include "tests/mesh/field/structured_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace vst::mesh::testing {

std::uint64_t Random::bits() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Random::uniform() { return double(bits() >> 11) * 0x1p-53; }

int Random::integer(int lo, int hi) { return lo + int(bits() % std::uint64_t(hi - lo + 1)); }

glm::dvec3 Random::direction() {
  const double z = uniform(-1, 1), phi = uniform(0, 2 * std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

glm::dvec3 Random::point_in(const Box& b) {
  return {uniform(b.lo.x, b.hi.x), uniform(b.lo.y, b.hi.y), uniform(b.lo.z, b.hi.z)};
}

std::int32_t StructuredDomain::node_point(int i, int j, int k) const {
  const glm::ivec3 n = node_dims();
  return point_of_node[(std::size_t(k) * n.y + j) * n.x + i];
}

bool StructuredDomain::in_fluid(const glm::dvec3& p) const {
  for (int a = 0; a < 3; ++a)
    if (p[a] < enclosure.lo[a] || p[a] > enclosure.hi[a]) return false;
  for (const Box& b : obstructions)
    if (p.x > b.lo.x && p.x < b.hi.x && p.y > b.lo.y && p.y < b.hi.y && p.z > b.lo.z && p.z < b.hi.z) return false;
  return true;
}

namespace {

// Patches: one per wall plane; every boundary face of a structured domain is axis-aligned.
void assign_wall_patches(StructuredDomain& d) {
  TetMesh& m = d.mesh;
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const auto& f = m.boundary_faces[b];
    const glm::dvec3 p0 = m.points[f[0]], p1 = m.points[f[1]], p2 = m.points[f[2]];
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (p0[a] == p1[a] && p0[a] == p2[a]) axis = a;
    if (axis < 0) throw std::logic_error("structured mesh: boundary face is not axis-aligned");
    const glm::dvec3 centroid = m.tet_centroid(std::size_t(m.boundary_face_tet[b]));
    const WallPlane plane{axis, p0[axis], centroid[axis] > p0[axis] ? 1 : -1};
    auto it = std::find(d.patch_planes.begin(), d.patch_planes.end(), plane);
    if (it == d.patch_planes.end()) {
      d.patch_planes.push_back(plane);
      Patch patch;
      patch.material = 0;
      patch.normal[axis] = -plane.fluid_side;
      patch.surface = int(d.patch_planes.size()) - 1;  // one planar surface per wall plane
      m.patches.push_back(patch);
      it = d.patch_planes.end() - 1;
    }
    const std::size_t p = std::size_t(it - d.patch_planes.begin());
    m.boundary_face_patch[b] = std::int32_t(p);
    m.patches[p].area += m.boundary_face_area(b);
  }
}

}  // namespace

StructuredDomain make_structured_domain(const StructuredDomainOptions& o) {
  StructuredDomain d;
  Random rng(o.seed);
  d.enclosure = {o.corner, o.corner + o.size};
  for (int a = 0; a < 3; ++a) {
    std::vector<double> widths(std::size_t(o.cells[a]));
    double total = 0;
    for (double& w : widths) total += (w = 1 + o.width_variation * rng.uniform(-1, 1));
    auto& x = d.nodes[a];
    x.resize(widths.size() + 1);
    x.front() = o.corner[a];
    for (std::size_t i = 0; i < widths.size(); ++i) x[i + 1] = x[i] + o.size[a] * widths[i] / total;
    x.back() = o.corner[a] + o.size[a];  // the wall exactly where the enclosure says
  }
  const glm::ivec3 nc = o.cells;
  std::vector<char> fluid(std::size_t(nc.x) * nc.y * nc.z, 1);
  auto cell = [&](int i, int j, int k) { return (std::size_t(k) * nc.y + j) * nc.x + i; };
  for (int b = 0; b < o.obstructions; ++b) {
    glm::ivec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      const int extent = rng.integer(1, std::max(1, nc[a] / 3));
      lo[a] = rng.integer(0, nc[a] - extent);
      hi[a] = lo[a] + extent;
    }
    d.obstructions.push_back(
        {{d.nodes[0][lo.x], d.nodes[1][lo.y], d.nodes[2][lo.z]}, {d.nodes[0][hi.x], d.nodes[1][hi.y], d.nodes[2][hi.z]}});
    for (int k = lo.z; k < hi.z; ++k)
      for (int j = lo.y; j < hi.y; ++j)
        for (int i = lo.x; i < hi.x; ++i) fluid[cell(i, j, k)] = 0;
  }
  for (const Box& b : o.boxes) {
    d.obstructions.push_back(b);
    for (int k = 0; k < nc.z; ++k)
      for (int j = 0; j < nc.y; ++j)
        for (int i = 0; i < nc.x; ++i) {
          const glm::dvec3 c(0.5 * (d.nodes[0][i] + d.nodes[0][i + 1]), 0.5 * (d.nodes[1][j] + d.nodes[1][j + 1]),
                             0.5 * (d.nodes[2][k] + d.nodes[2][k + 1]));
          if (c.x > b.lo.x && c.x < b.hi.x && c.y > b.lo.y && c.y < b.hi.y && c.z > b.lo.z && c.z < b.hi.z)
            fluid[cell(i, j, k)] = 0;
        }
  }
  if (std::count(fluid.begin(), fluid.end(), 1) == 0) throw std::logic_error("structured mesh: no fluid cell");

  // Nodes used by fluid cells become points; interior ones (all 8 cells around them fluid)
  // may be jittered, which keeps the domain exactly the box minus boxes.
  const glm::ivec3 nn = nc + 1;
  d.point_of_node.assign(std::size_t(nn.x) * nn.y * nn.z, -1);
  auto node = [&](int i, int j, int k) { return (std::size_t(k) * nn.y + j) * nn.x + i; };
  for (int k = 0; k < nn.z; ++k)
    for (int j = 0; j < nn.y; ++j)
      for (int i = 0; i < nn.x; ++i) {
        int around = 0, fluid_around = 0;
        for (int c = 0; c < 8; ++c) {
          const int ci = i - 1 + (c & 1), cj = j - 1 + ((c >> 1) & 1), ck = k - 1 + ((c >> 2) & 1);
          if (ci < 0 || cj < 0 || ck < 0 || ci >= nc.x || cj >= nc.y || ck >= nc.z) continue;
          ++around;
          fluid_around += fluid[cell(ci, cj, ck)];
        }
        if (fluid_around == 0) continue;
        glm::dvec3 p{d.nodes[0][i], d.nodes[1][j], d.nodes[2][k]};
        if (o.node_jitter > 0 && around == 8 && fluid_around == 8) {
          const int idx[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) {
            const auto& x = d.nodes[a];
            const double h = std::min(x[idx[a]] - x[idx[a] - 1], x[idx[a] + 1] - x[idx[a]]);
            p[a] += o.node_jitter * h * rng.uniform(-1, 1);
          }
        }
        d.point_of_node[node(i, j, k)] = std::int32_t(d.mesh.points.size());
        d.mesh.points.push_back(p);
      }

  // Kuhn split: one tet per axis order (the path from corner 000 to 111), conforming because
  // every cell splits each of its faces along the diagonal through the face's lowest corner.
  static constexpr int kOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nc.z; ++k)
    for (int j = 0; j < nc.y; ++j)
      for (int i = 0; i < nc.x; ++i) {
        if (!fluid[cell(i, j, k)]) continue;
        for (const auto& order : kOrders) {
          glm::ivec3 c{i, j, k};
          std::array<std::int32_t, 4> tet;
          tet[0] = d.point_of_node[node(c.x, c.y, c.z)];
          for (int s = 0; s < 3; ++s) {
            c[order[s]] += 1;
            tet[s + 1] = d.point_of_node[node(c.x, c.y, c.z)];
          }
          d.mesh.tets.push_back(tet);
        }
      }
  build_connectivity(d.mesh);
  assign_wall_patches(d);
  validate_topology(d.mesh);
  return d;
}

namespace {
TetMesh finish_hand_built(TetMesh m) {
  build_connectivity(m);
  m.patches.assign(1, Patch{});
  std::fill(m.boundary_face_patch.begin(), m.boundary_face_patch.end(), 0);
  validate_topology(m);
  return m;
}
}  // namespace

TetMesh make_single_tet() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 3}};
  return finish_hand_built(m);
}

TetMesh make_two_tets() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.tets = {{0, 1, 2, 3}, {4, 1, 3, 2}};
  return finish_hand_built(m);
}

namespace {
bool same_t(double a, double b) { return std::abs(a - b) <= 1e-12 * (1 + std::abs(a) + std::abs(b)); }

void add_plane(WallHit& hit, const WallPlane& plane) {
  if (std::find(hit.planes.begin(), hit.planes.end(), plane) == hit.planes.end()) hit.planes.push_back(plane);
}
}  // namespace

WallHit enclosure_exit(const Box& enclosure, const glm::dvec3& o, const glm::dvec3& dir) {
  WallHit hit;
  hit.t = std::numeric_limits<double>::infinity();
  double t_axis[3];
  for (int a = 0; a < 3; ++a) {
    t_axis[a] = std::numeric_limits<double>::infinity();
    if (dir[a] == 0) continue;
    t_axis[a] = ((dir[a] > 0 ? enclosure.hi[a] : enclosure.lo[a]) - o[a]) / dir[a];
    hit.t = std::min(hit.t, t_axis[a]);
  }
  for (int a = 0; a < 3; ++a)
    if (dir[a] != 0 && same_t(t_axis[a], hit.t))
      add_plane(hit, {a, dir[a] > 0 ? enclosure.hi[a] : enclosure.lo[a], dir[a] > 0 ? -1 : 1});
  return hit;
}

std::optional<WallHit> box_entry(const Box& b, const glm::dvec3& o, const glm::dvec3& dir, bool closed) {
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  double t_axis[3];
  for (int a = 0; a < 3; ++a) {
    t_axis[a] = -std::numeric_limits<double>::infinity();
    if (dir[a] == 0) {
      const bool outside = closed ? (o[a] < b.lo[a] || o[a] > b.hi[a]) : (o[a] <= b.lo[a] || o[a] >= b.hi[a]);
      if (outside) return std::nullopt;
      continue;
    }
    const double t1 = (b.lo[a] - o[a]) / dir[a], t2 = (b.hi[a] - o[a]) / dir[a];
    t_axis[a] = std::min(t1, t2);
    t_near = std::max(t_near, t_axis[a]);
    t_far = std::min(t_far, std::max(t1, t2));
  }
  // A ray that only touches an edge or corner has t_near = t_far up to rounding: that is a
  // hit for the closed box and a miss for the open one.
  const double touch = 1e-12 * (1 + std::abs(t_far));
  if (!(t_far > 0) || !(closed ? t_near <= t_far + touch : t_near < t_far - touch)) return std::nullopt;
  // Every axis whose slab the ray enters at t_near bounds the face (edge, corner) it hits.
  WallHit hit;
  hit.t = std::max(t_near, 0.0);
  for (int a = 0; a < 3; ++a)
    if (dir[a] != 0 && same_t(t_axis[a], t_near)) add_plane(hit, {a, dir[a] > 0 ? b.lo[a] : b.hi[a], dir[a] > 0 ? -1 : 1});
  return hit;
}

WallHit first_wall_hit(const StructuredDomain& dom, const glm::dvec3& o, const glm::dvec3& dir, bool closed) {
  WallHit hit = enclosure_exit(dom.enclosure, o, dir);
  for (const Box& b : dom.obstructions) {
    const auto entry = box_entry(b, o, dir, closed);
    if (!entry) continue;
    if (same_t(entry->t, hit.t)) {
      hit.t = std::min(hit.t, entry->t);
      for (const auto& p : entry->planes) add_plane(hit, p);
    } else if (entry->t < hit.t) {
      hit = *entry;
    }
  }
  return hit;
}

}  // namespace vst::mesh::testing
