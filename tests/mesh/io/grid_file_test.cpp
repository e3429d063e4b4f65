// The regular-grid field file: exact round trips, files written the way h5py writes them
// (float32 arrays, variable-length string attribute), and clean errors for bad files.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/io/grid_file.h"
#include "tests/mesh/io/io_test_util.h"

using namespace vst::mesh;
using namespace vst::mesh::testing;

namespace {

GridField sample_grid(bool with_solid) {
  GridField g;
  g.x = {0.0, 0.1, 0.25, 0.45, 0.7};  // stretched
  g.y = {-0.6, -0.2, 0.6};
  g.z = {0.0, 1.0 / 3, 0.8, 1.2};
  g.times = {0.0, 7.5, 15.0};
  g.quantity = vst::MediumSettings::Quantity::Extinction;
  for (std::size_t f = 0; f < g.times.size(); ++f) {
    std::vector<double> frame(g.num_cells());
    for (std::size_t c = 0; c < frame.size(); ++c) frame[c] = std::exp(-double(c) / 7) * double(f + 1) / 3;
    g.frames.push_back(frame);
  }
  if (with_solid) {
    g.solid.assign(g.num_cells(), 0);
    g.solid[g.index(3, 1, 2)] = 1;
    g.solid[g.index(0, 0, 0)] = 1;
  }
  return g;
}

void expect_equal(const GridField& a, const GridField& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.times, b.times);
  EXPECT_EQ(a.quantity, b.quantity);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.solid, b.solid);
}

void write_dataset(hid_t f, const char* name, hid_t file_type, hid_t mem_type, std::vector<hsize_t> dims, const void* data) {
  const hid_t s = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  const hid_t d = H5Dcreate2(f, name, file_type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  ASSERT_GE(H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), 0);
  H5Dclose(d);
  H5Sclose(s);
}

// Replaces the root attribute "quantity" by a variable-length UTF-8 string, as h5py writes
// `f.attrs["quantity"] = "..."`.
void set_vlen_quantity(hid_t f, const char* value) {
  if (H5Aexists(f, "quantity") > 0) H5Adelete(f, "quantity");
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  const hid_t s = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, "quantity", t, s, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(H5Awrite(a, t, &value), 0);
  H5Aclose(a);
  H5Sclose(s);
  H5Tclose(t);
}

}  // namespace

TEST(GridFile, RoundTripWithSolidMask) {
  ScratchFolder dir;
  const GridField g = sample_grid(true);
  write_grid_file(dir / "field.h5", g);
  const GridField r = read_grid_file(dir / "field.h5");
  expect_equal(r, g);
  EXPECT_EQ(r.source, (dir / "field.h5").string());
  EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"field.h5"}));
}

TEST(GridFile, RoundTripWithoutSolidMask) {
  ScratchFolder dir;
  GridField g = sample_grid(false);
  g.quantity = vst::MediumSettings::Quantity::SootDensity;
  write_grid_file(dir / "field.h5", g);
  expect_equal(read_grid_file(dir / "field.h5"), g);
}

