#include "solver/zone/zones.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

#include <glm/common.hpp>

#include "core/error.h"

namespace vst::zone {

std::vector<std::int32_t> gas_zone_of_tet(const mesh::TetMesh& m, const direct::MediumOptics& medium, double zone_size,
                                          std::size_t* count) {
  require(zone_size > 0, "gas_zone_of_tet: zone_size must be > 0");
  const std::size_t nt = m.num_tets();
  std::vector<std::int32_t> zone(nt, -1);
  *count = 0;
  if (medium.is_vacuum() || nt == 0) return zone;
  // Cell of each tet with beta > 0, keyed by integer cell coordinates from the mesh's lower
  // corner (a std::map keeps the zone numbering independent of hashing).
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  for (const auto& x : m.points) lo = glm::min(lo, x);
  using Key = std::tuple<std::int64_t, std::int64_t, std::int64_t>;
  std::map<Key, std::int32_t> cell_zone;
  std::vector<Key> key_of_tet(nt);
  std::vector<char> active(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    bool any = false;
    for (int b = 0; b < medium.num_bands(); ++b) any = any || medium.extinction(std::int32_t(t), b) > 0;
    if (!any) continue;
    active[t] = 1;
    const glm::dvec3 c = (m.tet_centroid(t) - lo) / zone_size;
    key_of_tet[t] = {std::int64_t(std::floor(c.x)), std::int64_t(std::floor(c.y)), std::int64_t(std::floor(c.z))};
    cell_zone.emplace(key_of_tet[t], 0);
  }
  std::int32_t next = 0;
  for (auto& [key, id] : cell_zone) id = next++;
  for (std::size_t t = 0; t < nt; ++t)
    if (active[t]) zone[t] = cell_zone[key_of_tet[t]];
  *count = std::size_t(next);
  return zone;
}

GasZones make_gas_zones(const transport::TransportProblem& p, double zone_size) {
  require(zone_size > 0, "make_gas_zones: zone_size must be > 0");
  GasZones z;
  z.bands = p.num_bands;
  const std::size_t nt = p.num_tets(), nb = std::size_t(p.num_bands);
  std::size_t count = 0;
  z.zone_of_tet = gas_zone_of_tet(*p.mesh, *p.medium, zone_size, &count);
  if (count == 0) return z;
  z.tets.resize(count);
  for (std::size_t t = 0; t < nt; ++t)
    if (z.zone_of_tet[t] >= 0) z.tets[std::size_t(z.zone_of_tet[t])].push_back(std::int32_t(t));

  const std::size_t ng = z.tets.size();
  z.V.assign(ng, 0.0);
  z.beta_V.assign(ng * nb, 0.0);
  z.kappa_V.assign(ng * nb, 0.0);
  z.sigma_V.assign(ng * nb, 0.0);
  z.source.assign(ng * nb, 0.0);
  for (std::size_t g = 0; g < ng; ++g)
    for (std::int32_t t : z.tets[g]) {
      const double V = p.mesh->tet_volume(std::size_t(t));
      z.V[g] += V;
      for (std::size_t b = 0; b < nb; ++b) {
        const int bi = int(b);
        z.beta_V[g * nb + b] += p.medium->extinction(t, bi) * V;
        z.kappa_V[g * nb + b] += p.medium->kappa(t, bi) * V;
        z.sigma_V[g * nb + b] += p.medium->sigma_s(t, bi) * V;
        double s = 4.0 * std::numbers::pi * p.medium->emission(t, bi);
        if (p.has_tet_direct()) s += p.tet_direct.source(std::size_t(t), bi);
        z.source[g * nb + b] += s * V;
      }
    }
  return z;
}

PatchFaces patch_faces(const mesh::TetMesh& m) {
  PatchFaces f;
  f.faces.resize(m.patches.size());
  for (std::size_t b = 0; b < m.boundary_faces.size(); ++b) {
    const std::int32_t p = m.boundary_face_patch[b];
    require(p >= 0 && std::size_t(p) < m.patches.size(), "patch_faces: boundary face without a patch");
    f.faces[std::size_t(p)].push_back(std::int32_t(b));
  }
  return f;
}

}  // namespace vst::zone
