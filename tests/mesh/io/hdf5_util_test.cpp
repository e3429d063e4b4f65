// The HDF5 helpers' storage: chunks of at most kChunkBytes, shuffle + deflate before the
// checksum when compressing, lossless at every level, float32 storage rounding to nearest and
// read back as double, a smooth field several times smaller than its raw bytes, and a dataset
// whose filter this library cannot decode refused by name.
#include "mesh/io/hdf5_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/case.h"
#include "tests/mesh/io/io_test_util.h"

using namespace vst::mesh;
using namespace vst::mesh::testing;

namespace {

// The filter ids of a dataset's pipeline, in write order.
std::vector<H5Z_filter_t> filters_of(const fs::path& file, const std::string& dataset, std::vector<hsize_t>* chunk) {
  h5::Reader r(file.string());
  h5::Dataset ds(H5Dopen2(r.file.get(), dataset.c_str(), H5P_DEFAULT));
  h5::PropertyList dcpl(H5Dget_create_plist(ds.get()));
  std::vector<H5Z_filter_t> ids;
  for (int i = 0; i < H5Pget_nfilters(dcpl.get()); ++i) {
    unsigned flags = 0, config = 0;
    std::size_t n = 0;
    ids.push_back(H5Pget_filter2(dcpl.get(), unsigned(i), &flags, &n, nullptr, 0, nullptr, &config));
  }
  if (chunk) {
    chunk->assign(8, 0);
    chunk->resize(std::size_t(std::max(0, H5Pget_chunk(dcpl.get(), 8, chunk->data()))));
  }
  return ids;
}

// A smooth field: what a solver writes for a slowly varying light field, tet by tet.
std::vector<double> smooth_field(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 40.0 + 3.0 * std::sin(1e-4 * double(i)) + 1e-3 * double(i % 7);
  return v;
}

void write_one(const fs::path& file, int level, const std::vector<hsize_t>& dims, const std::vector<double>& v,
               h5::RealStorage storage = h5::RealStorage::Float64) {
  h5::Writer w(file.string(), {}, level);
  w.write_reals("/field", dims, v.data(), storage);
  w.close();
}

TEST(Hdf5Storage, CaseDefaultIsTheMeasuredLevel) {
  EXPECT_EQ(vst::OutputSettings{}.compression, h5::kDefaultDeflateLevel);
}

TEST(Hdf5Storage, CompressedDatasetsShuffleAndDeflateBeforeTheChecksum) {
  ScratchFolder dir;
  const std::vector<double> v = smooth_field(300000);  // 2.4 MB: three chunks of rows
  write_one(dir / "c.h5", 1, {100000, 3}, v);
  std::vector<hsize_t> chunk;
  EXPECT_EQ(filters_of(dir / "c.h5", "/field", &chunk),
            (std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE, H5Z_FILTER_FLETCHER32}));
  ASSERT_EQ(chunk.size(), 2u);
  EXPECT_EQ(chunk[1], 3u);  // whole rows
  EXPECT_LE(chunk[0] * 3 * sizeof(double), h5::kChunkBytes);
  EXPECT_GE(chunk[0] * 3 * sizeof(double), h5::kChunkBytes - 3 * sizeof(double));
  write_one(dir / "u.h5", 0, {100000, 3}, v);
  EXPECT_EQ(filters_of(dir / "u.h5", "/field", nullptr), (std::vector<H5Z_filter_t>{H5Z_FILTER_FLETCHER32}));
}

