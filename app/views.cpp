#include "app/views.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/case_cameras.h"
#include "core/error.h"

namespace vst::app {
namespace {

[[noreturn]] void fail(const std::string& option, const std::string& message) {
  throw Error(ErrorCategory::Usage, message, {"command line", 0, 0, option});
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// "x,y,z" as three finite numbers; false if it is anything else.
bool parse_point(const std::string& text, glm::dvec3& p) {
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) return false;
    const std::string part = trim(text.substr(start, i < 2 ? comma - start : std::string::npos));
    if (part.empty()) return false;
    char* end = nullptr;
    p[i] = std::strtod(part.c_str(), &end);
    if (*end != '\0' || !std::isfinite(p[i])) return false;
    start = comma + 1;
  }
  return true;
}

std::array<int, 2> parse_resolution(const std::string& text) {
  const std::size_t x = text.find_first_of("xX");
  std::array<int, 2> r{0, 0};
  bool ok = x != std::string::npos;
  for (int i = 0; i < 2 && ok; ++i) {
    const std::string part = i == 0 ? text.substr(0, x) : text.substr(x + 1);
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), r[i]);
    ok = ec == std::errc() && ptr == part.data() + part.size() && r[i] >= 1 && r[i] <= 16384;
  }
  if (!ok) fail("--resolution", "\"" + text + "\" is not WxH with whole numbers in 1..16384 (e.g. 1280x720)");
  return r;
}

}  // namespace

std::vector<std::string> add_command_line_views(Case& c, const ViewOptions& v, const std::set<std::string>& taken) {
  if (v.views.empty()) {
    if (!v.names.empty()) fail("--view-name", "names a --view, but none is given");
    if (v.fov != 0) fail("--fov", "applies to --view cameras, but no --view is given");
    if (!v.resolution.empty()) fail("--resolution", "applies to --view cameras, but no --view is given");
    return {};
  }
  if (v.names.size() > v.views.size())
    fail("--view-name", std::to_string(v.names.size()) + " names for " + std::to_string(v.views.size()) + " --view(s)");
  Camera base;
  base.resolution = {1280, 720};
  if (!c.cameras.empty()) {
    const Camera& first = c.cameras.front();
    base.fov = first.fov;
    base.resolution = first.resolution;
    base.samples_per_pixel = first.samples_per_pixel;
    base.exposure = first.exposure;
    base.up = first.up;
  }
  if (v.fov != 0) {
    if (!(v.fov >= 1 && v.fov <= 170)) fail("--fov", "must lie in [1, 170] deg");
    base.fov = v.fov;
  }
  if (!v.resolution.empty()) base.resolution = parse_resolution(v.resolution);
  std::set<std::string> used = taken;
  for (const Camera& cam : c.cameras) used.insert(cam.name);
  std::vector<std::string> names;
  std::vector<Camera> added;
  std::set<std::string> given;  // the names given to the views so far
  int next = 1;
  for (std::size_t i = 0; i < v.views.size(); ++i) {
    const std::string& text = v.views[i];
    const std::size_t colon = text.find(':');
    Camera cam = base;
    if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos ||
        !parse_point(text.substr(0, colon), cam.position) || !parse_point(text.substr(colon + 1), cam.look_at))
      fail("--view", "\"" + text + "\" is not \"x,y,z:x,y,z\" (eye position : look-at target, m)");
    const std::string problem = view_geometry_problem(cam.position, cam.look_at, cam.up);
    if (!problem.empty()) fail("--view", "\"" + text + "\": " + problem);
    if (i < v.names.size()) {
      cam.name = v.names[i];
      if (cam.name.empty()) fail("--view-name", "must not be empty");
      if (given.count(cam.name) ||
          std::any_of(c.cameras.begin(), c.cameras.end(), [&](const Camera& k) { return k.name == cam.name; }))
        fail("--view-name", "a camera named '" + cam.name + "' exists already (the case's, or an earlier --view's)");
    } else {
      while (used.count("view" + std::to_string(next))) ++next;
      cam.name = "view" + std::to_string(next);
    }
    used.insert(cam.name);
    given.insert(cam.name);
    cam.where = {"command line", 0, 0, "--view"};
    added.push_back(cam);
    names.push_back(cam.name);
  }
  c.cameras.insert(c.cameras.end(), added.begin(), added.end());  // all or none
  return names;
}

}  // namespace vst::app
