#include "solver/stage/solve_key.h"

#include <cstdint>
#include <cstdio>

#include "solver/stage/solution_file.h"

namespace vst::solver {

namespace fs = std::filesystem;

namespace {

void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

StageKey solve_key(const Case& c, const mesh::MeshFile& m) {
  StageKey key = stated_keys(c, {"title", "mesh", "camera", "camera_path", "sensor", "output", "projection",
                                 "medium.frames", "medium.frame_step",
                                 // issue 18: what the rules judge, not what is solved (every light is on in the solve)
                                 "route", "area", "rules", "sign", "light.*.emergency"});
  std::vector<fs::path> files;
  for (const Light& l : c.lights)
    if (!l.file.empty()) files.push_back(l.file);
  for (const Material& mat : c.materials)
    if (!mat.texture.empty()) files.push_back(mat.texture);
  // A tabulated size distribution changes the soot optics (core/size_distribution.h).
  if (!c.medium.optics.size_distribution.empty()) files.push_back(c.medium.optics.size_distribution);
  for (const fs::path& f : files) {
    const fs::path rel = f.lexically_relative(c.folder);
    key["file:" + (rel.empty() ? f : rel).generic_string()] = file_hash(f);
  }
  key["mesh_file.fingerprint"] = mesh_fingerprint(m.mesh);
  // The surface table of frame_problem.h reads each patch's material (by name) and region.
  std::uint64_t h = 1469598103934665603ull;
  for (const mesh::Patch& p : m.mesh.patches) {
    const std::string name = p.material >= 0 && std::size_t(p.material) < m.material_names.size()
        ? m.material_names[std::size_t(p.material)]
        : std::string();
    fnv(h, name.c_str(), name.size() + 1);
    fnv(h, &p.region, sizeof p.region);
  }
  key["mesh_file.patches"] = hex(h);
  key["mesh_file.medium_quantity"] =
      m.medium_quantity == MediumSettings::Quantity::SootDensity ? "soot_density" : "extinction";
  return key;
}

std::string medium_hash(const mesh::MeshFile& m, std::size_t frame) {
  if (frame >= m.medium_frames.size()) return "none";
  std::uint64_t h = 1469598103934665603ull;
  const double t = frame < m.medium_times.size() ? m.medium_times[frame] : 0.0;
  fnv(h, &t, sizeof t);
  fnv(h, m.medium_frames[frame].data(), m.medium_frames[frame].size() * sizeof(double));
  return hex(h);
}

}  // namespace vst::solver
