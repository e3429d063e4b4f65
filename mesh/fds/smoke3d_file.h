#pragma once
// FDS 3D smoke files: .s3d (run-length encoded bytes), its text index .s3d.sz, and .s3dd
// (soot density bytes, FDS >= 6.10.0). README "3D smoke .s3d, .s3d.sz, .s3dd"; FDS
// smvv.f90 SMOKE3D_TO_FILE and RLE; Smokeview compress.c UnCompressRLE.
//
// | record         | type        | meaning                                                  |
// |----------------|-------------|----------------------------------------------------------|
// | header         | int32[8]    | 1 (endian check), version (0 = RLE), 0 IBAR 0 JBAR 0 KBAR |
// | per frame      | float32     | time, s                                                  |
// |                | int32[2]    | nchars_in = (IBAR+1)(JBAR+1)(KBAR+1), nchars_out         |
// |                | uint8[out]  | RLE bytes (an empty record when nchars_out = 0)          |
//
// RLE: byte 255 is the marker; "255 v n" is v repeated n times; any other byte is a literal.
// (The User's Guide says "#nc"; the code writes marker, value, count.) Values sit at grid
// nodes 0..IBAR x 0..JBAR x 0..KBAR, i fastest, each the plain mean of the 8 cells around the
// node (no solid masking). Byte meaning:
//   soot opacity (.s3d, K_m > 0):  b = nint(254 (1 - exp(-K_m dx rho)))
//   HRRPUV:                        b = int(254 clip(q, 0, 1200)/1200)       kW/m^3
//   temperature:                   b = int(254 (clip(T, 20, 2000) - 20)/1980)  degC
//   soot density (.s3dd):          b = nint(254 rho / max_density), max_density per frame
//                                  from column 6 of the .sz line.
// .sz text: a first line "0", then per frame "time nchars_in nchars_out maxval
// [nchars_density_out max_density]" (6 columns for soot since FDS 6.10.0).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vst::mesh::fds {

struct Smoke3dFile {
  std::string path;
  int version = 0;
  std::array<int, 3> nodes{};                     // IBAR+1, JBAR+1, KBAR+1
  std::vector<double> times;                      // s, strictly increasing
  std::vector<std::vector<std::uint8_t>> frames;  // decoded bytes per node, i fastest
  std::vector<std::int64_t> frame_offsets;        // byte offset of each frame's time record
  std::size_t num_nodes() const { return std::size_t(nodes[0]) * nodes[1] * nodes[2]; }
};

struct Smoke3dSizeRow {
  double time = 0;
  long long nchars_in = 0, nchars_out = 0;
  double maxval = 0;
  long long nchars_density_out = -1;  // -1: column absent (not soot, or FDS < 6.10)
  double max_density = -1;            // kg/m^3; -1: absent
};

// Decodes one RLE record; fails (InputFile, file + offset) if it does not give exactly
// `expected` bytes or a run is cut short.
std::vector<std::uint8_t> decode_smoke3d_rle(const std::vector<char>& in, std::size_t expected, const std::string& path,
                                             std::int64_t payload_offset);

// Reads .s3d or .s3dd (the same layout). Only RLE version 0 is supported; another version
// is NotImplemented.
Smoke3dFile read_smoke3d_file(const std::string& path);

// Reads the .s3d.sz index; vst::Error(InputFile, file + line) on a malformed line.
std::vector<Smoke3dSizeRow> read_smoke3d_sizes(const std::string& path);

// Soot density (kg/m^3) per node and frame from the .s3dd and the .sz of the same .s3d:
// rho = b/254 * max_density. The frame count and times of both must agree.
struct Smoke3dDensity {
  std::array<int, 3> nodes{};
  std::vector<double> times;
  std::vector<std::vector<double>> frames;
};
Smoke3dDensity read_smoke3d_density(const std::string& s3dd_path, const std::string& sz_path);

}  // namespace vst::mesh::fds
