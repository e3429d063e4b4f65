#pragma once
// Illuminance sensors ([[sensor]]): direct illuminance in lux (W/m^2 in grey mode) at points.
//
// | sensor shape | points                                                                    |
// |--------------|---------------------------------------------------------------------------|
// | point        | lo == hi: one point                                                       |
// | grid         | rectangle lo..hi with one zero extent; resolution n_u x n_v over its two  |
// |              | other axes in ascending axis order (x before y before z); cell-centred:   |
// |              | p_ij = lo + ((i + 1/2)/n_u) e_u + ((j + 1/2)/n_v) e_v                     |
//
// E per point: DirectLight::irradiance on the plane of the sensor normal, luminance-weighted
// (BandSet::luminance: lx). Only direct light counts (as emergency-lighting rules ask, e.g.
// EN 1838 / EN 50172 minimum illuminance on the escape route); a point outside the fluid
// (inside an obstruction) has no value (NaN in the CSV, left out of the statistics).
//
// Statistics over the points with a value: E_min, E_mean, E_max (lx) and the uniformity
// U0 = E_min / E_mean (EN 12464-1 definition; EN 1838 states the ratio as max/min <= 40).
//
// CSV: '#' comment lines (sensor, frame, units, normal), then a header "x,y,z,E_lux" (m, m,
// m, lx; grey mode "E_W_m2"), one line per point, row by row (v outer, u inner).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/case.h"
#include "mesh/field/tet_walker.h"
#include "solver/direct/direct_light.h"
#include "solver/optics/bands.h"

namespace vst::projection {

struct SensorGrid {
  std::vector<glm::dvec3> points;  // m
  int n_u = 1, n_v = 1;            // points = n_u * n_v, row-major with u fastest
  glm::dvec3 normal{0, 0, 1};      // unit
};

// Validates the sensor (vst::Error CaseFile at sensor.where naming the key).
SensorGrid sensor_points(const Sensor& sensor);

struct SensorStats {
  std::size_t points = 0, points_outside = 0;
  double min = 0, mean = 0, max = 0, uniformity = 0;  // lx (uniformity -); NaN without points
};

struct SensorResult {
  SensorGrid grid;
  std::vector<double> illuminance;  // lx per point, NaN outside the fluid
  SensorStats stats;
  double seconds = 0;
};

SensorStats sensor_statistics(const std::vector<double>& values);

// Direct illuminance at every point (parallel over points inside DirectLight). engine may be
// null (no sources): E = 0.
SensorResult measure_sensor(const Sensor& sensor, const mesh::TetWalker& walker, const direct::DirectLight* engine,
                            const optics::BandSet& bands, std::uint64_t seed);

// The CSV text (see above).
std::string sensor_csv(const Sensor& sensor, const SensorResult& r, const optics::BandSet& bands,
                       const std::string& frame_label);
// Parses a sensor CSV back (tests, tools): points and E; vst::Error(InputFile) if malformed.
struct SensorCsv {
  std::vector<glm::dvec3> points;
  std::vector<double> illuminance;
};
SensorCsv parse_sensor_csv(const std::string& text, const std::string& name_for_messages);

}  // namespace vst::projection
