// The emergency-lighting tables of the case (issue 18): [[route]], [[area]] and [rules], read
// strictly like every other table (core/case_reader.h); docs/case-format.md has the key table.
//
// | table     | key              | unit | default      | check                                        |
// |-----------|------------------|------|--------------|----------------------------------------------|
// | [[route]] | name             | -    | required     | unique among routes and areas                |
// |           | points           | m    | required     | >= 2 points, successive points distinct, each |
// |           |                  |      |              | segment not vertical (a route lies on floors) |
// |           | width            | m    | 2            | > 0 (EN 1838:2013 4.2.1: routes up to 2 m)    |
// |           | exit             | -    | required     | non-empty: the exit the route leads to        |
// |           | spacing          | m    | 0.5          | > 0, at most 100000 points per route          |
// |           | height           | m    | 0            | >= 0 (EN 1838 measures on the floor)          |
// | [[area]]  | name             | -    | required     | unique among routes and areas                 |
// |           | min, max         | m    | required     | min.z == max.z, max > min in x and y          |
// |           | kind             | -    | required     | "open" or "high_risk"                         |
// |           | task_illuminance | lx   | required for | > 0; only for high_risk                       |
// |           |                  |      | high_risk    |                                               |
// |           | spacing          | m    | 0.5          | > 0, at most 1000000 points per area          |
// |           | height           | m    | 0            | >= 0                                          |
// | [rules]   | sets             | -    | both         | non-empty subset of "EN1838", "NFPA101"       |
// |           | mode             | -    | "all"        | "all" or "emergency" (then an emergency light |
// |           |                  |      |              | must exist)                                   |
// |           | indirect_grid    | -    | 16           | 2..256: n x n hemisphere directions           |
// |           | eye_height       | m    | 1.6          | > 0: eye above route points ([[sign]] guidance)|
//
// An open area must be wider than its excluded 0.5 m border (EN 1838:2013 4.3.1) on both axes.
#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include "core/case_reader.h"

namespace vst::detail {
namespace {

constexpr std::size_t kMaxRoutePoints = 100000;
constexpr std::size_t kMaxAreaPoints = 1000000;

}  // namespace

Route read_route(TableReader r) {
  Route route;
  route.where = r.where();
  route.name = r.required_string("name");
  if (!r.has("points")) r.fail("", "missing required key 'points' ([[x, y, z], ...], m)");
  route.points = r.points("points");
  if (route.points.size() < 2) r.fail("points", "a route needs at least two points");
  double length = 0;
  for (std::size_t i = 1; i < route.points.size(); ++i) {
    const glm::dvec3 d = route.points[i] - route.points[i - 1];
    if (!(glm::length(d) > 0))
      r.fail("points", "points " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide");
    if (!(std::hypot(d.x, d.y) > 0))
      r.fail("points",
             "points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                 " lie one above the other: a route's segments run along the floor");
    length += glm::length(d);
  }
  route.width = r.positive("width", route.width);
  route.exit = r.required_string("exit");
  route.spacing = r.positive("spacing", route.spacing);
  if (length / route.spacing > double(kMaxRoutePoints))
    r.fail("spacing", "gives more than " + std::to_string(kMaxRoutePoints) + " points along the route");
  route.height = r.non_negative("height", route.height);
  r.finish();
  return route;
}

Area read_area(TableReader r) {
  Area a;
  a.where = r.where();
  a.name = r.required_string("name");
  a.lo = r.required_vec3("min");
  a.hi = r.required_vec3("max");
  if (a.lo.z != a.hi.z) r.fail("max", "an area is a horizontal rectangle: min and max need the same z");
  if (!(a.hi.x > a.lo.x && a.hi.y > a.lo.y)) r.fail("max", "max must exceed min in x and in y");
  if (!r.has("kind")) r.fail("", "missing required key 'kind' (\"open\" or \"high_risk\")");
  a.kind = r.choice("kind", "open", {"open", "high_risk"}) == "open" ? Area::Kind::Open : Area::Kind::HighRisk;
  if (a.kind == Area::Kind::HighRisk) {
    if (!r.has("task_illuminance"))
      r.fail("", "missing required key 'task_illuminance' (lx): a high_risk area is judged against 10 % of it");
    a.task_illuminance = r.positive("task_illuminance", 0);
  } else if (r.has("task_illuminance")) {
    r.fail("task_illuminance", "applies to kind = \"high_risk\" only (an open area's limit is 0.5 lx)");
  }
  a.spacing = r.positive("spacing", a.spacing);
  a.height = r.non_negative("height", a.height);
  // EN 1838:2013 4.3.1: the open area's floor minus a 0.5 m border.
  const double border = a.kind == Area::Kind::Open ? 0.5 : 0.0;
  const double wx = a.hi.x - a.lo.x - 2 * border, wy = a.hi.y - a.lo.y - 2 * border;
  if (!(wx > 0 && wy > 0))
    r.fail("max", "an open area must be wider than 1 m on both axes (EN 1838 leaves out a 0.5 m border)");
  if (std::ceil(wx / a.spacing) * std::ceil(wy / a.spacing) > double(kMaxAreaPoints))
    r.fail("spacing", "gives more than " + std::to_string(kMaxAreaPoints) + " points over the area");
  r.finish();
  return a;
}

RuleSettings read_rules(TableReader r) {
  RuleSettings s;
  s.where = r.where();
  if (r.has("sets")) {
    const toml::node* n = r.consume("sets");
    const toml::array* arr = n->as_array();
    if (!arr || arr->empty()) r.fail("sets", "expected a non-empty array of rule set names (\"EN1838\", \"NFPA101\")");
    s.en1838 = s.nfpa101 = false;
    for (const toml::node& e : *arr) {
      const auto name = e.value_exact<std::string>();
      if (!name) r.fail("sets", "expected strings: \"EN1838\", \"NFPA101\"");
      bool& flag = *name == "EN1838" ? s.en1838 : s.nfpa101;
      if (*name != "EN1838" && *name != "NFPA101") r.fail_not_one_of("sets", *name, {"EN1838", "NFPA101"});
      if (flag) r.fail("sets", "\"" + *name + "\" is named twice");
      flag = true;
    }
  }
  s.mode = r.choice("mode", "all", {"all", "emergency"}) == "all" ? RuleSettings::Mode::All : RuleSettings::Mode::Emergency;
  s.indirect_grid = int(r.integer("indirect_grid", s.indirect_grid, 2, 256));
  s.eye_height = r.positive("eye_height", s.eye_height);
  r.finish();
  return s;
}

void check_routes(const Case& c) {
  std::set<std::string> seen;
  auto unique = [&](const std::string& name, const SourceLocation& where, const char* what) {
    if (!seen.insert(name).second) {
      SourceLocation w = where;
      w.key += ".name";
      throw Error(ErrorCategory::CaseFile,
                  std::string("duplicate ") + what + " name '" + name + "' (routes and areas share one name space)", w);
    }
  };
  for (const Route& r : c.routes) unique(r.name, r.where, "route");
  for (const Area& a : c.areas) unique(a.name, a.where, "area");
  if (c.rules.mode == RuleSettings::Mode::Emergency) {
    bool any = false;
    for (const Light& l : c.lights) any = any || l.emergency;
    if (!any) {
      SourceLocation w = c.rules.where;
      w.key = "rules.mode";
      throw Error(ErrorCategory::CaseFile, "mode = \"emergency\" but no [[light]] has emergency = true", w);
    }
  }
}

}  // namespace vst::detail
