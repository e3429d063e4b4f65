#pragma once
// Internal to the .smv reader: one parser per known keyword. Each is called with the cursor
// just past the keyword line (`head` is that line) and consumes exactly its data lines.
#include <string>
#include <vector>

#include "mesh/fds/smv.h"
#include "mesh/fds/smv_lines.h"

namespace vst::mesh::fds::detail {

// Geometry (smv_geometry.cpp). Mesh blocks apply to the last GRID.
void parse_grid(SmvLines& in, const std::string& head, SmvCase& c);
void parse_pdim(SmvLines& in, SmvCase& c);
void parse_trn(SmvLines& in, int axis, SmvCase& c);
void parse_obst(SmvLines& in, SmvCase& c);
void parse_vent(SmvLines& in, SmvCase& c);
void parse_surface(SmvLines& in, SmvCase& c);
// After the whole file: checks every mesh has its TRN axes and turns node indices into
// exact bounds, surface indices into ids.
void finish_geometry(const SmvLines& in, SmvCase& c);

// Output entries (smv_outputs.cpp). File names are resolved against c.directory.
void parse_slice(SmvLines& in, const std::string& head, bool cell_centred, SmvCase& c);
void parse_smoke3d(SmvLines& in, const std::string& head, bool has_mass_extinction, SmvCase& c);
void parse_plot3d(SmvLines& in, const std::string& head, SmvCase& c);
void parse_boundary(SmvLines& in, const std::string& head, bool cell_centred, SmvCase& c);

// The IDs of the &VENT lines of an FDS input file, in input order ("" for a VENT without
// ID). Empty if the file cannot be read or a VENT uses MULT_ID (then the order of the .smv
// ordinals no longer matches the input lines). (fds_input.cpp)
std::vector<std::string> read_vent_ids(const std::string& fds_path);

}  // namespace vst::mesh::fds::detail
