// The VST regular-grid field file (docs/file-formats.md, "grid field file"):
//   /x (nx+1), /y (ny+1), /z (nz+1)   f64 node (cell-face) coordinates, m, strictly increasing
//   /times (T)                        f64 frame times, s, strictly increasing
//   /frames (T, nz, ny, nx)           f64 cell values; C order, so i (x) varies fastest
//   /solid (nz, ny, nx), optional     integer mask, 1 = cell inside an obstruction
//   root attribute "quantity"         "soot_density" (kg/m^3) or "extinction_coefficient" (1/m)
// The reader accepts any floating-point width for the real arrays and any integer width for
// the mask (HDF5 converts on read), and fixed or variable-length strings for "quantity", so
// files written by h5py with default settings read as they are.
#include "mesh/io/grid_file.h"

#include "core/atomic_file.h"
#include "mesh/io/hdf5_util.h"

namespace vst::mesh {
namespace {

constexpr const char* kSootDensity = "soot_density";
constexpr const char* kExtinction = "extinction_coefficient";

const char* quantity_name(MediumSettings::Quantity q) {
  return q == MediumSettings::Quantity::SootDensity ? kSootDensity : kExtinction;
}

GridField read_grid(const std::filesystem::path& path) {
  h5::Reader r(path.string());
  GridField f;
  f.source = path.string();
  f.x = r.read_reals("/x", {-1});
  f.y = r.read_reals("/y", {-1});
  f.z = r.read_reals("/z", {-1});
  f.times = r.read_reals("/times", {-1});
  const std::string quantity = r.read_string_attribute("/", "quantity");
  if (quantity == kSootDensity) f.quantity = MediumSettings::Quantity::SootDensity;
  else if (quantity == kExtinction) f.quantity = MediumSettings::Quantity::Extinction;
  else r.fail("attribute 'quantity' is '" + quantity + "'; expected '" + kSootDensity + "' or '" + kExtinction + "'");
  for (const auto* axis : {&f.x, &f.y, &f.z})
    if (axis->size() < 2) r.fail("grid axes /x, /y, /z need at least 2 nodes each");

  std::vector<hsize_t> dims;
  h5::Dataset frames = r.open_dataset("/frames", h5::Kind::Real, 4, dims);
  const std::vector<hsize_t> expected = {hsize_t(f.times.size()), hsize_t(f.nz()), hsize_t(f.ny()), hsize_t(f.nx())};
  if (dims != expected)
    r.fail("dataset '/frames' has shape (" + std::to_string(dims[0]) + ", " + std::to_string(dims[1]) + ", " +
           std::to_string(dims[2]) + ", " + std::to_string(dims[3]) + "), expected (times, nz, ny, nx) = (" +
           std::to_string(expected[0]) + ", " + std::to_string(expected[1]) + ", " + std::to_string(expected[2]) + ", " +
           std::to_string(expected[3]) + ")");
  f.frames.resize(f.times.size());
  for (std::size_t t = 0; t < f.times.size(); ++t) r.read_real_slab(frames, "/frames", dims, t, f.frames[t]);

  if (r.has_link("/solid")) {
    const auto mask = r.read_integers("/solid", {f.nz(), f.ny(), f.nx()});
    f.solid.resize(mask.size());
    for (std::size_t c = 0; c < mask.size(); ++c) {
      if (mask[c] != 0 && mask[c] != 1)
        r.fail("dataset '/solid' must hold 0 or 1, found " + std::to_string(mask[c]) + " at flat index " +
               std::to_string(c));
      f.solid[c] = std::uint8_t(mask[c]);
    }
  }
  f.validate();  // increasing axes, finite non-negative values; names the cell and frame
  return f;
}

}  // namespace

GridField read_grid_file(const std::filesystem::path& path) {
  try {
    return read_grid(path);
  } catch (const std::bad_alloc&) {
    throw Error(ErrorCategory::InputFile, "grid field file is too large to read into memory", {path.string()});
  }
}

void write_grid_file(const std::filesystem::path& path, const GridField& f) {
  f.validate();
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    h5::Writer w(tmp.string(), path.string());
    w.write_reals("/x", {hsize_t(f.x.size())}, f.x.data());
    w.write_reals("/y", {hsize_t(f.y.size())}, f.y.data());
    w.write_reals("/z", {hsize_t(f.z.size())}, f.z.data());
    w.write_reals("/times", {hsize_t(f.times.size())}, f.times.data());
    w.write_string_attribute("/", "quantity", quantity_name(f.quantity));
    w.write_string_attribute("/", "unit", f.quantity == MediumSettings::Quantity::SootDensity ? "kg/m^3" : "1/m");
    w.write_real_slabs("/frames", {hsize_t(f.times.size()), hsize_t(f.nz()), hsize_t(f.ny()), hsize_t(f.nx())}, f.frames);
    if (!f.solid.empty()) w.write_uint8("/solid", {hsize_t(f.nz()), hsize_t(f.ny()), hsize_t(f.nx())}, f.solid.data());
    w.close();
  });
}

}  // namespace vst::mesh
