// [[camera]] and [[camera_path]] tables (core/case_cameras.h): the keys every camera shares
// are read by one function, so a path accepts exactly what a [[camera]] accepts.
#include "core/case_cameras.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "core/case_reader.h"

namespace vst {

std::string view_geometry_problem(const glm::dvec3& position, const glm::dvec3& look_at, const glm::dvec3& up) {
  if (glm::length(look_at - position) == 0) return "the view target must differ from the eye position";
  const glm::dvec3 d = glm::normalize(look_at - position);
  if (glm::length(up) == 0 || std::abs(glm::dot(d, glm::normalize(up))) > 1 - 1e-9)
    return "'up' must be non-zero and not parallel to the view direction";
  return {};
}

namespace {

std::string vec_text(const glm::dvec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "[%g, %g, %g]", v.x, v.y, v.z);
  return b;
}

SourceLocation at_key(SourceLocation w, const std::string& key) {
  w.key += (w.key.empty() ? "" : ".") + key;
  return w;
}

std::string view_name(const std::string& path, std::size_t k, std::size_t n) {
  const std::size_t digits = std::max<std::size_t>(3, std::to_string(n > 0 ? n - 1 : 0).size());
  const std::string number = std::to_string(k);
  return path + "_" + std::string(digits - std::min(digits, number.size()), '0') + number;
}

}  // namespace

std::vector<Camera> camera_path_views(const CameraPath& p) {
  auto fail = [&](const std::string& key, const std::string& message) {
    throw Error(ErrorCategory::CaseFile, message, at_key(p.where, key));
  };
  if (p.points.size() < 2) fail("points", "a camera path needs at least two points");
  if (!(p.spacing > 0)) fail("spacing", "must be > 0");
  std::vector<double> at{0};  // arc length at each point
  for (std::size_t i = 1; i < p.points.size(); ++i) {
    const double len = glm::length(p.points[i] - p.points[i - 1]);
    if (!(len > 0)) fail("points", "points " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide");
    at.push_back(at.back() + len);
  }
  const double length = at.back();
  const double steps = std::floor(length / p.spacing * (1 + 1e-9));
  if (steps + 1 > double(kMaxPathViews))
    fail("spacing",
         "gives " + std::to_string(std::size_t(steps) + 1) + " views along the " + std::to_string(length) +
             " m path; at most " + std::to_string(kMaxPathViews) + " are allowed");
  const std::size_t n = std::size_t(steps) + 1;
  std::vector<Camera> views;
  std::size_t seg = 0;  // the segment the view lies on: at[seg] <= s < at[seg + 1]
  for (std::size_t k = 0; k < n; ++k) {
    const double s = std::min(double(k) * p.spacing, length);
    while (seg + 2 < p.points.size() && s >= at[seg + 1]) ++seg;
    const glm::dvec3 a = p.points[seg], b = p.points[seg + 1];
    const double u = std::clamp((s - at[seg]) / (at[seg + 1] - at[seg]), 0.0, 1.0);
    Camera c = p.camera;
    c.name = view_name(p.name, k, n);
    c.path = p.name;
    c.where = p.where;
    c.position = a + u * (b - a);
    c.look_at = p.target ? *p.target : c.position + glm::normalize(b - a);
    const std::string problem = view_geometry_problem(c.position, c.look_at, c.up);
    if (!problem.empty())
      fail(p.target ? "target" : "up", "view " + c.name + " at " + vec_text(c.position) + ": " + problem);
    views.push_back(std::move(c));
  }
  return views;
}

namespace detail {
namespace {

// The keys a [[camera]] and a [[camera_path]] share: everything but where it stands and looks.
void read_shared_camera_keys(TableReader& r, Camera& c) {
  c.type = r.choice("type", "pinhole", {"pinhole", "equirectangular"}) == "pinhole" ? Camera::Type::Pinhole
                                                                                    : Camera::Type::Equirectangular;
  c.up = r.vec3("up", c.up);
  if (c.type == Camera::Type::Pinhole) c.fov = r.in_range("fov", c.fov, 1.0, 170.0);
  c.resolution = r.resolution("resolution", c.type == Camera::Type::Pinhole ? c.resolution : std::array<int, 2>{1024, 512});
  c.samples_per_pixel = int(r.integer("samples_per_pixel", c.samples_per_pixel, 1, 65536));
  c.exposure = r.in_range("exposure", c.exposure, -30.0, 30.0);
}

// A `target` given by name: the centre of a [[surface]] or [[sensor]], or a [[light]]'s position.
glm::dvec3 named_target(TableReader& r, const std::string& name, const Case& c) {
  std::vector<std::pair<std::string, glm::dvec3>> found;
  for (const auto& s : c.surfaces)
    if (s.name == name) found.emplace_back("[[surface]]", 0.5 * (s.lo + s.hi));
  for (const auto& s : c.sensors)
    if (s.name == name) found.emplace_back("[[sensor]]", 0.5 * (s.lo + s.hi));
  for (const auto& l : c.lights)
    if (l.name == name) found.emplace_back("[[light]]", l.position);
  if (found.empty()) r.fail("target", "no [[surface]], [[sensor]] or [[light]] named '" + name + "'");
  if (found.size() > 1)
    r.fail("target",
           "'" + name + "' names both a " + found[0].first + " and a " + found[1].first + ": give the point as [x, y, z]");
  return found[0].second;
}

}  // namespace

Camera read_camera(TableReader r) {
  Camera c;
  c.where = r.where();
  c.name = r.required_string("name");
  c.position = r.required_vec3("position");
  c.look_at = r.required_vec3("look_at");
  read_shared_camera_keys(r, c);
  if (glm::length(c.look_at - c.position) == 0) r.fail("look_at", "must differ from 'position'");
  if (!view_geometry_problem(c.position, c.look_at, c.up).empty())
    r.fail("up", "must be non-zero and not parallel to the view direction");
  r.finish();
  return c;
}

std::vector<Camera> read_camera_path(TableReader r, const Case& c) {
  CameraPath p;
  p.where = r.where();
  p.name = r.required_string("name");
  const toml::node* n = r.consume("points");
  if (!n) r.fail("", "missing required key 'points' ([[x, y, z], ...], m)");
  const toml::array* a = n->as_array();
  if (!a) r.fail("points", "expected an array of [x, y, z] points");
  for (const toml::node& e : *a) {
    const toml::array* q = e.as_array();
    if (!q || q->size() != 3) r.fail("points", "expected an array of [x, y, z] points");
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
      const auto d = q->get(i)->value<double>();
      if (!d || !std::isfinite(*d)) r.fail("points", "every coordinate must be a finite number");
      v[i] = *d;
    }
    p.points.push_back(v);
  }
  if (!r.has("spacing")) r.fail("", "missing required key 'spacing' (m)");
  p.spacing = r.positive("spacing", 1);
  if (r.has("look") && r.has("target")) r.fail("look", "give either look = \"along\" or a target, not both");
  r.choice("look", "along", {"along"});
  if (r.has("target")) {
    const toml::node* t = r.consume("target");
    if (t->is_string()) p.target = named_target(r, r.string("target", ""), c);
    else p.target = r.vec3("target", {});
  }
  read_shared_camera_keys(r, p.camera);
  r.finish();
  return camera_path_views(p);
}

}  // namespace detail
}  // namespace vst
