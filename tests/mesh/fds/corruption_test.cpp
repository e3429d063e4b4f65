// Damaged FDS files: every reader, fed copies of real files cut short at many offsets or with
// bytes overwritten, either parses to valid data or throws vst::Error(InputFile) naming the
// file and a byte offset inside it -- never a crash, a hang, a huge allocation or zeros.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <unistd.h>

#include "mesh/fds/boundary_file.h"
#include "mesh/fds/fortran_file.h"
#include "mesh/fds/plot3d_file.h"
#include "mesh/fds/slice_file.h"
#include "mesh/fds/smoke3d_file.h"
#include "tests/mesh/fds/fds_test_util.h"

namespace vst::mesh::fds {
namespace {

using test::expect_error;
using test::fds_file;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string write_temp(const std::string& name, const std::string& bytes) {
  // The pid keeps concurrent runs (ctest -j, other build folders) apart.
  const auto path =
      (std::filesystem::temp_directory_path() / ("vst_fds_" + std::to_string(::getpid()) + "_" + name)).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// A reader under test: reads `path` and checks what it got is self-consistent.
using Reader = std::function<void(const std::string& path)>;

struct Case {
  const char* name;
  std::string source;
  Reader read;
};

std::vector<Case> cases() {
  return {
      {"slice_plane", fds_file("box_tiny", "box_tiny_1_1.sf"),
       [](const std::string& p) {
         const SliceFile s = read_slice_file(p);
         for (const auto& f : s.frames) ASSERT_EQ(f.size(), s.values_per_frame());
       }},
      {"slice_3d", fds_file("box_tiny", "box_tiny_1_8.sf"),
       [](const std::string& p) {
         const SliceFile s = read_slice_file(p);
         for (const auto& f : s.frames) ASSERT_EQ(f.size(), s.values_per_frame());
       }},
      {"smoke3d", fds_file("box_tiny", "box_tiny_1_1.s3d"),
       [](const std::string& p) {
         const Smoke3dFile s = read_smoke3d_file(p);
         for (const auto& f : s.frames) ASSERT_EQ(f.size(), s.num_nodes());
       }},
      {"smoke3d_density", fds_file("box_tiny", "box_tiny_1_1.s3dd"),
       [](const std::string& p) { read_smoke3d_density(p, fds_file("box_tiny", "box_tiny_1_1.s3d.sz")); }},
      {"plot3d_q", fds_file("box_tiny", "box_tiny_1_5p00.q"), [](const std::string& p) { read_plot3d_solution(p); }},
      {"plot3d_xyz", fds_file("box_tiny", "box_tiny_1.xyz"), [](const std::string& p) { read_plot3d_grid(p); }},
      {"boundary", fds_file("corridor_100kw_rad", "corridor_100kw_rad_1_2.bf"),
       [](const std::string& p) {
         const BoundaryFile b = read_boundary_file(p);
         for (const auto& f : b.frames) ASSERT_EQ(f.size(), b.patches.size());
       }},
  };
}

// Either fine, or InputFile naming `path` and an offset within [0, size].
void expect_clean_outcome(const Case& c, const std::string& path, std::size_t size, const std::string& what) {
  try {
    c.read(path);
  } catch (const Error& e) {
    // NotImplemented only where the damage turned the file into a known, unsupported variant.
    EXPECT_TRUE(e.category() == ErrorCategory::InputFile || e.category() == ErrorCategory::NotImplemented)
        << what << ": " << e.what();
    EXPECT_EQ(e.where().file, path) << what << ": " << e.what();
    EXPECT_GE(e.where().byte_offset, 0) << what << ": " << e.what();
    EXPECT_LE(e.where().byte_offset, std::int64_t(size)) << what << ": " << e.what();
  } catch (const std::exception& e) { ADD_FAILURE() << what << ": non-vst exception " << e.what(); }
}

// Offsets to try: every byte of the headers, then a stride through the rest, and the end.
std::vector<std::size_t> offsets(std::size_t size) {
  std::vector<std::size_t> o;
  for (std::size_t i = 0; i < std::min<std::size_t>(size, 160); ++i) o.push_back(i);
  const std::size_t stride = std::max<std::size_t>(1, size / 150);
  for (std::size_t i = 160; i < size; i += stride) o.push_back(i);
  o.push_back(size - 1);
  return o;
}

// One test per reader, so that each stays well under the 10 s budget.
class FdsDamagedFile : public ::testing::TestWithParam<std::size_t> {};

TEST_P(FdsDamagedFile, TruncatedFailsCleanlyOrReadsFewerFrames) {
  const Case c = cases()[GetParam()];
  const std::string bytes = read_bytes(c.source);
  ASSERT_FALSE(bytes.empty()) << c.source;
  for (std::size_t cut : offsets(bytes.size())) {
    const std::string path = write_temp(std::string(c.name) + "_cut", bytes.substr(0, cut));
    expect_clean_outcome(c, path, cut, std::string(c.name) + " cut at " + std::to_string(cut));
  }
}

TEST_P(FdsDamagedFile, OverwrittenBytesFailCleanlyOrParse) {
  const Case c = cases()[GetParam()];
  const std::string bytes = read_bytes(c.source);
  const unsigned char patterns[] = {0xFF, 0x80};  // all bits; the top bit (sign of a marker or float)
  for (std::size_t at : offsets(bytes.size()))
    for (unsigned char pat : patterns) {
      std::string damaged = bytes;
      damaged[at] = char(static_cast<unsigned char>(damaged[at]) ^ pat);
      const std::string path = write_temp(std::string(c.name) + "_flip", damaged);
      expect_clean_outcome(c, path, bytes.size(), std::string(c.name) + " byte " + std::to_string(at));
    }
}

INSTANTIATE_TEST_SUITE_P(EveryReader, FdsDamagedFile, ::testing::Range<std::size_t>(0, 7),
                         [](const auto& info) { return std::string(cases()[info.param].name); });

void put_int(std::string& b, std::size_t at, std::int32_t v) { std::memcpy(&b[at], &v, 4); }
void put_float(std::string& b, std::size_t at, float v) { std::memcpy(&b[at], &v, 4); }

TEST(FdsCorruption, HugeLengthsAreRefusedBeforeAllocating) {
  std::string sf = read_bytes(fds_file("box_tiny", "box_tiny_1_1.sf"));
  // Header: 3 label records (38 bytes each), then the ijk record; set i2 = 2^24, k2 = 2^24.
  std::string big = sf;
  put_int(big, 3 * 38 + 4 + 4, 1 << 24);
  put_int(big, 3 * 38 + 4 + 20, 1 << 24);
  auto path = write_temp("huge_ijk.sf", big);
  Error e = expect_error([&] { read_slice_file(path); });
  EXPECT_EQ(e.where().byte_offset, 3 * 38);
  // The first time record's marker claims 2 GB.
  big = sf;
  put_int(big, 3 * 38 + 32, 0x7FFFFFF0);
  path = write_temp("huge_record.sf", big);
  e = expect_error([&] { read_slice_file(path); });
  EXPECT_EQ(e.where().byte_offset, 3 * 38 + 32);

  std::string s3d = read_bytes(fds_file("box_tiny", "box_tiny_1_1.s3d"));
  put_int(s3d, 4 + 12, 1 << 30);  // IBAR
  path = write_temp("huge.s3d", s3d);
  EXPECT_EQ(expect_error([&] { read_smoke3d_file(path); }).category(), ErrorCategory::InputFile);

  std::string q = read_bytes(fds_file("box_tiny", "box_tiny_1_5p00.q"));
  put_int(q, 4, 100000);
  put_int(q, 8, 100000);
  path = write_temp("huge.q", q);
  EXPECT_EQ(expect_error([&] { read_plot3d_solution(path); }).where().byte_offset, 4);

  std::string bf = read_bytes(fds_file("corridor_100kw_rad", "corridor_100kw_rad_1_2.bf"));
  put_int(bf, 3 * 38 + 4, 1 << 30);  // npatch
  path = write_temp("huge.bf", bf);
  EXPECT_EQ(expect_error([&] { read_boundary_file(path); }).where().byte_offset, 3 * 38);
}

TEST(FdsCorruption, TimeGoingBackwardsAndNaNNameTheirOffsets) {
  const std::string sf = read_bytes(fds_file("box_tiny", "box_tiny_1_1.sf"));
  const std::size_t header = 3 * 38 + 32, frame = 12 + 8 + 121 * 4;
  std::string back = sf;
  put_float(back, header + 2 * frame + 4, 0.1f);  // frame 2's time below frame 1's 0.64 s
  auto path = write_temp("backwards.sf", back);
  Error e = expect_error([&] { read_slice_file(path); });
  EXPECT_EQ(e.where().byte_offset, std::int64_t(header + 2 * frame));
  EXPECT_NE(e.message().find("does not increase"), std::string::npos);

  std::string nan = sf;
  put_float(nan, header + frame + 12 + 4 + 4 * 7, std::nanf(""));  // frame 1, value 7
  path = write_temp("nan.sf", nan);
  e = expect_error([&] { read_slice_file(path); });
  EXPECT_EQ(e.where().byte_offset, std::int64_t(header + frame + 12 + 4 + 4 * 7));
}

TEST(FdsCorruption, FrameCountMismatchWithTheSizeFile) {
  const std::string d = read_bytes(fds_file("box_tiny", "box_tiny_1_1.s3dd"));
  const Smoke3dFile full = read_smoke3d_file(fds_file("box_tiny", "box_tiny_1_1.s3dd"));
  // Drop the last frame at its exact boundary: the file alone is valid, the pair is not.
  std::size_t end = 40;  // header record
  for (std::size_t f = 0; f + 1 < full.times.size(); ++f) {
    std::int32_t n;
    std::memcpy(&n, &d[end + 12 + 16], 4);  // after the time (12 bytes) and size (16) records: the data marker
    end += 12 + 16 + 8 + std::size_t(n);
  }
  const auto path = write_temp("short.s3dd", d.substr(0, end));
  EXPECT_EQ(read_smoke3d_file(path).times.size(), full.times.size() - 1);
  const Error e = expect_error([&] { read_smoke3d_density(path, fds_file("box_tiny", "box_tiny_1_1.s3d.sz")); });
  EXPECT_EQ(e.category(), ErrorCategory::InputFile);
  EXPECT_EQ(e.where().file, path);
  EXPECT_EQ(e.where().byte_offset, std::int64_t(end));
}

TEST(FdsCorruption, RleRunsThatOverflowOrStopShort) {
  const std::vector<char> overflow = {char(255), 5, char(200)};
  EXPECT_EQ(expect_error([&] { decode_smoke3d_rle(overflow, 100, "x.s3d", 50); }).where().byte_offset, 50);
  const std::vector<char> cut = {1, 2, char(255), 5};
  EXPECT_EQ(expect_error([&] { decode_smoke3d_rle(cut, 100, "x.s3d", 50); }).where().byte_offset, 52);
  const std::vector<char> short_frame = {1, 2, 3};
  EXPECT_EQ(expect_error([&] { decode_smoke3d_rle(short_frame, 4, "x.s3d", 0); }).category(), ErrorCategory::InputFile);
  const std::vector<char> ok = {7, char(255), 9, 4};
  EXPECT_EQ(decode_smoke3d_rle(ok, 5, "x.s3d", 0), (std::vector<std::uint8_t>{7, 9, 9, 9, 9}));
}

}  // namespace
}  // namespace vst::mesh::fds
