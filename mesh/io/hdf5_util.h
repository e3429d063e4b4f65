#pragma once
// Internal to the HDF5 adapters (mesh/io/*.cpp, solver/stage/solution_file.cpp): RAII handles and checked read/write
// helpers over the HDF5 C API (hdf5_util.cpp reads, hdf5_writer.cpp writes).
// Never include this from a public header (DESIGN.md: HDF5 types stay in .cpp adapters).
//
// Every failure becomes vst::Error: InputFile for readers (message names the dataset or
// attribute, location names the file), Io for writers. HDF5's own error stack printing is
// switched off (silence_hdf5_errors) because its messages go to stderr and name HDF5
// internals; we translate the failure into one sentence about the user's file instead.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"

namespace vst::mesh::h5 {

// Turns HDF5's automatic error printing off, once per process. HDF5 keeps this as library
// state (not ours), so doing it on first use from the readers/writers is enough.
void silence_hdf5_errors();

// Owns one HDF5 identifier and closes it with the matching H5?close on destruction.
template <herr_t (*Close)(hid_t)>
class Handle {
public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  explicit operator bool() const { return valid(); }
  // Closes now and reports whether HDF5 accepted the close (a file close flushes: writers must
  // check it, a failed flush is a failed write).
  bool close() {
    if (id_ < 0) return true;
    const herr_t status = Close(id_);
    id_ = H5I_INVALID_HID;
    return status >= 0;
  }
  void reset() { close(); }

private:
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Dataspace = Handle<H5Sclose>;
using Datatype = Handle<H5Tclose>;
using Attribute = Handle<H5Aclose>;
using PropertyList = Handle<H5Pclose>;

// File access properties of every reader and writer: file locking where the file system has it.
PropertyList locking_access_properties();

// ---------------------------------------------------------------------------------------------
// Reading. `file` is the path used in error locations.

enum class Kind { Real, Integer };  // the HDF5 type class a dataset must have

struct Reader {
  File file;
  std::string path;

  // Opens read-only; InputFile error if missing, not HDF5, truncated or unreadable.
  explicit Reader(const std::string& file_path);

  [[noreturn]] void fail(const std::string& message) const;

  bool has_link(const std::string& name) const;  // "/a/b": every component must exist
  // Refuses a dataset stored with a (mandatory) filter this HDF5 library cannot decode, naming
  // it, rather than failing later as "damaged". Called by open_dataset.
  void require_filters(const Dataset& ds, const std::string& name) const;
  // Opens a dataset, checks its type class and rank, returns its dimensions.
  Dataset open_dataset(const std::string& name, Kind kind, int rank, std::vector<hsize_t>& dims) const;
  // Whole dataset, checked: rank and, where expected[i] >= 0, each dimension.
  std::vector<double> read_reals(const std::string& name, const std::vector<long long>& expected,
                                 std::vector<hsize_t>* dims = nullptr) const;
  std::vector<std::int64_t> read_integers(const std::string& name, const std::vector<long long>& expected,
                                          std::vector<hsize_t>* dims = nullptr) const;
  // One slab [index, ...] of the leading dimension of a rank-r real dataset (r >= 2).
  void read_real_slab(const Dataset& ds, const std::string& name, const std::vector<hsize_t>& dims, hsize_t index,
                      std::vector<double>& out) const;
  std::vector<std::string> read_strings(const std::string& name) const;  // 1-D, fixed or variable length

