// build_boundary(): the exact boundary (exact_boundary.cpp) remeshed to the target edge with
// CGAL's isotropic remeshing over the inexact kernel (Epick: exact predicates on doubles).
//
// The remeshing must not change the geometry: the tetrahedra have to fill exactly the exact
// fluid volume. So every edge between two different planar groups is a constraint, and the
// groups are the face patches. That is stricter than PMP::detect_sharp_edges with an angle
// bound, which would let the remesher smooth across the shallow edges of a faceted imported
// mesh (and so change its volume); here an edge is "sharp" whenever its two faces are not
// exactly coplanar, which the exact stage has already decided. Vertices where a group border
// bends (corners of a wall, of a sign) are fixed; along straight border segments vertices
// may be added, removed and slid, which keeps the segments straight.
#include "mesh/geometry/boundary.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/geometry/exact_boundary.h"

namespace vst::mesh {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Vertex = Mesh::Vertex_index;
using Edge = Mesh::Edge_index;
using Face = Mesh::Face_index;
using Halfedge = Mesh::Halfedge_index;

// Remeshing passes (split, collapse, flip, relax, project). Three give regular triangles on
// the planar walls of a room; more change little.
constexpr unsigned kRemeshIterations = 3;
// The remeshed surface must enclose the exact volume up to round-off of the vertex
// coordinates (vertices move only within their planes and along straight borders).
constexpr double kVolumeTolerance = 1e-9;
// Two boundary points closer than this (relative to the bounding-box diagonal) are one point
// that rounding split in two (see merge_near_duplicates).
constexpr double kNearDuplicate = 1e-9;

double divergence_volume(const std::vector<glm::dvec3>& p, const std::vector<std::array<std::int32_t, 3>>& t) {
  double six_volume = 0;
  for (const auto& f : t) {
    const glm::dvec3 &a = p[f[0]], &b = p[f[1]], &c = p[f[2]];
    six_volume += a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
  }
  return six_volume / 6;
}

// A vertex may move (along its border) only if it has no constrained edge or exactly two
// that continue each other in a straight line.
bool is_fixed_corner(const Mesh& m, Vertex v, const Mesh::Property_map<Edge, bool>& constrained) {
  std::vector<Vertex> ends;
  for (const Halfedge h : CGAL::halfedges_around_target(v, m))
    if (constrained[m.edge(h)]) ends.push_back(m.source(h));
  if (ends.empty()) return false;
  if (ends.size() != 2) return true;
  const Point &a = m.point(ends[0]), &b = m.point(v), &c = m.point(ends[1]);
  return !(CGAL::collinear(a, b, c) && CGAL::collinear_are_strictly_ordered_along_line(a, b, c));
}

// Distinct exact points of the booleans can round to doubles 1e-17 m apart (a box's face
// diagonal crossing a prism's vertical edge at a vertex: (0.5, 0, 0.3) and
// (0.49999999999999994, 1.4e-17, 0.3)). TetGen 1.5.0 fails on such pairs (insphere_s()
// assertions, lost facets), so they become one point: the lower index is kept, triangles
// that degenerate (two equal corners: the slivers along the tiny edge) are dropped. Moves
// the geometry by less than kNearDuplicate of its size; returns the number of merged points.
std::size_t merge_near_duplicates(ExactBoundary& e) {
  const std::size_t n = e.points.size();
  if (n == 0) return 0;
  glm::dvec3 lo = e.points[0], hi = e.points[0];
  for (const auto& p : e.points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double tiny = kNearDuplicate * glm::length(hi - lo);
  std::vector<std::int32_t> order(n), root(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = root[i] = std::int32_t(i);
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return e.points[a].x < e.points[b].x; });
  auto find = [&](std::int32_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  std::size_t merged = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n && e.points[order[j]].x - e.points[order[i]].x <= tiny; ++j) {
      if (glm::length(e.points[order[j]] - e.points[order[i]]) > tiny) continue;
      const std::int32_t a = find(order[i]), b = find(order[j]);
      if (a == b) continue;
      root[std::max(a, b)] = std::min(a, b);
      ++merged;
    }
  if (merged == 0) return 0;
  std::vector<std::array<std::int32_t, 3>> triangles;
  std::vector<std::int32_t> groups;
  for (std::size_t t = 0; t < e.triangles.size(); ++t) {
    std::array<std::int32_t, 3> f = e.triangles[t];
    for (auto& v : f) v = find(v);
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    triangles.push_back(f);
    groups.push_back(e.triangle_group[t]);
  }
  e.triangles = std::move(triangles);
  e.triangle_group = std::move(groups);
  return merged;  // the merged points stay in e.points, unreferenced (canonicalise drops them)
}

// The exact booleans return the same triangles in an order that depends on the process's
// heap (CGAL's box intersection breaks ties by box address), and TetGen's mesh depends on the
// order of its input: the corridor gave 17,769 tets in a fresh process and 18,020 in every
// later call of the same process. So points are renumbered by their coordinates
// (lexicographic; unreferenced points dropped) and triangles ordered by their renumbered
// corners (each rotated to start at its lowest corner, orientation kept). Returns the old
// index of each triangle in the new order.
std::vector<std::size_t> canonical_order(std::vector<glm::dvec3>& points,
                                         std::vector<std::array<std::int32_t, 3>>& triangles) {
  std::vector<char> used(points.size(), 0);
  for (const auto& t : triangles)
    for (const std::int32_t v : t) used[std::size_t(v)] = 1;
  std::vector<std::int32_t> by_position;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (used[i]) by_position.push_back(std::int32_t(i));
  auto less = [&](std::int32_t a, std::int32_t b) {
    const glm::dvec3 &p = points[std::size_t(a)], &q = points[std::size_t(b)];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return a < b;
  };
  std::sort(by_position.begin(), by_position.end(), less);
  std::vector<std::int32_t> new_index(points.size(), -1);
  std::vector<glm::dvec3> sorted_points(by_position.size());
  for (std::size_t i = 0; i < by_position.size(); ++i) {
    new_index[std::size_t(by_position[i])] = std::int32_t(i);
    sorted_points[i] = points[std::size_t(by_position[i])];
  }
  points = std::move(sorted_points);
  for (auto& t : triangles) {
    for (auto& v : t) v = new_index[std::size_t(v)];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  }
  std::vector<std::size_t> order(triangles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return triangles[a] < triangles[b]; });
  std::vector<std::array<std::int32_t, 3>> sorted_triangles(triangles.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted_triangles[i] = triangles[order[i]];
  triangles = std::move(sorted_triangles);
  return order;
}

template <class T>
void permute(std::vector<T>& values, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = values[order[i]];
  values = std::move(out);
}

// canonical_order for the exact boundary, with the groups renumbered by first use.
void canonicalise(ExactBoundary& e) {
  permute(e.triangle_group, canonical_order(e.points, e.triangles));
  std::vector<std::int32_t> new_group(e.groups.size(), -1);
  std::vector<ExactSurfaceGroup> groups;
  for (auto& g : e.triangle_group) {
    if (new_group[std::size_t(g)] < 0) {
      new_group[std::size_t(g)] = std::int32_t(groups.size());
      groups.push_back(e.groups[std::size_t(g)]);
    }
    g = new_group[std::size_t(g)];
  }
  e.groups = std::move(groups);
}

}  // namespace

