// [[sign]] (issue 18): which escape routes a safety sign guides, read strictly like every other
// table (core/case_reader.h); docs/case-format.md has the key table. The guidance along the
// routes is judged by projection/route_signs.h.
//
// | key      | unit | default            | check                                                   |
// |----------|------|--------------------|---------------------------------------------------------|
// | name     | -    | required           | unique among signs                                      |
// | region   | -    | required           | a [[surface]] region, or "<OBST id> <face>" of an        |
// |          |      |                    | [[fds.rule]] with a face, whose material is luminous     |
// |          |      |                    | (luminance > 0) or textured, and not an opening: what    |
// |          |      |                    | find_signs (projection/signs.h) calls a sign             |
// | lighting | -    | "internal"         | "internal" or "external" (EN 1838:2013 clause 5: Z = 200 or   |
// |          |      |                    | 100 in d = Z h)                                          |
// | height   | m    | region's smaller   | > 0: the pictogram height h of d = Z h                   |
// |          |      | side               |                                                         |
// | exit     | -    | "" (none)          | some [[route]] has this exit                            |
// | routes   | -    | [] (none)          | names of [[route]]s, each once                          |
//
// At least one of exit and routes: a sign that guides no route has nothing to be judged on.
#include <set>

#include "core/case_reader.h"

namespace vst::detail {
namespace {

[[noreturn]] void fail_at(const Sign& s, const std::string& key, const std::string& message) {
  // The key's own place where it has one; the table's otherwise (a duplicate name, a sign made in code).
  SourceLocation w = key == "region" ? s.region_where : key == "exit" ? s.exit_where : s.routes_where;
  if ((key != "region" && key != "exit" && key != "routes") || w.line == 0) {
    w = s.where;
    w.key += "." + key;
  }
  throw Error(ErrorCategory::CaseFile, "sign '" + s.name + "': " + message, w);
}

// The material of a sign region, or null when `region` names no region a case can have.
const Material* region_material(const Case& c, const std::string& region) {
  for (const SurfaceRegion& s : c.surfaces)
    if (s.name == region) {
      const int m = c.material_index(s.material);
      return m < 0 ? nullptr : &c.materials[std::size_t(m)];
    }
  // An [[fds.rule]] with a face becomes the region "<OBST> <face>" (mesh/fds/fds_case.cpp).
  for (const FdsObstructionRule& r : c.fds.rules)
    if (!r.face.empty() && r.obstruction + " " + r.face == region) {
      const int m = c.material_index(r.material);
      return m < 0 ? nullptr : &c.materials[std::size_t(m)];
    }
  return nullptr;
}

}  // namespace

Sign read_sign(TableReader r) {
  Sign s;
  s.where = r.where();
  s.name = r.required_string("name");
  s.region = r.required_string("region");
  s.region_where = r.where("region");
  s.exit_where = r.where("exit");
  s.routes_where = r.where("routes");
  s.lighting = r.choice("lighting", "internal", {"internal", "external"}) == "internal" ? Sign::Lighting::Internal
                                                                                         : Sign::Lighting::External;
  if (r.has("height")) s.height = r.positive("height", 0);
  s.exit = r.string("exit", "");
  if (r.has("routes")) {
    const toml::node* n = r.consume("routes");
    const toml::array* arr = n->as_array();
    if (!arr || arr->empty()) r.fail("routes", "expected a non-empty array of [[route]] names");
    for (const toml::node& e : *arr) {
      const auto name = e.value_exact<std::string>();
      if (!name) r.fail("routes", "expected strings: the names of [[route]]s");
      for (const std::string& earlier : s.routes)
        if (earlier == *name) r.fail("routes", "route '" + *name + "' is named twice");
      s.routes.push_back(*name);
    }
  }
  if (s.exit.empty() && s.routes.empty())
    r.fail("", "a sign needs 'exit' (the exit it points to) or 'routes' (the routes it guides), or both");
  r.finish();
  return s;
}

void check_signs(const Case& c) {
  std::set<std::string> names;
  for (const Sign& s : c.signs) {
    if (!names.insert(s.name).second) fail_at(s, "name", "duplicate sign name");
    const Material* m = region_material(c, s.region);
    if (!m)
      fail_at(s, "region",
              "no sign region '" + s.region + "': name a [[surface]] or an [[fds.rule]] face as \"<OBST> <face>\"");
    if (m->open || !(m->luminance > 0 || !m->texture.empty()))
      fail_at(s, "region",
              "region '" + s.region + "' has material '" + m->name +
                  "', which is neither luminous (luminance > 0) nor textured: not a sign");
    if (!s.exit.empty()) {
      bool any = false;
      for (const Route& r : c.routes) any = any || r.exit == s.exit;
      if (!any) fail_at(s, "exit", "no [[route]] has exit = \"" + s.exit + "\"");
    }
    for (const std::string& name : s.routes) {
      bool found = false;
      for (const Route& r : c.routes) found = found || r.name == name;
      if (!found) fail_at(s, "routes", "no [[route]] named '" + name + "'");
    }
  }
}

}  // namespace vst::detail
