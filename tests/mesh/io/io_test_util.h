#pragma once
// Shared by the mesh/io tests: scratch folders, damaged copies of files, and a check that a
// reader failed the way users should see it (vst::Error, InputFile, naming file and dataset).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"

namespace vst::mesh::testing {
namespace fs = std::filesystem;

// A fresh, empty folder per test, removed afterwards.
class ScratchFolder {
public:
  ScratchFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
        ("vst_io_test_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

private:
  fs::path path_;
};

inline std::vector<std::string> folder_entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

inline std::string random_bytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (auto& c : s) c = char(rng() & 0xff);
  return s;
}

// Copies `source` to `copy` and lets `edit` change it through the HDF5 C API.
inline void edit_copy(const fs::path& source, const fs::path& copy, const std::function<void(hid_t)>& edit) {
  fs::copy_file(source, copy, fs::copy_options::overwrite_existing);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(copy.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  ASSERT_GE(H5Fclose(f), 0);
}

// Replaces dataset `name` with a new one of the given type, shape and raw contents.
inline void replace_dataset(hid_t file, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                            const void* data) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) { ASSERT_GE(H5Ldelete(file, name.c_str(), H5P_DEFAULT), 0); }
  const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  const hid_t ds = H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(ds, 0);
  ASSERT_GE(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), 0);
  H5Dclose(ds);
  H5Sclose(space);
}

// File offset of the first chunk of a chunked dataset (where its raw numbers are).
inline haddr_t first_chunk_address(const fs::path& file, const std::string& dataset) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t offset[8];
  unsigned filter_mask = 0;
  haddr_t addr = HADDR_UNDEF;
  hsize_t size = 0;
  if (H5Dget_chunk_info(d, space, 0, offset, &filter_mask, &addr, &size) < 0) addr = HADDR_UNDEF;
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return addr;
}

// A copy of `source` with the byte at `offset` inverted.
inline void flip_byte(const fs::path& source, const fs::path& copy, std::size_t offset) {
  std::string bytes = read_bytes(source);
  ASSERT_LT(offset, bytes.size());
  bytes[offset] = char(~bytes[offset]);
  write_bytes(copy, bytes);
}

// Runs `read` and expects vst::Error(InputFile) naming `file`, with `needle` in its message.
inline void expect_input_error(const std::function<void()>& read, const fs::path& file, const std::string& needle) {
  try {
    read();
    ADD_FAILURE() << "no error for " << file << " (expected one mentioning '" << needle << "')";
  } catch (const vst::Error& e) {
    EXPECT_EQ(e.category(), vst::ErrorCategory::InputFile) << e.what();
    EXPECT_EQ(e.where().file, file.string()) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << "message: " << e.what() << "\nexpected: " << needle;
  } catch (const std::exception& e) { ADD_FAILURE() << "wrong exception type for " << file << ": " << e.what(); }
}

// Truncations of a good file at several offsets, each of which must be refused cleanly.
inline std::vector<std::size_t> truncation_offsets(std::size_t size) {
  return {0, 4, 8, 64, 200, 512, 1000, size / 4, size / 3, size / 2, 2 * size / 3, size - 100, size - 8, size - 1};
}

}  // namespace vst::mesh::testing
