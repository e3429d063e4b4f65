#pragma once
// Strict reading of one TOML table of the case file: every key read is marked, wrong types,
// non-finite numbers and out-of-range values are errors naming file, line and dotted key, and
// finish() rejects any key that was not read (a typo never passes silently). Internal to
// core/case*.cpp: toml++ types do not leave this header's users.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <toml++/toml.h>

#include "core/case.h"
#include "core/error.h"
#include "core/solver_settings.h"

namespace vst::detail {

class TableReader {
public:
  TableReader(const toml::table& t, std::string path, std::string file);

  SourceLocation where(const std::string& key = {}) const;  // of the key, or the table itself
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return t_.contains(key); }
  // Marks a key as read (for arrays of tables read through their elements); returns the node.
  const toml::node* consume(const std::string& key) { return get(key); }

  double number(const std::string& key, double def);
  double positive(const std::string& key, double def);                        // > 0
  double non_negative(const std::string& key, double def);                    // >= 0
  double in_range(const std::string& key, double def, double lo, double hi);  // lo <= v <= hi
  std::int64_t integer(const std::string& key, std::int64_t def, std::int64_t lo, std::int64_t hi);
  bool boolean(const std::string& key, bool def);
  std::string string(const std::string& key, const std::string& def);
  std::string required_string(const std::string& key);
  std::string choice(const std::string& key, const std::string& def, std::initializer_list<const char*> allowed);
  // One of an enum's case-file spellings (core/solver_settings.h), as the enum value.
  template <class E>
  E choice(const std::string& key, E def) {
    const auto table = spellings<E>();
    std::string def_name;
    for (const auto& s : table)
      if (s.value == def) def_name = s.name;
    const std::string v = string(key, def_name);
    std::vector<const char*> allowed;
    for (const auto& s : table) {
      if (v == s.name) return s.value;
      allowed.push_back(s.name);
    }
    fail_not_one_of(key, v, allowed);
  }
  glm::dvec3 vec3(const std::string& key, glm::dvec3 def);
  glm::dvec3 required_vec3(const std::string& key);
  glm::dvec3 rgb01(const std::string& key, glm::dvec3 def);  // number or [r,g,b], each in 0..1
  glm::dvec3 rgb_non_negative(const std::string& key, glm::dvec3 def);
  std::vector<double> numbers(const std::string& key);                                           // empty if absent
  std::vector<glm::dvec3> points(const std::string& key);  // [[x, y, z], ...], finite; empty if absent
  std::array<int, 2> resolution(const std::string& key, std::array<int, 2> def);                 // [w, h], whole, 1..16384
  std::filesystem::path file_path(const std::string& key, const std::filesystem::path& folder);  // "" if absent

  // A sub-table; "" if absent is allowed via has().
  TableReader table(const std::string& key);
  // Rejects every key not read so far.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_not_one_of(const std::string& key, const std::string& value,
                                    const std::vector<const char*>& allowed) const;

private:
  const toml::node* get(const std::string& key);
  double finite_number(const std::string& key, const toml::node& n) const;

  const toml::table& t_;
  std::string path_, file_;
  std::set<std::string> read_;
};

// The camera tables (core/case_cameras.cpp). read_camera_path expands the path into its views
// (camera_path_views); c: the case read so far, for a target given by name.
Camera read_camera(TableReader r);
std::vector<Camera> read_camera_path(TableReader r, const Case& c);

// The emergency-lighting tables (core/case_routes.cpp): [[route]], [[area]], [rules], and the
// checks across them once the whole case is read (unique names, mode = "emergency" needs an
// emergency luminaire).
Route read_route(TableReader r);
Area read_area(TableReader r);
RuleSettings read_rules(TableReader r);
void check_routes(const Case& c);

// [[sign]] (core/case_signs.cpp), and its checks once the whole case is read: the region is a
// sign region (luminous or textured material), the routes and exit exist.
Sign read_sign(TableReader r);
void check_signs(const Case& c);

// Every key the document states, flattened ("material.1.reflectance" -> "[0.6, 0.6, 0.58]"):
// Case::stated (core/stage_key.cpp).
std::map<std::string, std::string> stated_keys(const toml::table& root);

}  // namespace vst::detail
