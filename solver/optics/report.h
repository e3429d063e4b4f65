#pragma once
// The `vst optics` report: the soot optics VST will use, per band, as a table a user can check
// against a handbook (SFPE Handbook ch. "Smoke characterization"; Mulholland & Croarkin 2000 for
// the FDS K_m = 8700 m^2/kg; Koylu & Faeth 1994 for RDG-FA soot).
//
// Columns: band, representative wavelength (nm), K_ext, K_abs, K_sca (m^2/kg), albedo, g.
// Below the table: the luminance-weighted K_ext next to FDS's 8700 m^2/kg, and for a
// homogeneous medium its extinction coefficient (1/m) and Jin's visibility S = C/K
// (C = 8 light-emitting signs, 3 light-reflecting signs; Jin 1978).
#include <string>

#include "core/case.h"

namespace vst::optics {

std::string optics_report(const MediumSettings& medium, const SolverSettings& solver);

}  // namespace vst::optics
