#pragma once
// Cameras from the command line (issue 16): `vst project|run CASE --view "x,y,z:x,y,z"` adds
// a pinhole camera at the eye position (before the colon) looking at the target (after it),
// both in metres, without editing the case. Repeatable; every view shares the options below.
//
// | option        | unit | default                                                          |
// |---------------|------|------------------------------------------------------------------|
// | --view        | m    | "x,y,z:x,y,z", eye : target                                      |
// | --view-name   | -    | the i-th names the i-th --view; else view1, view2, ... (the first |
// |               |      | number no camera of the case and no recorded camera has)         |
// | --fov         | deg  | the case's first camera's, else 60 (1..170)                      |
// | --resolution  | px   | "WxH", the case's first camera's, else 1280x720 (1..16384 each)  |
//
// samples_per_pixel, exposure and up come from the case's first camera (4, 0, +z without one).
// A malformed option is vst::Error(Usage) naming it (exit 1).
#include <set>
#include <string>
#include <vector>

#include "core/case.h"

namespace vst::app {

struct ViewOptions {
  std::vector<std::string> views;  // --view, "x,y,z:x,y,z"
  std::vector<std::string> names;  // --view-name, at most one per --view
  double fov = 0;                  // deg, --fov; 0: not given
  std::string resolution;          // --resolution "WxH"; "": not given
};

// Appends one camera per --view to c.cameras and returns their names, in order. taken: names
// a default name must avoid besides the case's cameras (those metrics.json already records).
std::vector<std::string> add_command_line_views(Case& c, const ViewOptions& v, const std::set<std::string>& taken = {});

}  // namespace vst::app
