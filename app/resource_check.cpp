#include "app/resource_check.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace vst::app {

namespace {

std::string gib(double bytes) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f GiB", bytes / (1024.0 * 1024 * 1024));
  return b;
}

}  // namespace

ResourceEstimate estimate_resources(const Case& c) {
  ResourceEstimate e;
  double volume = 0;
  for (const Box& b : c.enclosures) volume += std::abs((b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z));
  for (const Box& b : c.obstructions) volume -= std::abs((b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z));
  volume = std::max(volume, 0.0);  // overlapping obstructions: the bound stays a lower one
  e.tets = volume / c.mesh.max_tet_volume;
  const double frames = std::max<double>(1, c.medium.frames.size());
  const double bands = c.solver.bands == BandMode::Rgb ? 3 : c.solver.bands == BandMode::Grey ? 1 : c.solver.spectral_bands;
  const double mesh_bytes = e.tets * (160 + 8 * frames);
  double best = mesh_bytes;
  e.largest = "the tet mesh (mesh.max_tet_volume)";
  double solution_bytes = 0;
  if (c.solver.method != SolverMethod::None) {
    // "auto" may choose DOM (the larger of the two): estimated as DOM.
    const bool dom = c.solver.method == SolverMethod::Dom || c.solver.method == SolverMethod::Auto;
    const double K = dom ? double((c.solver.sh_order + 1) * (c.solver.sh_order + 1)) : 1.0;
    solution_bytes = e.tets * bands * K * 8 * frames;
    if (solution_bytes > best)
      best = solution_bytes, e.largest = "the stored solution (mesh.max_tet_volume, solver.sh_order)";
    if (dom) {
      const double dom = e.tets * c.solver.quadrature.nominal_directions() * bands * 8;
      solution_bytes += dom;
      if (dom > best) best = dom, e.largest = "the DOM angular field (solver.quadrature, mesh.max_tet_volume)";
    }
  }
  double image_bytes = 0;
  for (const Camera& cam : c.cameras) {
    const double b = double(cam.resolution[0]) * double(cam.resolution[1]) * (bands + 4) * 8;
    image_bytes = std::max(image_bytes, b);
    if (b > best) best = b, e.largest = "the image of camera '" + cam.name + "' (camera.resolution)";
  }
  e.bytes = mesh_bytes + solution_bytes + image_bytes;
  return e;
}

double available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (in >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024;
    in.ignore(256, '\n');
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : 1e300;
}

void check_resources(const Case& c, double available) {
  const ResourceEstimate e = estimate_resources(c);
  if (e.bytes <= available) return;
  std::ostringstream s;
  s << "this case needs at least " << gib(e.bytes) << " of memory (at least " << std::llround(e.tets) << " tets) but "
    << gib(available) << " is available; the largest part is " << e.largest << ": coarsen that setting";
  throw Error(ErrorCategory::Usage, s.str(), {c.file.string()});
}

}  // namespace vst::app