  bool has_attribute(const std::string& object, const std::string& attr) const;
  std::vector<std::string> attribute_names(const std::string& object) const;
  std::string read_string_attribute(const std::string& object, const std::string& attr) const;
  double read_real_attribute(const std::string& object, const std::string& attr) const;
  std::int64_t read_integer_attribute(const std::string& object, const std::string& attr) const;
};

// ---------------------------------------------------------------------------------------------
// Writing. Every helper throws vst::Error(Io) naming `path` and the object on failure.
//
// Every non-empty dataset is chunked (whole trailing rows, up to kChunkBytes of them) and
// filtered, in this order on write (reverse on read):
//
// | filter      | when                  | why                                                      |
// |-------------|-----------------------|----------------------------------------------------------|
// | shuffle     | deflate_level > 0     | groups the bytes of equal significance: exponents and    |
// |             |                       | high mantissa bytes of smooth fields become long runs    |
// | deflate     | deflate_level > 0     | zlib, in every Debian libhdf5 build (no szip/optional    |
// |             |                       | filters: a file must open wherever HDF5 does)            |
// | Fletcher-32 | always                | last, so a damaged chunk fails its checksum before       |
// |             |                       | inflate sees it                                          |

// Default deflate level of mesh.h5 and solution.h5 ([output] compression). Measured on the
// corridor's solution at 51,467 tets (docs/file-formats.md, "Size"): level 0 (f32, no deflate)
// 6.89 MB written in 0.04 s; level 1 5.48 MB in 0.20 s; levels 2-4 at most 0.8 % smaller and
// 10-30 % slower; level 9 1.7 % smaller and 6.7 times slower. Reading costs the same at every
// level (0.04-0.05 s). Level 1 takes nearly all that deflate can give at the least write time.
inline constexpr int kDefaultDeflateLevel = 1;
// Raw bytes per chunk, at most (unless one row is larger): 1 MiB is HDF5's default chunk
// cache, so a reader taking a dataset piecewise (h5py slices) inflates each chunk once, and it
// is well past deflate's 32 KiB window, so larger chunks would compress no better.
inline constexpr std::size_t kChunkBytes = std::size_t(1) << 20;

// How a real dataset is stored: Float64 keeps every bit; Float32 rounds each value to nearest
// (relative error <= 2^-24 = 6e-8), for fields only viewed or projected (the caller says why).
enum class RealStorage { Float64, Float32 };

// The value a Float32 dataset gives back for `v` (what the file holds, read as double).
inline double float32_rounded(double v) { return double(static_cast<float>(v)); }

struct Writer {
  File file;
  std::string path;                          // for messages
  int deflate_level = kDefaultDeflateLevel;  // of every dataset written; 0: chunks and checksums only

  // Creates (truncates) the file with the HDF5 1.8 object format so that older readers
  // (ParaView builds, h5py) open it, and so that groups may use dense attribute storage.
  // Strings (datasets and attributes) are written as fixed-length UTF-8 (see the .cpp).
  // `display_path` (default: file_path) is the name errors give: the destination, when
  // file_path is the temporary that write_atomically renames into place. `deflate_level`
  // 0 (checksums only) .. 9; Io error if deflate is wanted and this HDF5 library lacks it.
  explicit Writer(const std::string& file_path, const std::string& display_path = {},
                  int deflate_level = kDefaultDeflateLevel);

  [[noreturn]] void fail(const std::string& message) const;

  void create_group(const std::string& name, bool dense_attributes = false);
  // Float32: every value must lie within float's range (a finite double that would become
  // infinite is an Internal error: a bug, not a disk problem).
  void write_reals(const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                   RealStorage storage = RealStorage::Float64);
  void write_int32(const std::string& name, const std::vector<hsize_t>& dims, const std::int32_t* data);
  void write_uint8(const std::string& name, const std::vector<hsize_t>& dims, const std::uint8_t* data);
  // Rank-r dataset written one leading-index slab at a time (frames stored as separate vectors).
  void write_real_slabs(const std::string& name, const std::vector<hsize_t>& dims,
                        const std::vector<std::vector<double>>& slabs);
  void write_strings(const std::string& name, const std::vector<std::string>& values);  // fixed-length UTF-8

  void write_string_attribute(const std::string& object, const std::string& attr, const std::string& value);
  void write_real_attribute(const std::string& object, const std::string& attr, double value);
  void write_integer_attribute(const std::string& object, const std::string& attr, std::int64_t value);

  void close();  // flushes and closes; Io error if that fails
};

}  // namespace vst::mesh::h5
