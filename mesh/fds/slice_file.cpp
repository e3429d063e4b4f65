#include "mesh/fds/slice_file.h"

#include <algorithm>
#include <cmath>

#include "mesh/fds/fortran_file.h"

namespace vst::mesh::fds {
namespace {

constexpr std::size_t kLabelLength = 30;  // FDS CHARACTER(30) labels
constexpr int kMaxIndex = 1 << 24;        // far above any FDS mesh; keeps index arithmetic in range

SliceFile read_header(FortranFile& f) {
  SliceFile s;
  s.path = f.path();
  s.label = f.read_string(kLabelLength, "slice long label");
  s.short_label = f.read_string(kLabelLength, "slice short label");
  s.units = f.read_string(kLabelLength, "slice units");
  const std::int64_t at = f.position();
  const auto ijk = f.read_ints(6, "slice index record (i1 i2 j1 j2 k1 k2)");
  for (int a = 0; a < 3; ++a)
    if (ijk[2 * a] < 0 || ijk[2 * a + 1] < ijk[2 * a] || ijk[2 * a + 1] > kMaxIndex)
      f.fail("slice index range " + std::to_string(ijk[2 * a]) + ".." + std::to_string(ijk[2 * a + 1]) +
                 " is empty or negative",
             at);
  std::copy(ijk.begin(), ijk.end(), s.ijk.begin());
  // Bound the frame size by the file before anyone allocates a frame of it.
  const double n = double(s.ni()) * s.nj() * s.nk();
  if (n * 4 > double(f.size())) f.fail("slice index range implies frames larger than the file", at);
  return s;
}

}  // namespace

SliceFile read_slice_header(const std::string& path) {
  FortranFile f(path);
  return read_header(f);
}

SliceFile read_slice_file(const std::string& path, const std::vector<std::size_t>& wanted_frames) {
  FortranFile f(path);
  SliceFile s = read_header(f);
  const std::size_t n = s.values_per_frame();
  for (std::size_t frame = 0; !f.at_end(); ++frame) {
    const std::int64_t at = f.position();
    const double t = f.read_floats(1, "slice time record")[0];
    if (!s.times.empty() && !(t > s.times.back()))
      f.fail("slice time " + std::to_string(t) + " s does not increase (previous frame " + std::to_string(s.times.back()) +
                 " s)",
             at);
    const bool keep =
        wanted_frames.empty() || std::find(wanted_frames.begin(), wanted_frames.end(), frame) != wanted_frames.end();
    if (keep) {
      s.frames.push_back(f.read_floats(n, "slice data record"));
    } else {
      f.skip_exact(n * 4, "slice data record");
      s.frames.emplace_back();  // placeholder keeps frame indices aligned with times
    }
    s.times.push_back(t);
    s.frame_offsets.push_back(at);
  }
  if (s.times.empty()) f.fail("slice file has a header but no frames", f.position());
  return s;
}

}  // namespace vst::mesh::fds
