#pragma once
// Internal to solver/montecarlo: the path vertex and the per-path MIS state of PathTracer
// (notation in path_tracer.cpp's header comment).
#include <cstdint>

#include <glm/vec3.hpp>

#include "solver/montecarlo/path_tracer.h"

namespace vst::montecarlo {

struct PathTracer::Vertex {
  enum class Kind : std::uint8_t { Medium, Surface, Fluence, Irradiance };
  Kind kind = Kind::Medium;
  glm::dvec3 x{0};
  std::int32_t tet = -1, face = -1, patch = -1;
  glm::dvec3 n{0};  // Surface / Irradiance: unit normal of the measured side (into the fluid)
  glm::dvec3 w{0};  // Medium: the path direction arriving at x
};

struct PathTracer::State {
  int hero = 0;
  int depth = 0;  // scattering / reflection vertices so far
  BandSpectrum beta, ru;
  double rl = 0;
  glm::dvec3 prev_x{0};
};

inline double band_mean(const BandSpectrum& v) {
  double s = 0;
  for (int b = 0; b < v.size(); ++b) s += v[b];
  return s / v.size();
}

}  // namespace vst::montecarlo
