#pragma once
// What a photometric file (IES LM-63 or EULUMDAT) says about a luminaire, ready to place.
//
// | field       | unit | meaning                                                               |
// |-------------|------|-----------------------------------------------------------------------|
// | web         | cd   | intensity table in the luminaire frame, all file scale factors applied |
// |             |      | (IES: candela multiplier x ballast factor [x ballast-lamp photometric   |
// |             |      | factor, LM-63-1995]; EULUMDAT: cd/klm x lamp flux / 1000 x conversion  |
// |             |      | factor)                                                                |
// | rated_flux  | lm   | the file's own statement of the luminaire flux: IES lamps x lumens per  |
// |             |      | lamp x the same factors; EULUMDAT lamp flux x LORL. < 0: absolute      |
// |             |      | photometry (IES lumens = -1), no statement                              |
// | tilt        | -    | IES TILT=INCLUDE / file: multiplier against the luminaire's tilt angle  |
// |             |      | from straight down (deg), linear between entries, end values outside    |
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solver/lights/photometric_web.h"

namespace vst::lights {

struct TiltTable {
  int lamp_geometry = 1;        // LM-63: 1 vertical base-up/down, 2 and 3 horizontal lamp
  std::vector<double> angles;   // deg, ascending
  std::vector<double> factors;  // -
  double factor(double tilt_deg) const;
};

struct PhotometricData {
  PhotometricWeb web;
  double rated_flux = -1;  // lm
  std::optional<TiltTable> tilt;
  std::string format;  // e.g. "IESNA:LM-63-2002", "EULUMDAT"
  std::filesystem::path file;
};

}  // namespace vst::lights
