#pragma once
// The VST regular-grid field file (HDF5, docs/file-formats.md): /x, /y, /z node coordinates
// (f64, strictly increasing), /times (f64), attribute "quantity" = "soot_density" (kg/m^3) or
// "extinction_coefficient" (1/m), /frames (T × nz × ny × nx f64, i fastest in memory),
// optional /solid (nz × ny × nx u8).
#include <filesystem>

#include "mesh/field/grid_field.h"

namespace vst::mesh {

GridField read_grid_file(const std::filesystem::path& path);                  // validates; vst::Error on failure
void write_grid_file(const std::filesystem::path& path, const GridField& f);  // atomic

}  // namespace vst::mesh
