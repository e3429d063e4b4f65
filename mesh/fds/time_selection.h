#pragma once
// Which output frames of an FDS file to use. FDS writes the first time step at or after each
// due time, so output times are never exact multiples (2.01, 4.00, ...): requested times are
// matched to the nearest frame within a tolerance, or interpolated linearly between the two
// frames around them when asked.
#include <string>
#include <vector>

namespace vst::mesh::fds {

struct TimeSelection {
  enum class Mode { All, List, Step };
  Mode mode = Mode::All;
  std::vector<double> times;  // s, Mode::List: the requested times (any order, no duplicates)
  double step = 0;            // s, Mode::Step: times first, first+step, ... up to the last frame
  double tolerance = 0.05;    // s, largest |requested - frame time| for a nearest-frame match
  bool interpolate = false;   // List/Step: linear interpolation between frames instead of nearest

  static TimeSelection all() { return {}; }
  static TimeSelection list(std::vector<double> t, double tol = 0.05, bool interp = false) {
    TimeSelection s;
    s.mode = Mode::List;
    s.times = std::move(t);
    s.tolerance = tol;
    s.interpolate = interp;
    return s;
  }
  static TimeSelection every(double dt, double tol = 0.05, bool interp = false) {
    TimeSelection s;
    s.mode = Mode::Step;
    s.step = dt;
    s.tolerance = tol;
    s.interpolate = interp;
    return s;
  }
};

// One output time as a blend of two stored frames: value = (1-w) f[lo] + w f[hi].
struct FramePick {
  double time = 0;  // s: the frame's own time when matched, the requested one when interpolated
  std::size_t lo = 0, hi = 0;
  double w = 0;
};

// Resolves `sel` against the frame times of `file` (strictly increasing). Output times are
// strictly increasing. vst::Error(CaseFile for a bad selection, InputFile naming `file` and
// the available range when a requested time has no frame within tolerance or lies outside
// the range, or two requested times pick the same frame).
std::vector<FramePick> pick_frames(const std::vector<double>& frame_times, const TimeSelection& sel,
                                   const std::string& file);

// The distinct stored frames that `picks` read (sorted): what a reader needs to load.
std::vector<std::size_t> frames_needed(const std::vector<FramePick>& picks);

}  // namespace vst::mesh::fds
