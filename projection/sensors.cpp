#include "projection/sensors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vst::projection {
namespace {

void check(bool ok, const Sensor& s, const char* key, const std::string& what) {
  if (ok) return;
  SourceLocation w = s.where;
  w.key = std::string("sensor.") + key;
  throw Error(ErrorCategory::CaseFile, "sensor '" + s.name + "': " + what, w);
}

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

SensorGrid sensor_points(const Sensor& s) {
  SensorGrid g;
  check(glm::length(s.normal) > 0 && std::isfinite(glm::length(s.normal)), s, "normal", "normal must be non-zero");
  g.normal = glm::normalize(s.normal);
  const glm::dvec3 ext = s.hi - s.lo;
  int zero = 0, flat_axis = -1;
  for (int a = 0; a < 3; ++a) {
    check(ext[a] >= 0, s, "max", "max must not be below min");
    if (ext[a] == 0) {
      ++zero;
      flat_axis = a;
    }
  }
  if (zero == 3) {  // a point
    check(s.resolution[0] == 1 && s.resolution[1] == 1, s, "resolution", "a point sensor has resolution [1, 1]");
    g.points = {s.lo};
    return g;
  }
  check(zero == 1, s, "max", "a grid sensor is a rectangle: exactly one of its extents must be zero");
  check(s.resolution[0] >= 1 && s.resolution[1] >= 1 && s.resolution[0] <= 100000 && s.resolution[1] <= 100000, s,
        "resolution", "resolution must be 1..100000 per side");
  int au = flat_axis == 0 ? 1 : 0, av = flat_axis == 2 ? 1 : 2;
  glm::dvec3 eu(0), ev(0);
  eu[au] = ext[au];
  ev[av] = ext[av];
  g.n_u = s.resolution[0];
  g.n_v = s.resolution[1];
  g.points.reserve(static_cast<std::size_t>(g.n_u) * static_cast<std::size_t>(g.n_v));
  for (int j = 0; j < g.n_v; ++j)
    for (int i = 0; i < g.n_u; ++i) g.points.push_back(s.lo + ((i + 0.5) / g.n_u) * eu + ((j + 0.5) / g.n_v) * ev);
  return g;
}

SensorStats sensor_statistics(const std::vector<double>& values) {
  SensorStats st;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
  for (double v : values) {
    if (!std::isfinite(v)) {
      ++st.points_outside;
      continue;
    }
    ++st.points;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
  }
  if (st.points == 0) {
    st.min = st.mean = st.max = st.uniformity = nan;
    return st;
  }
  st.min = lo;
  st.max = hi;
  st.mean = sum / static_cast<double>(st.points);
  st.uniformity = st.mean > 0 ? st.min / st.mean : nan;
  return st;
}

SensorResult measure_sensor(const Sensor& sensor, const mesh::TetWalker& walker, const direct::DirectLight* engine,
                            const optics::BandSet& bands, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  SensorResult r;
  r.grid = sensor_points(sensor);
  const std::size_t n = r.grid.points.size();
  r.illuminance.assign(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<direct::ScenePoint> inside;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t tet = walker.locate(r.grid.points[i]);
    if (tet < 0) continue;
    inside.push_back({r.grid.points[i], tet, -1});
    index.push_back(i);
  }
  if (engine) {
    std::vector<glm::dvec3> normals(inside.size(), r.grid.normal);
    std::vector<optics::BandSpectrum> E = engine->irradiance(inside, normals, seed);
    for (std::size_t k = 0; k < inside.size(); ++k) r.illuminance[index[k]] = bands.luminance(E[k]);
  } else {
    for (std::size_t i : index) r.illuminance[i] = 0.0;
  }
  r.stats = sensor_statistics(r.illuminance);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string sensor_csv(const Sensor& sensor, const SensorResult& r, const optics::BandSet& bands,
                       const std::string& frame_label) {
  const bool photometric = bands.photometric();
  std::ostringstream o;
  o << "# vst sensor '" << sensor.name << "', " << frame_label << "\n";
  o << "# direct " << (photometric ? "illuminance E in lx (lm/m^2)" : "irradiance E in W/m^2") << " on the plane of normal ("
    << number(r.grid.normal.x) << ", " << number(r.grid.normal.y) << ", " << number(r.grid.normal.z)
    << "); x, y, z in m; nan = point outside the fluid\n";
  o << "# grid " << r.grid.n_u << " x " << r.grid.n_v << " (u fastest)\n";
  o << (photometric ? "x,y,z,E_lux\n" : "x,y,z,E_W_m2\n");
  for (std::size_t i = 0; i < r.grid.points.size(); ++i) {
    const glm::dvec3& p = r.grid.points[i];
    o << number(p.x) << ',' << number(p.y) << ',' << number(p.z) << ',' << number(r.illuminance[i]) << '\n';
  }
  return o.str();
}

SensorCsv parse_sensor_csv(const std::string& text, const std::string& name) {
  SensorCsv out;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line.rfind("x,y,z,E_", 0) != 0)
        throw Error(ErrorCategory::InputFile, "sensor CSV: expected the header x,y,z,E_...", {name, lineno});
      header = true;
      continue;
    }
    double v[4];
    std::size_t pos = 0;
    for (int k = 0; k < 4; ++k) {
      std::size_t comma = k < 3 ? line.find(',', pos) : line.size();
      if (comma == std::string::npos)
        throw Error(ErrorCategory::InputFile, "sensor CSV: expected 4 columns", {name, lineno});
      std::string field = line.substr(pos, comma - pos);
      try {
        std::size_t used = 0;
        v[k] = std::stod(field, &used);
        if (used != field.size()) throw std::invalid_argument(field);
      } catch (const std::exception&) {
        throw Error(ErrorCategory::InputFile, "sensor CSV: not a number: '" + field + "'", {name, lineno});
      }
      pos = comma + 1;
    }
    out.points.emplace_back(v[0], v[1], v[2]);
    out.illuminance.push_back(v[3]);
  }
  if (!header) throw Error(ErrorCategory::InputFile, "sensor CSV: no header line", {name, lineno});
  return out;
}

}  // namespace vst::projection
