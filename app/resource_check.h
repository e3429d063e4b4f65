#pragma once
// Refuses, before any stage runs, a case whose mesh, solution or images could not fit in memory:
// with the estimate, the memory there is, and the case key to change. The estimates are LOWER
// bounds (a case refused here would certainly fail later), so nothing that fits is refused.
//
// | item       | lower bound of the count                    | bytes per item (held at once)         |
// |------------|---------------------------------------------|---------------------------------------|
// | tets       | V_domain / max_tet_volume (every tet obeys  | 160: points, tets, neighbours, walker |
// |            | the bound; V_domain <= enclosure volume)    | + 8 per medium frame                  |
// | solution   | tets x bands x (sh_order + 1)^2 x frames    | 8                                     |
// | DOM        | tets x angles x bands (one angular field)   | 8                                     |
// | images     | width x height x (bands + 4) per camera     | 8 (render buffers, one frame)         |
#include <cstdint>
#include <string>

#include "core/case.h"

namespace vst::app {

struct ResourceEstimate {
  double tets = 0;      // lower bound of the tet count
  double bytes = 0;     // lower bound of the peak memory
  std::string largest;  // the item that dominates, and the key that sets it
};

ResourceEstimate estimate_resources(const Case& c);
// Bytes of memory available to this process (MemAvailable, else physical memory).
double available_memory();
// vst::Error(Usage) naming the estimate and the key when bytes exceed `available`.
void check_resources(const Case& c, double available = available_memory());

}  // namespace vst::app
