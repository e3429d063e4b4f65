#include "mesh/fds/smoke3d_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "mesh/fds/fortran_file.h"

namespace vst::mesh::fds {

std::vector<std::uint8_t> decode_smoke3d_rle(const std::vector<char>& in, std::size_t expected, const std::string& path,
                                             std::int64_t payload_offset) {
  constexpr unsigned char kMarker = 255;
  std::vector<std::uint8_t> out;
  out.reserve(expected);
  auto fail = [&](const std::string& m, std::size_t at) {
    throw Error(ErrorCategory::InputFile, m, SourceLocation::at_byte(path, payload_offset + std::int64_t(at)));
  };
  for (std::size_t p = 0; p < in.size();) {
    const auto b = static_cast<unsigned char>(in[p]);
    if (b != kMarker) {
      if (out.size() >= expected) fail("3D smoke frame decodes to more than " + std::to_string(expected) + " bytes", p);
      out.push_back(b);
      ++p;
      continue;
    }
    if (p + 2 >= in.size()) fail("3D smoke run (255, value, count) is cut short", p);
    const auto value = static_cast<unsigned char>(in[p + 1]);
    const auto count = static_cast<unsigned char>(in[p + 2]);
    if (out.size() + count > expected)
      fail("3D smoke run of " + std::to_string(count) + " overflows the " + std::to_string(expected) + " node values", p);
    out.insert(out.end(), count, value);
    p += 3;
  }
  if (out.size() != expected)
    fail("3D smoke frame decodes to " + std::to_string(out.size()) + " bytes, expected " + std::to_string(expected),
         in.size());
  return out;
}

Smoke3dFile read_smoke3d_file(const std::string& path) {
  FortranFile f(path);
  Smoke3dFile s;
  s.path = path;
  const auto h = f.read_ints(8, "3D smoke header (1, version, 0, IBAR, 0, JBAR, 0, KBAR)");
  if (h[0] != 1)
    f.fail("3D smoke endian check is " + std::to_string(h[0]) + ", expected 1 (big-endian or corrupt file?)", 4);
  s.version = h[1];
  // Smokeview knows version 1 too (zlib-compressed frames, written by its smokezip tool).
  if (s.version == 1)
    throw Error(ErrorCategory::NotImplemented,
                "3D smoke version 1 (zlib, from smokezip) is not supported; only 0 = RLE, as FDS writes it",
                SourceLocation::at_byte(path, 8));
  if (s.version != 0) f.fail("3D smoke version " + std::to_string(s.version) + " is unknown (0 = RLE, as FDS writes it)", 8);
  for (int a = 0; a < 3; ++a) {
    if (h[2 + 2 * a] != 0 || h[3 + 2 * a] < 1) f.fail("3D smoke header has a bad index range", 4);
    s.nodes[a] = h[3 + 2 * a] + 1;
  }
  // Each frame decodes to num_nodes bytes; bound that by what RLE can give from this file
  // (254 bytes per 3 input bytes) so a corrupt header cannot allocate gigabytes.
  if (double(s.nodes[0]) * s.nodes[1] * s.nodes[2] > double(f.size()) * 85.0 + 1e6)
    f.fail("3D smoke grid is larger than the file could encode", 4);
  while (!f.at_end()) {
    const std::int64_t at = f.position();
    const double t = f.read_floats(1, "3D smoke time record")[0];
    if (!s.times.empty() && !(t > s.times.back()))
      f.fail(
          "3D smoke time " + std::to_string(t) + " s does not increase (previous " + std::to_string(s.times.back()) + " s)",
          at);
    const std::int64_t at_sizes = f.position();
    const auto sizes = f.read_ints(2, "3D smoke size record (nchars_in, nchars_out)");
    if (std::size_t(sizes[0]) != s.num_nodes() || sizes[0] < 0)
      f.fail("3D smoke nchars_in " + std::to_string(sizes[0]) + " disagrees with the grid's " +
                 std::to_string(s.num_nodes()) + " nodes",
             at_sizes);
    if (sizes[1] < 0) f.fail("3D smoke nchars_out is negative", at_sizes);
    const Record data = f.read_exact(std::size_t(sizes[1]), "3D smoke data record");
    s.frames.push_back(decode_smoke3d_rle(data.bytes, s.num_nodes(), path, data.payload_offset()));
    s.times.push_back(t);
    s.frame_offsets.push_back(at);
  }
  if (s.times.empty()) f.fail("3D smoke file has a header but no frames", f.position());
  return s;
}

std::vector<Smoke3dSizeRow> read_smoke3d_sizes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCategory::InputFile, "cannot open 3D smoke size file", {path});
  std::vector<Smoke3dSizeRow> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::vector<double> v;
    double x;
    while (ls >> x) v.push_back(x);
    if (!ls.eof()) throw Error(ErrorCategory::InputFile, "3D smoke size line is not all numbers", {path, line_no});
    if (line_no == 1) {
      if (v.size() != 1)
        throw Error(ErrorCategory::InputFile, "3D smoke size file must start with a version line", {path, 1});
      continue;
    }
    if (v.empty()) continue;
    if (v.size() != 4 && v.size() != 6)
      throw Error(ErrorCategory::InputFile,
                  "3D smoke size line has " + std::to_string(v.size()) + " columns, expected 4 or 6", {path, line_no});
    for (double e : v)
      if (!std::isfinite(e))
        throw Error(ErrorCategory::InputFile, "non-finite number in 3D smoke size line", {path, line_no});
    // Byte counts: whole, non-negative and below 2^53 (a damaged line must not reach the
    // integer conversion: fuzzing found 8e107 there).
    for (std::size_t k : {std::size_t(1), std::size_t(2), std::size_t(4)})
      if (k < v.size() && !(v[k] >= 0 && v[k] <= 9.007e15 && v[k] == std::floor(v[k])))
        throw Error(ErrorCategory::InputFile, "3D smoke size line has a byte count that is not a whole number >= 0",
                    {path, line_no});
    Smoke3dSizeRow r;
    r.time = v[0];
    r.nchars_in = (long long)v[1];
    r.nchars_out = (long long)v[2];
    r.maxval = v[3];
    if (v.size() == 6) {
      r.nchars_density_out = (long long)v[4];
      r.max_density = v[5];
      if (r.max_density < 0) throw Error(ErrorCategory::InputFile, "negative max_density", {path, line_no});
    }
    if (!rows.empty() && !(r.time > rows.back().time))
      throw Error(ErrorCategory::InputFile, "3D smoke size time does not increase", {path, line_no});
    rows.push_back(r);
  }
  if (rows.empty()) throw Error(ErrorCategory::InputFile, "3D smoke size file lists no frames", {path});
  return rows;
}

