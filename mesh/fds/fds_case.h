#pragma once
// An FDS run as a VST case: its geometry becomes the domain and its output the medium.
//
// Geometry ([fds], case.h FdsSettings), applied by resolve_fds_case() right after the case is
// parsed, so that every stage sees the same boxes and regions:
// | FDS                                  | VST                                                       |
// |--------------------------------------|-----------------------------------------------------------|
// | each MESH (TRN node bounds)          | an [[enclosure]] box, material [fds] material             |
// | each OBST (bounds from its grid      | an [[obstruction]] box; material [fds] material, or the   |
// | indices: what FDS used)              | material of a [[fds.rule]] with that OBST id and no face  |
// | zero-thickness OBST (thin wall)      | left out and reported (a tet mesh has no zero-volume wall)|
// | OPEN VENT on the domain boundary     | a [[surface]] region with [fds] open_material (open = true),|
// |                                      | or a built-in black opening "fds_open"                    |
// | [[fds.rule]] with face = "-x" ...    | a [[surface]] region on that face of the OBST, the rule's |
// |                                      | material (e.g. the EXIT sign's emitting face)             |
// Vents with other surfaces (burners, inert patches) stay plain wall.
//
// Medium ([medium] type = "fds"): the quantity at the selected times, one GridField per FDS
// mesh (mesh/fds/medium.h: cell-centred slices preferred), in the case's stored quantity.
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/field/grid_field.h"

namespace vst::mesh::fds {

// Expands c.fds (if c.fds.smv is set) into enclosures, obstructions, surfaces and, when needed,
// the "fds_open" material; appends what it left out to `notes`. vst::Error(CaseFile) at the
// rule for an OBST id the run lacks (the message lists the ids), InputFile for a bad .smv.
void resolve_fds_case(Case& c, std::vector<std::string>* notes = nullptr);

// The medium frames of a [medium] type = "fds" case, one field per FDS mesh, all with the same
// times. vst::Error(InputFile) naming the .smv when an output is missing or damaged.
std::vector<GridField> fds_medium_fields(const Case& c, std::vector<std::string>* notes = nullptr);

}  // namespace vst::mesh::fds
