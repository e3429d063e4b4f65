#include "mesh/io/hdf5_util.h"

#include <algorithm>
#include <filesystem>
#include <mutex>

namespace vst::mesh::h5 {
namespace fs = std::filesystem;

void silence_hdf5_errors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

namespace {

std::string dims_text(const std::vector<hsize_t>& dims) {
  std::string s = "(";
  for (std::size_t i = 0; i < dims.size(); ++i) s += (i ? ", " : "") + std::to_string(dims[i]);
  return s + ")";
}

std::string expected_text(const std::vector<long long>& expected) {
  std::string s = "(";
  for (std::size_t i = 0; i < expected.size(); ++i)
    s += (i ? ", " : "") + (expected[i] >= 0 ? std::to_string(expected[i]) : std::string("any"));
  return s + ")";
}

// Element count of `dims`, refusing absurd sizes: a damaged header may claim 2^60 elements,
// and we would rather say so than die in the allocator.
std::size_t element_count(const std::vector<hsize_t>& dims, std::size_t first, const Reader& r, const std::string& name) {
  constexpr hsize_t limit = hsize_t(1) << 36;  // 64 Gi elements: far beyond any mesh we write
  hsize_t n = 1;
  for (std::size_t i = first; i < dims.size(); ++i) {
    if (dims[i] != 0 && n > limit / dims[i]) r.fail("dataset '" + name + "' is implausibly large " + dims_text(dims));
    n *= dims[i];
  }
  return std::size_t(n);
}

// File access properties: HDF5 >= 1.10 locks files on open and fails where the file system
// has no locks (some NFS / parallel file systems that MPI ranks share); keep locking where it
// works and go on without it where it does not.
PropertyList locking_access_properties() {
  PropertyList fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (fapl) H5Pset_file_locking(fapl.get(), true, /*ignore_when_disabled=*/true);
  return fapl;
}

herr_t collect_attribute_name(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Reader::Reader(const std::string& file_path) : path(file_path) {
  silence_hdf5_errors();
  std::error_code ec;
  if (!fs::exists(file_path, ec)) fail("file does not exist");
  if (fs::is_directory(file_path, ec)) fail("is a folder, not an HDF5 file");
  const htri_t is_hdf5 = H5Fis_hdf5(file_path.c_str());
  if (is_hdf5 <= 0) fail("not an HDF5 file (no HDF5 signature)");
  file = File(H5Fopen(file_path.c_str(), H5F_ACC_RDONLY, locking_access_properties().get()));
  // HDF5 compares the file's size with the end address in its superblock on open, so a cut
  // file fails here rather than during a later read.
  if (!file) fail("cannot open the HDF5 file: it is truncated or damaged");
}

void Reader::fail(const std::string& message) const { throw Error(ErrorCategory::InputFile, message, {path}); }

bool Reader::has_link(const std::string& name) const {
  // H5Lexists fails (rather than answering false) when an intermediate group is missing, so
  // walk the path one component at a time.
  std::size_t pos = 0;
  while (pos < name.size()) {
    std::size_t next = name.find('/', pos + 1);
    if (next == std::string::npos) next = name.size();
    const std::string prefix = name.substr(0, next);
    if (prefix != "/" && !prefix.empty() && H5Lexists(file.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next;
  }
  return true;
}

Dataset Reader::open_dataset(const std::string& name, Kind kind, int rank, std::vector<hsize_t>& dims) const {
  if (!has_link(name)) fail("missing dataset '" + name + "'");
  {
    // H5Oopen + H5Iget_type rather than H5Oget_info, whose signature differs between HDF5 1.10
    // and 1.12.
    Handle<H5Oclose> obj(H5Oopen(file.get(), name.c_str(), H5P_DEFAULT));
    if (!obj) fail("cannot open '" + name + "' (damaged file)");
    if (H5Iget_type(obj.get()) != H5I_DATASET) fail("'" + name + "' is not a dataset");
  }
  Dataset ds(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT));
  if (!ds) fail("cannot open dataset '" + name + "' (damaged file)");
  Datatype type(H5Dget_type(ds.get()));
  const H5T_class_t cls = type ? H5Tget_class(type.get()) : H5T_NO_CLASS;
  if (kind == Kind::Real && cls != H5T_FLOAT) fail("dataset '" + name + "' must hold floating-point numbers");
  if (kind == Kind::Integer && cls != H5T_INTEGER) fail("dataset '" + name + "' must hold integers");
  Dataspace space(H5Dget_space(ds.get()));
  if (!space || H5Sget_simple_extent_type(space.get()) != H5S_SIMPLE)
    fail("dataset '" + name + "' must be a " + std::to_string(rank) + "-D array");
  const int found = H5Sget_simple_extent_ndims(space.get());
  if (found != rank)
    fail("dataset '" + name + "' must be a " + std::to_string(rank) + "-D array, found " + std::to_string(found) + "-D");
  dims.assign(std::size_t(rank), 0);
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return ds;
}

namespace {
template <class T>
std::vector<T> read_whole(const Reader& r, const std::string& name, Kind kind, hid_t mem_type,
                          const std::vector<long long>& expected, std::vector<hsize_t>* dims_out) {
  std::vector<hsize_t> dims;
  Dataset ds = r.open_dataset(name, kind, int(expected.size()), dims);
  for (std::size_t i = 0; i < expected.size(); ++i)
    if (expected[i] >= 0 && dims[i] != hsize_t(expected[i]))
      r.fail("dataset '" + name + "' has shape " + dims_text(dims) + ", expected " + expected_text(expected));
  std::vector<T> values(element_count(dims, 0, r, name));
  if (!values.empty() && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    r.fail("cannot read dataset '" + name + "' (truncated or damaged file)");
  if (dims_out) *dims_out = dims;
  return values;
}
}  // namespace

std::vector<double> Reader::read_reals(const std::string& name, const std::vector<long long>& expected,
                                       std::vector<hsize_t>* dims) const {
  return read_whole<double>(*this, name, Kind::Real, H5T_NATIVE_DOUBLE, expected, dims);
}

std::vector<std::int64_t> Reader::read_integers(const std::string& name, const std::vector<long long>& expected,
                                                std::vector<hsize_t>* dims) const {
  // Any stored integer width converts exactly into int64 (uint64 above 2^63 clamps, and every
  // index is range-checked by the caller anyway).
  return read_whole<std::int64_t>(*this, name, Kind::Integer, H5T_NATIVE_INT64, expected, dims);
}

void Reader::read_real_slab(const Dataset& ds, const std::string& name, const std::vector<hsize_t>& dims, hsize_t index,
                            std::vector<double>& out) const {
  out.assign(element_count(dims, 1, *this, name), 0.0);
  if (out.empty()) return;
  Dataspace file_space(H5Dget_space(ds.get()));
  std::vector<hsize_t> start(dims.size(), 0), count(dims);
  start[0] = index;
  count[0] = 1;
  const hsize_t n = out.size();
  Dataspace mem_space(H5Screate_simple(1, &n, nullptr));
  if (!file_space || !mem_space ||
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
      H5Dread(ds.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, out.data()) < 0)
    fail("cannot read entry " + std::to_string(index) + " of dataset '" + name + "' (truncated or damaged file)");
}

std::vector<std::string> Reader::read_strings(const std::string& name) const {
  if (!has_link(name)) fail("missing dataset '" + name + "'");
  Dataset ds(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT));
  if (!ds) fail("'" + name + "' is not a readable dataset");
  Datatype type(H5Dget_type(ds.get()));
  if (!type || H5Tget_class(type.get()) != H5T_STRING) fail("dataset '" + name + "' must hold strings");
  Dataspace space(H5Dget_space(ds.get()));
  if (!space || H5Sget_simple_extent_ndims(space.get()) != 1) fail("dataset '" + name + "' must be a 1-D array");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  std::vector<std::string> out;
  if (n == 0) return out;
  if (n > (hsize_t(1) << 32)) fail("dataset '" + name + "' is implausibly large");
  if (H5Tis_variable_str(type.get()) > 0) {
    Datatype mem(H5Tcopy(H5T_C_S1));
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    std::vector<char*> raw(n, nullptr);
    if (H5Dread(ds.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0)
      fail("cannot read dataset '" + name + "' (truncated or damaged file)");
    for (char* s : raw) out.emplace_back(s ? s : "");
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, raw.data());
  } else {
    const std::size_t width = H5Tget_size(type.get());
    if (width == 0 || width > (std::size_t(1) << 20)) fail("dataset '" + name + "' has an implausible string width");
    Datatype mem(H5Tcopy(type.get()));
    std::vector<char> raw(n * width, '\0');
    if (H5Dread(ds.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0)
      fail("cannot read dataset '" + name + "' (truncated or damaged file)");
    for (hsize_t i = 0; i < n; ++i) {
      std::string s(raw.data() + i * width, width);
      s.erase(s.find_last_not_of(std::string("\0", 1) + (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD ? " " : "")) + 1);
      out.push_back(std::move(s));
    }
  }
  return out;
}

bool Reader::has_attribute(const std::string& object, const std::string& attr) const {
  return has_link(object) && H5Aexists_by_name(file.get(), object.c_str(), attr.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> Reader::attribute_names(const std::string& object) const {
  if (!has_link(object)) fail("missing group '" + object + "'");
  Handle<H5Oclose> obj(H5Oopen(file.get(), object.c_str(), H5P_DEFAULT));
  if (!obj) fail("cannot open '" + object + "' (damaged file)");
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Aiterate2(obj.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attribute_name, &names) < 0)
    fail("cannot list the attributes of '" + object + "' (damaged file)");
  return names;
}

namespace {
Attribute open_scalar_attribute(const Reader& r, const std::string& object, const std::string& attr, H5T_class_t want,
                                const char* what, Datatype& type) {
  if (!r.has_attribute(object, attr)) r.fail("missing attribute '" + attr + "' of '" + object + "'");
  Attribute a(H5Aopen_by_name(r.file.get(), object.c_str(), attr.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  if (!a) r.fail("cannot open attribute '" + attr + "' of '" + object + "' (damaged file)");
  type = Datatype(H5Aget_type(a.get()));
  if (!type || H5Tget_class(type.get()) != want) r.fail("attribute '" + attr + "' of '" + object + "' must be " + what);
  Dataspace space(H5Aget_space(a.get()));
  if (!space || H5Sget_simple_extent_npoints(space.get()) != 1)
    r.fail("attribute '" + attr + "' of '" + object + "' must be a single value");
  return a;
}
}  // namespace

std::string Reader::read_string_attribute(const std::string& object, const std::string& attr) const {
  Datatype type;
  Attribute a = open_scalar_attribute(*this, object, attr, H5T_STRING, "a string", type);
  const std::string where = "attribute '" + attr + "' of '" + object + "'";
  if (H5Tis_variable_str(type.get()) > 0) {
    Datatype mem(H5Tcopy(H5T_C_S1));
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    char* raw = nullptr;
    if (H5Aread(a.get(), mem.get(), &raw) < 0) fail("cannot read " + where + " (damaged file)");
    std::string s = raw ? raw : "";
    H5free_memory(raw);
    return s;
  }
  const std::size_t width = H5Tget_size(type.get());
  if (width == 0 || width > (std::size_t(1) << 30)) fail(where + " has an implausible size");
  std::string s(width, '\0');
  Datatype mem(H5Tcopy(type.get()));
  if (H5Aread(a.get(), mem.get(), s.data()) < 0) fail("cannot read " + where + " (damaged file)");
  // Fixed-length strings are padded to their width (NUL padding as we write them).
  const std::size_t end = s.find_last_not_of('\0');
  s.resize(end == std::string::npos ? 0 : end + 1);
  return s;
}

double Reader::read_real_attribute(const std::string& object, const std::string& attr) const {
  Datatype type;
  Attribute a = open_scalar_attribute(*this, object, attr, H5T_FLOAT, "a floating-point number", type);
  double v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("cannot read attribute '" + attr + "' of '" + object + "'");
  return v;
}

std::int64_t Reader::read_integer_attribute(const std::string& object, const std::string& attr) const {
  Datatype type;
  Attribute a = open_scalar_attribute(*this, object, attr, H5T_INTEGER, "an integer", type);
  std::int64_t v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0) fail("cannot read attribute '" + attr + "' of '" + object + "'");
  return v;
}

// ---------------------------------------------------------------------------------------------

Writer::Writer(const std::string& file_path, const std::string& display_path)
    : path(display_path.empty() ? file_path : display_path) {
  silence_hdf5_errors();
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
// Dataset creation properties: chunked with a Fletcher-32 checksum per chunk, so that damaged
// raw data (not only damaged metadata, which the 1.8 format checksums anyway) fails the read
// instead of passing as wrong numbers. Chunks span whole trailing dimensions and up to about
// 4 MiB of leading rows (HDF5's limit is 4 GiB per chunk). Empty datasets stay contiguous:
// a fixed dimension of size 0 admits no chunk size.
PropertyList checksummed_layout(const Writer& w, const std::string& name, const std::vector<hsize_t>& dims,
                                std::size_t element_size) {
  PropertyList dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (!dcpl) w.fail("cannot describe dataset '" + name + "'");
  hsize_t row = element_size;
  for (std::size_t i = 1; i < dims.size(); ++i) row *= dims[i];
  bool empty = row == 0;
  for (hsize_t d : dims) empty = empty || d == 0;
  if (empty) return dcpl;
  std::vector<hsize_t> chunk(dims);
  chunk[0] = std::clamp<hsize_t>((hsize_t(4) << 20) / row, 1, dims[0]);
  if (H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data()) < 0 || H5Pset_fletcher32(dcpl.get()) < 0)
    w.fail("cannot set the layout of dataset '" + name + "'");
  return dcpl;
}

void write_dataset(Writer& w, const std::string& name, const std::vector<hsize_t>& dims, hid_t file_type, hid_t mem_type,
                   const void* data) {
  Dataspace space(H5Screate_simple(int(dims.size()), dims.data(), nullptr));
  PropertyList lcpl(H5Pcreate(H5P_LINK_CREATE));
  if (!space || !lcpl || H5Pset_create_intermediate_group(lcpl.get(), 1) < 0)
    w.fail("cannot describe dataset '" + name + "'");
  PropertyList dcpl = checksummed_layout(w, name, dims, H5Tget_size(file_type));
  Dataset ds(H5Dcreate2(w.file.get(), name.c_str(), file_type, space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT));
  if (!ds) w.fail("cannot create dataset '" + name + "'");
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  // An empty vector's data() may be null, which H5Dwrite refuses even for zero elements.
  if (n > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    w.fail("cannot write dataset '" + name + "'");
}
}  // namespace

void Writer::write_reals(const std::string& name, const std::vector<hsize_t>& dims, const double* data) {
  write_dataset(*this, name, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data);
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
  PropertyList dcpl = checksummed_layout(*this, name, dims, sizeof(double));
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
  PropertyList dcpl = checksummed_layout(*this, name, {n}, width);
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
