// The writing half of hdf5_util.h: files, groups, filtered datasets, attributes.
#include <algorithm>
#include <cmath>

#include "mesh/io/hdf5_util.h"

namespace vst::mesh::h5 {

namespace {
bool can_encode(H5Z_filter_t id) {
  unsigned config = 0;
  return H5Zfilter_avail(id) > 0 && H5Zget_filter_info(id, &config) >= 0 && (config & H5Z_FILTER_CONFIG_ENCODE_ENABLED);
}
}  // namespace

Writer::Writer(const std::string& file_path, const std::string& display_path, int level)
    : path(display_path.empty() ? file_path : display_path), deflate_level(level) {
  silence_hdf5_errors();
  require(level >= 0 && level <= 9, "deflate level 0..9 (the case reader checks [output] compression)");
  if (level > 0 && (!can_encode(H5Z_FILTER_SHUFFLE) || !can_encode(H5Z_FILTER_DEFLATE)))
    fail("this HDF5 library was built without the deflate (zlib) or shuffle filter: set [output] compression = 0");
  PropertyList fapl = locking_access_properties();
  // Object header version 2 (HDF5 >= 1.8) is what permits dense attribute storage.
  if (!fapl || H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18) < 0)
    fail("cannot set up the HDF5 file access properties");
  file = File(H5Fcreate(file_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()));
  if (!file) fail("cannot create the HDF5 file");
}

void Writer::fail(const std::string& message) const { throw Error(ErrorCategory::Io, message, {path}); }

void Writer::create_group(const std::string& name, bool dense_attributes) {
  PropertyList gcpl(H5Pcreate(H5P_GROUP_CREATE));
  // Phase change (0, 0) stores every attribute densely (in a B-tree/heap), lifting the 64 KiB
  // limit that compact object-header attributes have (HDF5 User Guide, "Attributes").
  if (dense_attributes && H5Pset_attr_phase_change(gcpl.get(), 0, 0) < 0) fail("cannot set group properties");
  Group g(H5Gcreate2(file.get(), name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!g) fail("cannot create group '" + name + "'");
}

namespace {
// Dataset creation properties (the filter table in the header): chunked, shuffled and deflated
// when w.deflate_level > 0, and a Fletcher-32 checksum per chunk, so that damaged raw data (not
// only damaged metadata, which the 1.8 format checksums anyway) fails the read instead of
// passing as wrong numbers. Chunks span whole trailing dimensions and up to kChunkBytes of
// leading rows. Empty datasets stay contiguous: a fixed dimension of size 0 admits no chunk size.
PropertyList filtered_layout(const Writer& w, const std::string& name, const std::vector<hsize_t>& dims,
                             std::size_t element_size) {
  PropertyList dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (!dcpl) w.fail("cannot describe dataset '" + name + "'");
  hsize_t row = element_size;
  for (std::size_t i = 1; i < dims.size(); ++i) row *= dims[i];
  bool empty = row == 0;
  for (hsize_t d : dims) empty = empty || d == 0;
  if (empty) return dcpl;
  std::vector<hsize_t> chunk(dims);
  chunk[0] = std::clamp<hsize_t>(hsize_t(kChunkBytes) / row, 1, dims[0]);
  if (H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data()) < 0 ||
      (w.deflate_level > 0 &&
       (H5Pset_shuffle(dcpl.get()) < 0 || H5Pset_deflate(dcpl.get(), unsigned(w.deflate_level)) < 0)) ||
      H5Pset_fletcher32(dcpl.get()) < 0)
    w.fail("cannot set the layout of dataset '" + name + "'");
  return dcpl;
}

void write_dataset(Writer& w, const std::string& name, const std::vector<hsize_t>& dims, hid_t file_type, hid_t mem_type,
                   const void* data) {
  Dataspace space(H5Screate_simple(int(dims.size()), dims.data(), nullptr));
  PropertyList lcpl(H5Pcreate(H5P_LINK_CREATE));
  if (!space || !lcpl || H5Pset_create_intermediate_group(lcpl.get(), 1) < 0)
    w.fail("cannot describe dataset '" + name + "'");
  PropertyList dcpl = filtered_layout(w, name, dims, H5Tget_size(file_type));
  Dataset ds(H5Dcreate2(w.file.get(), name.c_str(), file_type, space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT));
  if (!ds) w.fail("cannot create dataset '" + name + "'");
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  // An empty vector's data() may be null, which H5Dwrite refuses even for zero elements.
  if (n > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    w.fail("cannot write dataset '" + name + "'");
}
}  // namespace

void Writer::write_reals(const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                         RealStorage storage) {
  if (storage == RealStorage::Float64) return write_dataset(*this, name, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data);
  // Rounded here, not by HDF5's conversion path, so that float32_rounded() is exactly what the
  // file holds and an out-of-range value is caught rather than clamped or made infinite.
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  std::vector<float> values(n);
  for (hsize_t i = 0; i < n; ++i) {
    values[i] = static_cast<float>(data[i]);
    if (std::isinf(values[i]) && std::isfinite(data[i]))
      throw Error(ErrorCategory::Internal,
                  "dataset '" + name + "': " + std::to_string(data[i]) + " exceeds the float32 range it is stored in",
                  {path});
  }
  write_dataset(*this, name, dims, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, values.data());
}
void Writer::write_int32(const std::string& name, const std::vector<hsize_t>& dims, const std::int32_t* data) {
  write_dataset(*this, name, dims, H5T_STD_I32LE, H5T_NATIVE_INT32, data);
}
void Writer::write_uint8(const std::string& name, const std::vector<hsize_t>& dims, const std::uint8_t* data) {
  write_dataset(*this, name, dims, H5T_STD_U8LE, H5T_NATIVE_UINT8, data);
}

void Writer::write_real_slabs(const std::string& name, const std::vector<hsize_t>& dims,
                              const std::vector<std::vector<double>>& slabs) {
  Dataspace space(H5Screate_simple(int(dims.size()), dims.data(), nullptr));
  PropertyList dcpl = filtered_layout(*this, name, dims, sizeof(double));
  Dataset ds(H5Dcreate2(file.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!space || !ds) fail("cannot create dataset '" + name + "'");
  hsize_t per_slab = 1;
  for (std::size_t i = 1; i < dims.size(); ++i) per_slab *= dims[i];
  require(slabs.size() == dims[0], "slab count matches the leading dimension");
  if (per_slab == 0) return;
  Dataspace mem(H5Screate_simple(1, &per_slab, nullptr));
  std::vector<hsize_t> start(dims.size(), 0), count(dims);
  count[0] = 1;
  for (hsize_t s = 0; s < dims[0]; ++s) {
    require(slabs[s].size() == per_slab, "slab size matches the dataset");
    start[0] = s;
    if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
        H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT, slabs[s].data()) < 0)
      fail("cannot write entry " + std::to_string(s) + " of dataset '" + name + "'");
  }
}

