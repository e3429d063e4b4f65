#pragma once
// The case's views (issue 16, "many views without editing the case"): [[camera_path]]
// polylines expanded into cameras at case-read time, and the geometry check every camera
// passes, whether it comes from a [[camera]] table, a path or the command line (--view).
// docs/case-format.md documents the keys.
//
// | CameraPath field | unit | meaning                                                         |
// |------------------|------|-----------------------------------------------------------------|
// | points           | m    | polyline vertices: the eye positions, at eye height as given     |
// | spacing          | m    | arc length between successive views along the polyline (> 0)     |
// | target           | m    | the point every view looks at; none: along the path's tangent    |
// | camera           | -    | type, up, fov, resolution, samples, exposure shared by the views |
//
// The views lie at arc lengths 0, spacing, 2 spacing, ... up to the path's length L; the end
// point is one of them only when L is a whole multiple of spacing (to 1e-9 relative). A view
// looking along the path looks along the tangent of the segment it lies on (at a vertex: the
// segment leaving it; at the end point: the last segment). View k is named
// <name>_<k>, k zero-padded to at least three digits (corridor_000, corridor_001, ...).
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/case.h"

namespace vst {

struct CameraPath {
  std::string name;
  std::vector<glm::dvec3> points;    // m, at least two, successive points distinct
  double spacing = 1;                // m, > 0
  std::optional<glm::dvec3> target;  // m; none: each view looks along the tangent
  Camera camera;                     // the shared camera keys (name, position, look_at unused)
  SourceLocation where;
};

// At most this many views per path: a typo in `spacing` must not ask for a million images.
inline constexpr std::size_t kMaxPathViews = 10000;

// The cameras of a path, in order along it. Throws vst::Error(CaseFile) at path.where (key
// "points", "spacing", "target" or "up") for fewer than two points, coinciding successive
// points, too many views, a view at the target, or a view direction parallel to `up`.
std::vector<Camera> camera_path_views(const CameraPath& path);

// Why a camera's view geometry cannot make an image: look_at equal to position, or up zero
// or parallel to the view direction; "" when it is usable.
std::string view_geometry_problem(const glm::dvec3& position, const glm::dvec3& look_at, const glm::dvec3& up);

}  // namespace vst