TEST(Hdf5Storage, EveryLevelIsLossless) {
  ScratchFolder dir;
  std::vector<double> v = smooth_field(50000);
  v[17] = -0.0;
  v[18] = 1e-300;
  v[19] = std::numeric_limits<double>::max();
  for (int level : {0, 1, 4, 9}) {
    const fs::path p = dir.path() / "level" / std::to_string(level);
    fs::create_directories(p.parent_path());
    write_one(p, level, {v.size()}, v);
    const std::vector<double> r = h5::Reader(p.string()).read_reals("/field", {-1});
    ASSERT_EQ(r.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(std::memcmp(&r[i], &v[i], sizeof(double)), 0) << level << " " << i;
  }
}

// The low mantissa bytes of a computed double are noise that deflate cannot shrink; rounded to
// float32 most of that noise is gone and the shuffled high bytes form long runs (measured: 1.6x
// and 6.3x smaller than the raw doubles).
TEST(Hdf5Storage, SmoothFieldCompressesSeveralTimes) {
  ScratchFolder dir;
  const std::vector<double> v = smooth_field(500000);
  const double raw = double(v.size() * sizeof(double));
  write_one(dir / "c.h5", h5::kDefaultDeflateLevel, {v.size()}, v);
  write_one(dir / "f.h5", h5::kDefaultDeflateLevel, {v.size()}, v, h5::RealStorage::Float32);
  EXPECT_LT(double(fs::file_size(dir / "c.h5")), raw / 1.4) << fs::file_size(dir / "c.h5");
  EXPECT_LT(double(fs::file_size(dir / "f.h5")), raw / 5) << fs::file_size(dir / "f.h5");
}

TEST(Hdf5Storage, Float32RoundsToNearestAndReadsBackAsDouble) {
  ScratchFolder dir;
  const std::vector<double> v = {0.1, 1.0 / 3.0, -2.5e-7, 6.02214076e23, 0.0, 1.0 + 1e-12, 3.4e38};
  write_one(dir / "f.h5", 1, {v.size()}, v, h5::RealStorage::Float32);
  h5::Reader r((dir / "f.h5").string());
  std::vector<hsize_t> dims;
  h5::Dataset ds = r.open_dataset("/field", h5::Kind::Real, 1, dims);
  h5::Datatype type(H5Dget_type(ds.get()));
  EXPECT_EQ(H5Tget_size(type.get()), 4u);
  const std::vector<double> back = r.read_reals("/field", {(long long)v.size()});
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(back[i], h5::float32_rounded(v[i])) << i;
    EXPECT_LE(std::abs(back[i] - v[i]), std::ldexp(std::abs(v[i]), -24)) << i;
  }
}

TEST(Hdf5Storage, Float32OutOfRangeIsAnInternalError) {
  ScratchFolder dir;
  h5::Writer w((dir / "f.h5").string());
  const double too_big[] = {1.0, 1e39};
  try {
    w.write_reals("/field", {2}, too_big, h5::RealStorage::Float32);
    ADD_FAILURE() << "1e39 stored as float32";
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.category(), vst::ErrorCategory::Internal);
    EXPECT_NE(e.message().find("'/field'"), std::string::npos) << e.what();
  }
}

// A pass-through filter under a test id (256-511 are HDF5's ids for testing).
constexpr H5Z_filter_t kTestFilter = 300;
std::size_t pass_through(unsigned, std::size_t, const unsigned[], std::size_t nbytes, std::size_t*, void**) {
  return nbytes;
}

TEST(Hdf5Storage, UndecodableFilterIsNamed) {
  ScratchFolder dir;
  const H5Z_class2_t cls = {H5Z_CLASS_T_VERS, kTestFilter, 1, 1, "vst test filter", nullptr, nullptr, pass_through};
  ASSERT_GE(H5Zregister(&cls), 0);
  {
    h5::silence_hdf5_errors();
    h5::File f(H5Fcreate((dir / "x.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    const hsize_t n = 100;
    h5::Dataspace space(H5Screate_simple(1, &n, nullptr));
    h5::PropertyList dcpl(H5Pcreate(H5P_DATASET_CREATE));
    ASSERT_GE(H5Pset_chunk(dcpl.get(), 1, &n), 0);
    ASSERT_GE(H5Pset_filter(dcpl.get(), kTestFilter, H5Z_FLAG_MANDATORY, 0, nullptr), 0);
    h5::Dataset ds(H5Dcreate2(f.get(), "field", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
    const std::vector<double> v(n, 1.0);
    ASSERT_GE(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  }
  ASSERT_GE(H5Zunregister(kTestFilter), 0);  // as if written where that filter was installed
  expect_input_error([&] { h5::Reader((dir / "x.h5").string()).read_reals("/field", {100}); }, dir / "x.h5",
                     "dataset '/field' is stored with HDF5 filter 300 (vst test filter)");
}

}  // namespace