namespace {
// Fixed-length, NUL-padded UTF-8 strings, at least one byte wide (HDF5 refuses size 0).
// Not variable-length: those live in HDF5's global heap, which has no checksum, and a damaged
// global heap crashes the HDF5 1.10 reader (found by overwriting bytes of a written file);
// fixed-length strings sit in checksummed metadata or plain raw data.
Datatype fixed_string_type(std::size_t width) {
  Datatype t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t.get(), width == 0 ? 1 : width);
  H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}
}  // namespace

void Writer::write_strings(const std::string& name, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::vector<char> raw(values.size() * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) values[i].copy(raw.data() + i * width, values[i].size());
  Datatype type = fixed_string_type(width);
  const hsize_t n = values.size();
  Dataspace space(H5Screate_simple(1, &n, nullptr));
  PropertyList dcpl = filtered_layout(*this, name, {n}, width);
  Dataset ds(H5Dcreate2(file.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!ds) fail("cannot create dataset '" + name + "'");
  if (n > 0 && H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0)
    fail("cannot write dataset '" + name + "'");
}

namespace {
void write_attribute(Writer& w, const std::string& object, const std::string& attr, hid_t file_type, hid_t mem_type,
                     const void* data) {
  Handle<H5Oclose> obj(H5Oopen(w.file.get(), object.c_str(), H5P_DEFAULT));
  Dataspace space(H5Screate(H5S_SCALAR));
  if (!obj || !space) w.fail("cannot open '" + object + "' to write attribute '" + attr + "'");
  Attribute a(H5Acreate2(obj.get(), attr.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!a || H5Awrite(a.get(), mem_type, data) < 0) w.fail("cannot write attribute '" + attr + "' of '" + object + "'");
}
}  // namespace

void Writer::write_string_attribute(const std::string& object, const std::string& attr, const std::string& value) {
  Datatype type = fixed_string_type(value.size());
  std::string padded = value;
  if (padded.empty()) padded.push_back('\0');  // the one byte of a width-1 type
  write_attribute(*this, object, attr, type.get(), type.get(), padded.data());
}
void Writer::write_real_attribute(const std::string& object, const std::string& attr, double value) {
  write_attribute(*this, object, attr, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}
void Writer::write_integer_attribute(const std::string& object, const std::string& attr, std::int64_t value) {
  write_attribute(*this, object, attr, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void Writer::close() {
  if (!file.close()) fail("cannot finish writing the HDF5 file (disk full?)");
}

}  // namespace vst::mesh::h5