Smoke3dDensity read_smoke3d_density(const std::string& s3dd_path, const std::string& sz_path) {
  const Smoke3dFile bytes = read_smoke3d_file(s3dd_path);
  const auto rows = read_smoke3d_sizes(sz_path);
  if (rows.size() != bytes.times.size()) {
    std::error_code ec;
    const auto end = std::int64_t(std::filesystem::file_size(s3dd_path, ec));
    throw Error(ErrorCategory::InputFile,
                "the file has " + std::to_string(bytes.times.size()) + " frames up to its end, but " + sz_path + " lists " +
                    std::to_string(rows.size()),
                SourceLocation::at_byte(s3dd_path, ec ? -1 : end));
  }
  Smoke3dDensity d;
  d.nodes = bytes.nodes;
  d.times = bytes.times;
  for (std::size_t f = 0; f < rows.size(); ++f) {
    const int line = int(f) + 2;
    if (rows[f].max_density < 0)
      throw Error(ErrorCategory::InputFile, "size file has no max_density column (FDS < 6.10 or not a soot file)",
                  {sz_path, line});
    // The .sz times are printed to ~9 digits; the binary time is float32.
    if (std::abs(rows[f].time - bytes.times[f]) > 1e-5 * std::max(1.0, std::abs(bytes.times[f])))
      throw Error(ErrorCategory::InputFile,
                  "frame time " + std::to_string(bytes.times[f]) + " s disagrees with " + sz_path + ":" +
                      std::to_string(line) + " (" + std::to_string(rows[f].time) + " s)",
                  SourceLocation::at_byte(s3dd_path, bytes.frame_offsets[f]));
    std::vector<double> rho(bytes.num_nodes());
    for (std::size_t n = 0; n < rho.size(); ++n) rho[n] = double(bytes.frames[f][n]) / 254.0 * rows[f].max_density;
    d.frames.push_back(std::move(rho));
  }
  return d;
}

}  // namespace vst::mesh::fds
