#include "mesh/fds/time_selection.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/error.h"

namespace vst::mesh::fds {
namespace {

std::string range_text(const std::vector<double>& t) {
  std::ostringstream s;
  s << t.size() << " frames from " << t.front() << " s to " << t.back() << " s";
  return s.str();
}

FramePick resolve(const std::vector<double>& ft, double t, const TimeSelection& sel, const std::string& file) {
  const auto it = std::lower_bound(ft.begin(), ft.end(), t);
  std::size_t nearest = it == ft.end() ? ft.size() - 1 : std::size_t(it - ft.begin());
  if (nearest > 0 && std::abs(ft[nearest - 1] - t) <= std::abs(ft[nearest] - t)) --nearest;
  if (std::abs(ft[nearest] - t) <= sel.tolerance) return {ft[nearest], nearest, nearest, 0.0};
  if (sel.interpolate && t > ft.front() && t < ft.back()) {
    const std::size_t hi = std::size_t(it - ft.begin());  // ft[hi-1] < t < ft[hi]
    const double w = (t - ft[hi - 1]) / (ft[hi] - ft[hi - 1]);
    return {t, hi - 1, hi, w};
  }
  std::ostringstream m;
  m << "no frame at t = " << t << " s within " << sel.tolerance << " s"
    << (sel.interpolate ? " and it is outside the range for interpolation" : "") << "; the file has " << range_text(ft)
    << " (nearest " << ft[nearest] << " s)";
  throw Error(ErrorCategory::InputFile, m.str(), {file});
}

}  // namespace

std::vector<FramePick> pick_frames(const std::vector<double>& ft, const TimeSelection& sel, const std::string& file) {
  if (ft.empty()) throw Error(ErrorCategory::InputFile, "file has no frames", {file});
  if (!(sel.tolerance >= 0)) throw Error(ErrorCategory::CaseFile, "time tolerance must be >= 0");
  std::vector<double> wanted;
  switch (sel.mode) {
    case TimeSelection::Mode::All: {
      std::vector<FramePick> all;
      for (std::size_t f = 0; f < ft.size(); ++f) all.push_back({ft[f], f, f, 0.0});
      return all;
    }
    case TimeSelection::Mode::List:
      if (sel.times.empty()) throw Error(ErrorCategory::CaseFile, "time list is empty");
      wanted = sel.times;
      std::sort(wanted.begin(), wanted.end());
      break;
    case TimeSelection::Mode::Step: {
      if (!(sel.step > 0) || !std::isfinite(sel.step)) throw Error(ErrorCategory::CaseFile, "time step must be > 0");
      const double n = std::floor((ft.back() - ft.front()) / sel.step + 1e-9);
      if (n > 1e6) throw Error(ErrorCategory::CaseFile, "time step gives more than a million frames");
      // Requested times k*step from the first frame; the last one may sit just past the final
      // frame time (FDS overshoots due times, never undershoots), so allow the tolerance.
      for (int k = 0; k <= int(n) + 1; ++k) {
        const double t = ft.front() + k * sel.step;
        if (t <= ft.back() + sel.tolerance) wanted.push_back(t);
      }
      break;
    }
  }
  std::vector<FramePick> picks;
  for (double t : wanted) {
    if (!std::isfinite(t)) throw Error(ErrorCategory::CaseFile, "requested time is not finite");
    const FramePick p = resolve(ft, t, sel, file);
    if (!picks.empty() && !(p.time > picks.back().time)) {
      std::ostringstream m;
      m << "requested times select the same output time " << p.time << " s twice (tolerance " << sel.tolerance
        << " s is wider than the spacing of the request); the file has " << range_text(ft);
      throw Error(ErrorCategory::InputFile, m.str(), {file});
    }
    picks.push_back(p);
  }
  return picks;
}

std::vector<std::size_t> frames_needed(const std::vector<FramePick>& picks) {
  std::set<std::size_t> s;
  for (const auto& p : picks) {
    s.insert(p.lo);
    s.insert(p.hi);
  }
  return {s.begin(), s.end()};
}

}  // namespace vst::mesh::fds
