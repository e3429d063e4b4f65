// Wall resolution graded towards point-like lights (light_grading.h): the size rule and the
// boundary triangles' longest-edge bisection.
#include "mesh/geometry/light_grading.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/geometry/boundary.h"

namespace vst::mesh {

double LightGrading::allowed_size(const std::function<glm::dvec3(const glm::dvec3&)>& nearest,
                                  const glm::dvec3& n) const {
  double allowed = std::numeric_limits<double>::infinity();
  if (!(grading > 0)) return allowed;
  for (const GradingLight& light : lights) {
    const glm::dvec3 p = nearest(light.position);
    const glm::dvec3 r = light.position - p;
    const double d = glm::length(r);
    // A light on the wall itself: only the floor bounds the cells it touches.
    if (!(d > 0)) return 0;
    // n points out of the fluid, so a light on the fluid side has r . n < 0.
    const double cos_theta = -glm::dot(r, n) / d;
    if (!(cos_theta > 0)) continue;
    const double i = light.relative_intensity ? light.relative_intensity(-r / d) : 1.0;
    const double w = cos_theta * i;
    if (!(w > 0)) continue;
    allowed = std::min(allowed, grading * d / std::sqrt(w));
  }
  return allowed;
}

bool LightGrading::must_split(double s, const std::function<glm::dvec3(const glm::dvec3&)>& nearest,
                              const glm::dvec3& n) const {
  return active() && s > floor_size && s > allowed_size(nearest, n);
}

glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c) {
  // Voronoi regions of the vertices, then of the edges, else the face (barycentric).
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

namespace {

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// The boundary's triangles with their edge adjacency, and the bisection that keeps it conforming.
class Bisector {
public:
  explicit Bisector(BoundarySurface& s) : s_(s) {
    for (std::size_t t = 0; t < s_.triangles.size(); ++t)
      for (int i = 0; i < 3; ++i) attach(edge(std::int32_t(t), i), std::int32_t(t));
  }

  std::uint64_t edge(std::int32_t t, int i) const {
    const auto& v = s_.triangles[std::size_t(t)];
    return edge_key(v[i], v[(i + 1) % 3]);
  }
  double length2(std::int32_t t, int i) const {
    const auto& v = s_.triangles[std::size_t(t)];
    const glm::dvec3 d = s_.points[std::size_t(v[(i + 1) % 3])] - s_.points[std::size_t(v[i])];
    return glm::dot(d, d);
  }
  // The longest edge; ties go to the smaller edge key so that both triangles of an edge agree.
  int longest(std::int32_t t) const {
    int best = 0;
    for (int i = 1; i < 3; ++i) {
      const double a = length2(t, i), b = length2(t, best);
      if (a > b || (a == b && edge(t, i) < edge(t, best))) best = i;
    }
    return best;
  }
  std::int32_t across(std::int32_t t, int i) const {
    const auto& pair = faces_.at(edge(t, i));
    return pair[0] == t ? pair[1] : pair[0];
  }

  // Bisects the longest edge on t's longest-edge propagation path (Rivara): walks to the
  // neighbour across the longest edge until that edge is the neighbour's longest too.
  void refine_step(std::int32_t t, std::vector<std::int32_t>& created) {
    for (std::size_t guard = 0; guard <= s_.triangles.size(); ++guard) {
      const int i = longest(t);
      const std::int32_t nb = across(t, i);
      if (nb < 0) throw Error(ErrorCategory::Internal, "light grading: the boundary surface is not closed");
      if (edge(nb, longest(nb)) == edge(t, i)) {
        bisect(edge(t, i), created);
        return;
      }
      t = nb;
    }
    throw Error(ErrorCategory::Internal, "light grading: a longest-edge path does not end");
  }

private:
  void attach(std::uint64_t e, std::int32_t t) {
    auto [it, created] = faces_.try_emplace(e, std::array<std::int32_t, 2>{t, -1});
    if (!created) {
      if (it->second[1] >= 0) throw Error(ErrorCategory::Internal, "light grading: an edge has more than two faces");
      it->second[1] = t;
    }
  }
  void replace(std::uint64_t e, std::int32_t from, std::int32_t to) {
    auto& pair = faces_.at(e);
    (pair[0] == from ? pair[0] : pair[1]) = to;
  }

  void bisect(std::uint64_t e, std::vector<std::int32_t>& created) {
    const auto pair = faces_.at(e);
    faces_.erase(e);
    const auto a = std::int32_t(e >> 32), b = std::int32_t(e & 0xffffffffu);
    const auto m = std::int32_t(s_.points.size());
    // The midpoint of a straight edge lies on both planes it borders: surfaces stay exact.
    s_.points.push_back(0.5 * (s_.points[std::size_t(a)] + s_.points[std::size_t(b)]));
    for (const std::int32_t t : pair) {
      const auto v = s_.triangles[std::size_t(t)];
      int i = 0;
      while (edge_key(v[i], v[(i + 1) % 3]) != e) ++i;
      const std::int32_t p = v[i], q = v[(i + 1) % 3], r = v[(i + 2) % 3];
      const auto half = std::int32_t(s_.triangles.size());
      s_.triangles[std::size_t(t)] = {p, m, r};  // orientation kept: (p, q, r) -> (p, m, r) + (m, q, r)
      s_.triangles.push_back({m, q, r});
      s_.triangle_material.push_back(s_.triangle_material[std::size_t(t)]);
      s_.triangle_region.push_back(s_.triangle_region[std::size_t(t)]);
      s_.triangle_surface.push_back(s_.triangle_surface[std::size_t(t)]);
      replace(edge_key(q, r), t, half);
      attach(edge_key(p, m), t);
      attach(edge_key(m, q), half);
      attach(edge_key(m, r), t);
      attach(edge_key(m, r), half);
      created.push_back(half);
    }
  }

  BoundarySurface& s_;
  std::unordered_map<std::uint64_t, std::array<std::int32_t, 2>> faces_;
};

}  // namespace

// Longest triangle edge per allowed cell edge. Triangles as long as the cell: a graded patch
// then holds a few of them. Half the cell (the ratio of the default surface_edge) gave the
// same patches but 2.1x the office floor's tets (244,751 -> 517,440; 274,839 at this ratio), and
// on the Cycles scene the lamp glow within 0.5 % of it at half the tets.
constexpr double kEdgesPerCell = 1.0;
std::size_t refine_boundary_near_lights(BoundarySurface& s, const LightGrading& grading) {
  if (!grading.active()) return 0;
  // A triangle is fine when its longest edge is at most the patch size allowed there.
  auto too_long = [&](std::int32_t t) {
    const auto& v = s.triangles[std::size_t(t)];
    const glm::dvec3 a = s.points[std::size_t(v[0])], b = s.points[std::size_t(v[1])], c = s.points[std::size_t(v[2])];
    const double edge = std::sqrt(std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)}));
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    return grading.must_split(kEdgesPerCell * edge, [&](const glm::dvec3& l) { return closest_point_on_triangle(l, a, b, c); }, n);
  };
  Bisector bisector(s);
  std::deque<std::int32_t> queue;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    if (too_long(std::int32_t(t))) queue.push_back(std::int32_t(t));
  std::size_t bisections = 0;
  std::vector<std::int32_t> created;
  while (!queue.empty()) {
    const std::int32_t t = queue.front();
    queue.pop_front();
    while (too_long(t)) {
      created.clear();
      bisector.refine_step(t, created);
      ++bisections;
      for (const std::int32_t c : created)
        if (too_long(c)) queue.push_back(c);
    }
  }
  return bisections;
}

}  // namespace vst::mesh
