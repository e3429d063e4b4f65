#pragma once
// Deterministic sampling of the projection: every pixel, sample and sensor point has its own
// seed derived from stable indices (camera, frame, pixel) with vst::mix_seed (core/random.h),
// never from a thread or a global state, so images do not depend on the number of threads
// (DESIGN.md, "Scaling out").
//
// | function            | returns                                   | method / source                         |
// |---------------------|-------------------------------------------|-----------------------------------------|
// | name_hash(name)     | 64-bit key of a camera or sensor name     | FNV-1a                                  |
// | cmj_sample(s, n, p) | sample s of n in [0,1)^2, pattern p       | correlated multi-jittered sampling,     |
// |                     |                                           | Kensler 2013 (Pixar TM 13-01), any n    |
//
// cmj_sample: for n = m*m (or m x ceil(n/m)) the points are stratified in the 2D grid and in
// both 1D projections, so a pixel's box-filtered mean converges faster than independent samples
// (for a pixel crossed by an edge the error falls about as n^-3/4, Mitchell 1996).
#include <cstdint>
#include <string_view>

#include <glm/vec2.hpp>

#include "core/random.h"

namespace vst::projection {

// FNV-1a of a name (camera or sensor), so seeds follow names, not list positions.
std::uint64_t name_hash(std::string_view name);

// Sample s (0 <= s < n) of an n-point correlated multi-jittered pattern; p selects the pattern.
glm::dvec2 cmj_sample(std::uint32_t s, std::uint32_t n, std::uint32_t p);

}  // namespace vst::projection
