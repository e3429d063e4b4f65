// [solver] method = "auto": the collided-light solver a scene gets (auto_method.h).
#include "solver/stage/auto_method.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/common.hpp>
#include <map>
#include <tuple>

#include "solver/direct/medium_optics.h"
#include "solver/optics/bands.h"
#include "solver/stage/solve_stage.h"
#if VST_HAVE_ZONE
#include "solver/zone/zone_solver.h"
#endif

namespace vst::solver {
namespace {

// The zone solver's gas zones (zones.cpp): zone_size cells, from the mesh's lower corner,
// that hold the centroid of a tet with beta > 0 in some band.
std::size_t gas_zone_count(const mesh::TetMesh& m, const direct::MediumOptics& medium, double zone_size) {
  if (medium.is_vacuum() || m.points.empty()) return 0;
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  for (const auto& x : m.points) lo = glm::min(lo, x);
  std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t>, char> cells;
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    bool any = false;
    for (int b = 0; b < medium.num_bands() && !any; ++b) any = medium.extinction(std::int32_t(t), b) > 0;
    if (!any) continue;
    const glm::dvec3 c = (m.tet_centroid(t) - lo) / zone_size;
    cells.emplace(std::make_tuple(std::int64_t(std::floor(c.x)), std::int64_t(std::floor(c.y)), std::int64_t(std::floor(c.z))), 0);
  }
  return cells.size();
}

}  // namespace

MethodChoice choose_method(const Case& c, const mesh::MeshFile& file) {
  if (c.solver.method != SolverMethod::Auto) return {c.solver.method, ""};
  const bool zone = method_available(SolverMethod::Zone), dom = method_available(SolverMethod::Dom);
  if (!zone && !dom) return {SolverMethod::Auto, "method auto: neither the zone method nor DOM is in this build"};
  if (!zone) return {SolverMethod::Dom, "method auto -> dom: the zone method is not in this build"};
  if (!dom) return {SolverMethod::Zone, "method auto -> zone: DOM is not in this build"};
  const optics::BandSet bands = optics::BandSet::from_settings(c.solver);
  const direct::MediumOptics medium = direct::MediumOptics::from_mesh_file(file, 0, c.medium, bands);
  char text[400];
  for (int b = 0; b < medium.num_bands(); ++b) {
    const double g = medium.phase(b).mean_cosine();
    if (std::abs(g) > 1e-12) {
      std::snprintf(text, sizeof text,
                    "method auto -> dom: anisotropic scattering (g = %.3g in band %s), which the zone method would "
                    "scatter isotropically after the first collision",
                    g, bands[b].name.c_str());
      return {SolverMethod::Dom, text};
    }
  }
  const double N = double(file.mesh.patches.size()) + double(gas_zone_count(file.mesh, medium, c.solver.zone_size));
  const double bytes = 8.0 * N * N * (double(bands.size()) + 4.0);
  double limit = 8e9;
#if VST_HAVE_ZONE
  limit = zone::zone_settings(c.solver).max_memory;
#endif
  if (bytes > limit) {
    std::snprintf(text, sizeof text,
                  "method auto -> dom: %.0f zones (patches and gas zones of solver.zone_size = %g m) would need %.3g GB "
                  "of dense exchange areas, over the zone method's %.3g GB",
                  N, c.solver.zone_size, bytes / 1e9, limit / 1e9);
    return {SolverMethod::Dom, text};
  }
  std::snprintf(text, sizeof text,
                "method auto -> zone: isotropic scattering and %.0f zones (%.3g GB of exchange areas): exact exchange "
                "areas, no angular discretisation",
                N, bytes / 1e9);
  return {SolverMethod::Zone, text};
}

Case with_method(const Case& c, const MethodChoice& choice) {
  Case out = c;
  out.solver.method = choice.method;
  return out;
}

}  // namespace vst::solver
