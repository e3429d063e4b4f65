#pragma once
// The FDS outputs VST accepts as the smoke medium, how FDS labels them, and how each turns
// into what the mesh stage carries (MediumSettings::Quantity: soot density in kg/m^3 or
// extinction coefficient in 1/m). FDS User's Guide, "Visibility and Obscuration"; data.f90
// (l. 526-538 in 6.10.1) for the names; README "The cases".
//
// | FDS quantity            | labels accepted (case-insensitive)                 | units  | to extinction K        |
// |-------------------------|----------------------------------------------------|--------|------------------------|
// | soot density            | "SOOT DENSITY" (FDS 6.10.1: QUANTITY='DENSITY',    | kg/m3  | K = K_m rho            |
// |                         |  SPEC_ID='SOOT'; older FDS had 'SOOT DENSITY')     |        |                        |
// | extinction coefficient  | "SOOT EXTINCTION COEFFICIENT" (6.10), "EXTINCTION  | 1/m    | K                      |
// |                         |  COEFFICIENT" (older)                              |        |                        |
// | optical density         | "SOOT OPTICAL DENSITY", "OPTICAL DENSITY"          | 1/m    | K = ln(10) D           |
// | visibility              | "SOOT VISIBILITY", "VISIBILITY"                    | m      | K = C / S, C = 3       |
//
// Visibility is written as S = min(S_max, C/K) with S_max = 30 m (FDS's MAXIMUM_VISIBILITY),
// so where S = S_max the extinction is only known to lie in [0, C/S_max] (0..0.1 1/m).
// VisibilityCap says what to take there; the default, Clear, takes K = 0.
#include <optional>
#include <string>

#include "core/case.h"

namespace vst::mesh::fds {

enum class MediumQuantity { SootDensity, Extinction, OpticalDensity, Visibility };
enum class VisibilityCap {
  Clear,  // S at the cap -> K = 0 (underestimates K by at most C/S_max)
  Bound   // S at the cap -> K = C/S_max (the largest K the output allows)
};

const char* to_string(MediumQuantity q);

// The medium quantity an FDS label names, or nothing (e.g. "TEMPERATURE").
std::optional<MediumQuantity> medium_quantity_from_label(const std::string& label);
// The unit FDS writes for q ("kg/m3", "1/m", "m").
const char* fds_units(MediumQuantity q);

struct MediumConversion {
  MediumSettings::Quantity target = MediumSettings::Quantity::SootDensity;
  double mass_extinction = 8700;  // m^2/kg, K_m (FDS default for SOOT)
  double visibility_factor = 3;   // -, C (FDS default VISIBILITY_FACTOR)
  double max_visibility = 30;     // m, S_max (FDS default MAXIMUM_VISIBILITY)
  VisibilityCap cap = VisibilityCap::Clear;
};

// Converts one FDS value of quantity `from` to conv.target. Returns false (value left alone)
// for a visibility <= 0, which has no extinction (FDS writes 0 only where it has no gas).
bool convert_medium_value(double value, MediumQuantity from, const MediumConversion& conv, double& out);

}  // namespace vst::mesh::fds
