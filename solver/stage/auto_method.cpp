// [solver] method = "auto": the collided-light solver a scene gets (auto_method.h).
#include "solver/stage/auto_method.h"

#include <cmath>
#include <cstdio>

#include "solver/direct/medium_optics.h"
#include "solver/optics/bands.h"
#include "solver/stage/solve_stage.h"
#if VST_HAVE_ZONE
#include "solver/zone/zone_solver.h"
#include "solver/zone/zones.h"
#endif

namespace vst::solver {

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
#if VST_HAVE_ZONE
  // The zone solver's own gas zones and matrix size; its extinction classes are at most the bands.
  std::size_t gas = 0;
  (void)zone::gas_zone_of_tet(file.mesh, medium, c.solver.zone_size, &gas);
  const double N = double(file.mesh.patches.size() + gas);
  const double bytes = zone::dense_exchange_bytes(file.mesh.patches.size() + gas, std::size_t(bands.size()));
  const double limit = zone::zone_settings(c.solver).max_memory;
#else
  const double N = 0, bytes = 0, limit = 1;  // unreachable: both methods are built here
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
