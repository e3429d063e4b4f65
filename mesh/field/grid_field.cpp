#include "mesh/field/grid_field.h"

#include <cmath>
#include <string>

namespace vst::mesh {

static void check_axis(const std::vector<double>& v, const char* name, const std::string& src) {
  if (v.size() < 2)
    throw Error(ErrorCategory::InputFile, std::string("grid axis ") + name + " needs at least 2 nodes", {src});
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw Error(ErrorCategory::InputFile,
                  std::string("grid axis ") + name + " node " + std::to_string(i) + " is not finite", {src});
    if (i > 0 && !(v[i] > v[i - 1]))
      throw Error(ErrorCategory::InputFile,
                  std::string("grid axis ") + name + " is not strictly increasing at node " + std::to_string(i), {src});
  }
}

void GridField::validate() const {
  check_axis(x, "x", source);
  check_axis(y, "y", source);
  check_axis(z, "z", source);
  if (frames.empty()) throw Error(ErrorCategory::InputFile, "grid field has no frames", {source});
  if (times.size() != frames.size())
    throw Error(ErrorCategory::InputFile,
                "grid field has " + std::to_string(times.size()) + " times but " + std::to_string(frames.size()) + " frames",
                {source});
  for (std::size_t f = 0; f < times.size(); ++f) {
    if (!std::isfinite(times[f]) || (f > 0 && !(times[f] > times[f - 1])))
      throw Error(ErrorCategory::InputFile,
                  "frame times must be finite and strictly increasing (frame " + std::to_string(f) + ")", {source});
  }
  const std::size_t n = num_cells();
  if (!solid.empty() && solid.size() != n)
    throw Error(ErrorCategory::InputFile, "solid mask size disagrees with the grid", {source});
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].size() != n)
      throw Error(ErrorCategory::InputFile,
                  "frame " + std::to_string(f) + " has " + std::to_string(frames[f].size()) + " values, the grid has " +
                      std::to_string(n) + " cells",
                  {source});
    for (std::size_t c = 0; c < n; ++c) {
      const double v = frames[f][c];
      if (!std::isfinite(v) || v < 0) {
        const int i = int(c % nx()), j = int((c / nx()) % ny()), k = int(c / (std::size_t(nx()) * ny()));
        throw Error(ErrorCategory::InputFile,
                    std::string(std::isfinite(v) ? "negative" : "non-finite") + " value " + std::to_string(v) +
                        " at t = " + std::to_string(times[f]) + " s, cell (i,j,k) = (" + std::to_string(i) + "," +
                        std::to_string(j) + "," + std::to_string(k) + ")",
                    {source});
      }
    }
  }
}

}  // namespace vst::mesh
