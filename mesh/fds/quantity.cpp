#include "mesh/fds/quantity.h"

#include <cctype>
#include <cmath>
#include <sstream>

namespace vst::mesh::fds {
namespace {

// Upper case with runs of blanks collapsed, so "Soot  density " matches "SOOT DENSITY".
std::string normalise(const std::string& s) {
  std::istringstream in(s);
  std::string word, out;
  while (in >> word) {
    for (auto& c : word) c = char(std::toupper(static_cast<unsigned char>(c)));
    out += (out.empty() ? "" : " ") + word;
  }
  return out;
}

}  // namespace

const char* to_string(MediumQuantity q) {
  switch (q) {
    case MediumQuantity::SootDensity: return "soot density";
    case MediumQuantity::Extinction: return "extinction coefficient";
    case MediumQuantity::OpticalDensity: return "optical density";
    case MediumQuantity::Visibility: return "visibility";
  }
  return "?";
}

std::optional<MediumQuantity> medium_quantity_from_label(const std::string& label) {
  const std::string l = normalise(label);
  if (l == "SOOT DENSITY") return MediumQuantity::SootDensity;
  if (l == "SOOT EXTINCTION COEFFICIENT" || l == "EXTINCTION COEFFICIENT") return MediumQuantity::Extinction;
  if (l == "SOOT OPTICAL DENSITY" || l == "OPTICAL DENSITY") return MediumQuantity::OpticalDensity;
  if (l == "SOOT VISIBILITY" || l == "VISIBILITY") return MediumQuantity::Visibility;
  return std::nullopt;
}

const char* fds_units(MediumQuantity q) {
  switch (q) {
    case MediumQuantity::SootDensity: return "kg/m3";
    case MediumQuantity::Extinction:
    case MediumQuantity::OpticalDensity: return "1/m";
    case MediumQuantity::Visibility: return "m";
  }
  return "?";
}

bool convert_medium_value(double v, MediumQuantity from, const MediumConversion& c, double& out) {
  double extinction = 0;  // 1/m
  switch (from) {
    case MediumQuantity::SootDensity:
      if (c.target == MediumSettings::Quantity::SootDensity) {
        out = v;
        return true;
      }
      extinction = c.mass_extinction * v;
      break;
    case MediumQuantity::Extinction: extinction = v; break;
    case MediumQuantity::OpticalDensity: extinction = std::log(10.0) * v; break;
    case MediumQuantity::Visibility:
      if (!(v > 0)) return false;
      // FDS caps S at S_max; float32 output may sit a hair below it.
      if (v >= c.max_visibility * (1 - 1e-6))
        extinction = c.cap == VisibilityCap::Clear ? 0.0 : c.visibility_factor / c.max_visibility;
      else extinction = c.visibility_factor / v;
      break;
  }
  out = c.target == MediumSettings::Quantity::Extinction ? extinction : extinction / c.mass_extinction;
  return true;
}

}  // namespace vst::mesh::fds