BoundarySurface build_boundary(const Case& c) {
  ExactBoundary exact = build_exact_boundary(c);
  merge_near_duplicates(exact);
  canonicalise(exact);
  const double target_edge = c.mesh.surface_edge > 0 ? c.mesh.surface_edge : 0.5 * c.mesh.patch_size;
  if (!(target_edge > 0))
    throw Error(ErrorCategory::CaseFile, "mesh.patch_size and mesh.surface_edge must be positive", c.mesh.where);

  // Step 1: the exact surface as an Epick mesh, each face tagged with its planar group.
  Mesh m;
  for (const auto& p : exact.points) m.add_vertex(Point(p.x, p.y, p.z));
  auto group = m.add_property_map<Face, std::int32_t>("f:group", -1).first;
  for (std::size_t i = 0; i < exact.triangles.size(); ++i) {
    const auto& t = exact.triangles[i];
    const Face f = m.add_face(Vertex(t[0]), Vertex(t[1]), Vertex(t[2]));
    require(f != Mesh::null_face(), "the exact boundary is a manifold triangle surface");
    group[f] = exact.triangle_group[i];
  }
  require(CGAL::is_closed(m), "the exact boundary is closed");

  // Step 2: constraints. Group borders are constrained edges and patch borders (both maps
  // given, so CGAL neither flips nor smooths across them); bending border vertices are fixed.
  auto constrained = m.add_property_map<Edge, bool>("e:constrained", false).first;
  for (const Edge e : m.edges()) constrained[e] = group[m.face(m.halfedge(e, 0))] != group[m.face(m.halfedge(e, 1))];
  auto fixed = m.add_property_map<Vertex, bool>("v:fixed", false).first;
  for (const Vertex v : m.vertices()) fixed[v] = is_fixed_corner(m, v, constrained);

  // Step 3: isotropic remeshing (CGAL PMP manual, "Isotropic remeshing"). protect_constraints
  // is off so that long border edges (a 5 m wall edge) are split to the target length;
  // relax_constraints lets border vertices slide along their straight segments.
  PMP::isotropic_remeshing(faces(m), target_edge, m,
                           CGAL::parameters::number_of_iterations(kRemeshIterations)
                               .face_patch_map(group)
                               .edge_is_constrained_map(constrained)
                               .vertex_is_constrained_map(fixed)
                               .protect_constraints(false)
                               .relax_constraints(true));
  m.collect_garbage();
  require(CGAL::is_closed(m), "remeshing keeps the boundary closed");

  // Step 4: back to the project's types.
  BoundarySurface out;
  out.exact_volume = exact.volume;
  out.exact_area = exact.area;
  out.points.reserve(m.number_of_vertices());
  for (const Vertex v : m.vertices()) {
    const Point& p = m.point(v);
    out.points.emplace_back(p.x(), p.y(), p.z());
  }
  for (const Face f : m.faces()) {
    const Halfedge h = m.halfedge(f);
    out.triangles.push_back({std::int32_t(m.source(h)), std::int32_t(m.target(h)), std::int32_t(m.target(m.next(h)))});
    const std::int32_t g = group[f];
    require(g >= 0 && std::size_t(g) < exact.groups.size(), "remeshed faces keep their planar group");
    out.triangle_material.push_back(exact.groups[g].material);
    out.triangle_region.push_back(exact.groups[g].region);
    out.triangle_surface.push_back(g);
  }

  // The remesher's output order is deterministic for a canonical input, but sorting again
  // makes TetGen's input independent of CGAL's internals.
  const std::vector<std::size_t> order = canonical_order(out.points, out.triangles);
  permute(out.triangle_material, order);
  permute(out.triangle_region, order);
  permute(out.triangle_surface, order);

  const double volume = divergence_volume(out.points, out.triangles);
  if (!(std::abs(volume - exact.volume) <= kVolumeTolerance * exact.volume))
    throw Error(ErrorCategory::Geometry,
                "remeshing the boundary changed the fluid volume from " + std::to_string(exact.volume) + " to " +
                    std::to_string(volume) + " m^3");
  return out;
}

}  // namespace vst::mesh