TEST(GridFile, ReadsAFileWrittenTheWayH5pyWritesIt) {
  // float32 axes and frames, an int64 mask and a variable-length string attribute: what
  // `f["frames"] = np.float32(...)`, `f["solid"] = mask.astype(int)` and `f.attrs[...] = str`
  // produce. The reader converts to double on read.
  ScratchFolder dir;
  const fs::path p = dir / "h5py_style.h5";
  const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const float x[] = {0, 0.5f, 1}, y[] = {0, 2}, z[] = {0, 0.25f, 0.75f}, times[] = {1.5f};
  const float frames[1][2][1][2] = {{{{0.5f, 1}}, {{0.25f, 0}}}};
  const std::int64_t solid[2][1][2] = {{{0, 0}}, {{0, 1}}};
  write_dataset(f, "x", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {3}, x);
  write_dataset(f, "y", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {2}, y);
  write_dataset(f, "z", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {3}, z);
  write_dataset(f, "times", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {1}, times);
  write_dataset(f, "frames", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {1, 2, 1, 2}, frames);
  write_dataset(f, "solid", H5T_STD_I64LE, H5T_NATIVE_INT64, {2, 1, 2}, solid);
  set_vlen_quantity(f, "soot_density");
  H5Fclose(f);
  const GridField g = read_grid_file(p);
  EXPECT_EQ(g.x, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(g.z, (std::vector<double>{0, 0.25, 0.75}));
  EXPECT_EQ(g.times, (std::vector<double>{1.5}));
  EXPECT_EQ(g.quantity, vst::MediumSettings::Quantity::SootDensity);
  // (i, j, k) -> frames[k][j][i]: i fastest in memory.
  EXPECT_EQ(g.frames[0], (std::vector<double>{0.5, 1, 0.25, 0}));
  EXPECT_EQ(g.frames[0][g.index(1, 0, 0)], 1.0);
  EXPECT_EQ(g.frames[0][g.index(0, 0, 1)], 0.25);
  EXPECT_EQ(g.solid, (std::vector<std::uint8_t>{0, 0, 0, 1}));
}

TEST(GridFile, AcceptsAFixedLengthQuantityAttribute) {
  // h5py writes np.bytes_ values (and other tools C strings) as fixed-length, padded strings.
  ScratchFolder dir;
  GridField g = sample_grid(false);
  g.quantity = vst::MediumSettings::Quantity::SootDensity;
  write_grid_file(dir / "a.h5", g);
  edit_copy(dir / "a.h5", dir / "b.h5", [](hid_t f) {
    H5Adelete(f, "quantity");
    const char value[32] = "extinction_coefficient";  // NUL-padded to 32 bytes
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, sizeof value);
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    const hid_t s = H5Screate(H5S_SCALAR), a = H5Acreate2(f, "quantity", t, s, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(H5Awrite(a, t, value), 0);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
  });
  EXPECT_EQ(read_grid_file(dir / "b.h5").quantity, vst::MediumSettings::Quantity::Extinction);
}

TEST(GridFile, BadFilesAreInputErrorsNamingTheProblem) {
  ScratchFolder dir;
  const fs::path good = dir / "good.h5", bad = dir / "bad.h5";
  write_grid_file(good, sample_grid(true));
  auto check = [&](const std::function<void(hid_t)>& edit, const std::string& needle) {
    SCOPED_TRACE(needle);
    edit_copy(good, bad, edit);
    expect_input_error([&] { read_grid_file(bad); }, bad, needle);
  };
  const GridField g = sample_grid(true);
  std::vector<double> flat;
  for (const auto& f : g.frames) flat.insert(flat.end(), f.begin(), f.end());
  std::vector<double> nan_frames = flat, negative = flat;
  nan_frames[g.num_cells() + 5] = NAN;
  negative[7] = -1e-3;
  const std::vector<double> x_decreasing = {0.0, 0.1, 0.1, 0.45, 0.7};
  std::vector<std::uint8_t> mask(g.num_cells(), 0);
  mask[3] = 2;
  const int x_int[5] = {0, 1, 2, 3, 4};
  const auto T = hsize_t(g.times.size()), nz = hsize_t(g.nz()), ny = hsize_t(g.ny()), nx = hsize_t(g.nx());

  check([](hid_t f) { H5Ldelete(f, "/frames", H5P_DEFAULT); }, "missing dataset '/frames'");
  check([](hid_t f) { H5Ldelete(f, "/times", H5P_DEFAULT); }, "missing dataset '/times'");
  check(
      [&](hid_t f) {
        replace_dataset(f, "/frames", H5T_NATIVE_DOUBLE, {T, nz, ny * nx}, flat.data());
      },
      "'/frames' must be a 4-D array");
  check(
      [&](hid_t f) {
        replace_dataset(f, "/frames", H5T_NATIVE_DOUBLE, {T, nx, ny, nz}, flat.data());
      },
      "expected (times, nz, ny, nx) = (3, 3, 2, 4)");
  check(
      [&](hid_t f) {
        replace_dataset(f, "/frames", H5T_NATIVE_DOUBLE, {T, nz, ny, nx}, nan_frames.data());
      },
      "non-finite value");
  check(
      [&](hid_t f) {
        replace_dataset(f, "/frames", H5T_NATIVE_DOUBLE, {T, nz, ny, nx}, negative.data());
      },
      "negative value");
  check([&](hid_t f) { replace_dataset(f, "/x", H5T_NATIVE_DOUBLE, {5}, x_decreasing.data()); }, "not strictly increasing");
  check([&](hid_t f) { replace_dataset(f, "/x", H5T_NATIVE_INT, {5}, x_int); }, "'/x' must hold floating-point");
  check(
      [&](hid_t f) {
        replace_dataset(f, "/solid", H5T_NATIVE_UINT8, {nz, ny, nx}, mask.data());
      },
      "'/solid' must hold 0 or 1");
  check(
      [&](hid_t f) {
        replace_dataset(f, "/solid", H5T_NATIVE_UINT8, {nz, ny * nx}, mask.data());
      },
      "'/solid' must be a 3-D array");
  check([](hid_t f) { H5Adelete(f, "quantity"); }, "missing attribute 'quantity'");
  check([](hid_t f) { set_vlen_quantity(f, "smoke"); }, "'smoke'");

  write_bytes(bad, random_bytes(3000, 11));
  expect_input_error([&] { read_grid_file(bad); }, bad, "not an HDF5 file");
  expect_input_error([&] { read_grid_file(dir / "missing.h5"); }, dir / "missing.h5", "does not exist");
  const std::string bytes = read_bytes(good);
  for (std::size_t cut : truncation_offsets(bytes.size())) {
    SCOPED_TRACE("cut at byte " + std::to_string(cut));
    write_bytes(bad, bytes.substr(0, cut));
    expect_input_error([&] { read_grid_file(bad); }, bad, "");
  }
}

TEST(GridFile, DamagedNumbersFailTheirChecksum) {
  ScratchFolder dir;
  write_grid_file(dir / "field.h5", sample_grid(true));
  for (const std::string name : {"/x", "/frames", "/solid"}) {
    SCOPED_TRACE(name);
    const haddr_t addr = first_chunk_address(dir / "field.h5", name);
    ASSERT_NE(addr, HADDR_UNDEF);
    flip_byte(dir / "field.h5", dir / "flipped.h5", std::size_t(addr) + 1);
    expect_input_error([&] { read_grid_file(dir / "flipped.h5"); }, dir / "flipped.h5", "'" + name + "'");
  }
}

TEST(GridFile, InvalidFieldIsNotWritten) {
  ScratchFolder dir;
  GridField g = sample_grid(false);
  g.frames[1][4] = INFINITY;
  EXPECT_THROW(write_grid_file(dir / "field.h5", g), vst::Error);
  EXPECT_TRUE(folder_entries(dir.path()).empty());
}

TEST(GridFile, FailedWriteKeepsThePreviousFile) {
  ScratchFolder dir;
  const GridField first = sample_grid(true);
  write_grid_file(dir / "field.h5", first);
  fs::create_directories(dir / "blocked.h5");  // a folder where the file should go
  EXPECT_THROW(write_grid_file(dir / "blocked.h5", first), vst::Error);
  EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"blocked.h5", "field.h5"}));
  expect_equal(read_grid_file(dir / "field.h5"), first);
}
