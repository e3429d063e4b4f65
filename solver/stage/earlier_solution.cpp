#include "solver/stage/earlier_solution.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "core/file_exists.h"
#include "solver/stage/solve_key.h"

namespace vst::solver {

namespace fs = std::filesystem;

std::string times_text(const std::vector<double>& times) {
  std::string out;
  char buf[32];
  for (double t : times) {
    std::snprintf(buf, sizeof buf, "%g", t);
    out += (out.empty() ? "" : ", ") + std::string(buf);
  }
  return out;
}

EarlierSolution read_earlier_solution(const fs::path& h5, const StageKey& key, const mesh::MeshFile& m) {
  EarlierSolution e;
  e.exists = file_exists(h5, {h5.string()}, ErrorCategory::Io);
  if (!e.exists) return e;
  SolutionFile s;
  try {
    s = read_solution_file(h5);
  } catch (const Error& err) {
    e.mismatch = "cannot be read (" + err.message() + ")";
    return e;
  }
  const auto stored = s.provenance.find("stage_key");
  if (stored == s.provenance.end()) {
    e.mismatch = "records no solve settings (it was written by an earlier VST)";
    return e;
  }
  const std::string differs = describe_differences(parse_stage_key(stored->second), key);
  if (!differs.empty()) {
    e.mismatch = "was solved with other settings: " + differs;
    return e;
  }
  for (std::size_t i = 0; i < s.solution.frames.size(); ++i) {
    const double t = s.solution.frames[i].time;
    const auto at = std::find(m.medium_times.begin(), m.medium_times.end(), t);
    const std::size_t f = std::size_t(at - m.medium_times.begin());  // 0 without medium frames
    if (!m.medium_times.empty() && at == m.medium_times.end()) {
      e.unknown.push_back(t);
      continue;
    }
    if (i >= s.reports.size() || s.reports[i].medium_hash != medium_hash(m, f)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "was solved from another medium at t = %g s than mesh.h5 holds", t);
      e.mismatch = buf;
      return e;
    }
  }
  // Time order, whatever order the file kept (a file of this VST is in time order already).
  std::vector<std::size_t> order(s.solution.frames.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s.solution.frames[a].time < s.solution.frames[b].time; });
  e.file = s;
  for (std::size_t i = 0; i < order.size(); ++i) {
    e.file.solution.frames[i] = s.solution.frames[order[i]];
    e.file.reports[i] = s.reports[order[i]];
    e.index.push_back(std::ptrdiff_t(order[i]));
  }
  return e;
}

std::size_t put_frame(SolutionFile& s, FrameSolution frame, FrameReport report, const Solution& shape,
                      const std::vector<std::string>& band_names, std::vector<std::ptrdiff_t>* stored) {
  if (s.solution.num_bands() == 0) {
    s.solution = Solution(shape.num_bands(), shape.num_patches(), shape.num_tets(), shape.sh_order(), {}, shape.method());
    s.band_names = band_names;
  }
  require(s.solution.num_bands() == shape.num_bands() && s.solution.num_patches() == shape.num_patches() &&
              s.solution.num_tets() == shape.num_tets() && s.solution.sh_order() == shape.sh_order() &&
              s.solution.method() == shape.method() && s.band_names == band_names &&
              s.reports.size() == s.solution.frames.size(),
          "put_frame: a frame of another shape than the solution it joins");
  auto& frames = s.solution.frames;
  const auto at = std::lower_bound(frames.begin(), frames.end(), frame.time,
                                   [](const FrameSolution& f, double t) { return f.time < t; });
  const std::size_t i = std::size_t(at - frames.begin());
  if (at != frames.end() && at->time == frame.time) {
    frames[i] = std::move(frame);
    s.reports[i] = std::move(report);
    if (stored) stored->at(i) = -1;
  } else {
    frames.insert(at, std::move(frame));
    s.reports.insert(s.reports.begin() + std::ptrdiff_t(i), std::move(report));
    if (stored) stored->insert(stored->begin() + std::ptrdiff_t(i), -1);
  }
  return i;
}

}  // namespace vst::solver
