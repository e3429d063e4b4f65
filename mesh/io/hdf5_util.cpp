#include "mesh/io/hdf5_util.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>

namespace vst::mesh::h5 {
namespace fs = std::filesystem;

void silence_hdf5_errors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

// HDF5 >= 1.10 locks files on open and fails where the file system has no locks (some NFS /
// parallel file systems that MPI ranks share); keep locking where it works and go on without
// it where it does not.
PropertyList locking_access_properties() {
  PropertyList fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (fapl) H5Pset_file_locking(fapl.get(), true, /*ignore_when_disabled=*/true);
  return fapl;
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
  require_filters(ds, name);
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

void Reader::require_filters(const Dataset& ds, const std::string& name) const {
  PropertyList dcpl(H5Dget_create_plist(ds.get()));
  const int n = dcpl ? H5Pget_nfilters(dcpl.get()) : -1;
  if (n < 0) fail("cannot read the storage layout of dataset '" + name + "' (damaged file)");
  for (unsigned i = 0; i < unsigned(n); ++i) {
    unsigned flags = 0, config = 0;
    std::size_t values = 0;
    char filter_name[80] = "";
    const H5Z_filter_t id = H5Pget_filter2(dcpl.get(), i, &flags, &values, nullptr, sizeof filter_name, filter_name, &config);
    if (id < 0) fail("cannot read the filters of dataset '" + name + "' (damaged file)");
    // An optional filter was skipped where the writer lacked it; HDF5 skips it on read too.
    if (flags & H5Z_FLAG_OPTIONAL) continue;
    config = 0;
    if (H5Zfilter_avail(id) <= 0 || H5Zget_filter_info(id, &config) < 0 || !(config & H5Z_FILTER_CONFIG_DECODE_ENABLED))
      fail("dataset '" + name + "' is stored with HDF5 filter " + std::to_string(id) + " (" +
           (filter_name[0] ? filter_name : "unnamed") +
           "), which this HDF5 library cannot decode: rewrite the file without it (h5repack -f NONE)");
  }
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
  require_filters(ds, name);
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

}  // namespace vst::mesh::h5
