// Optical depth from each light node to every tet vertex, once per frame (light_depth.h).
#include "solver/direct/light_depth.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "solver/direct/transmittance.h"

namespace vst::direct {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// k x k midpoint cells of an area emitter; each cell's radiance is its mean over 8 x 8
// sub-points, so a textured emitter keeps its flux whatever k is.
using optics::BandSpectrum;

void add_area_nodes(std::size_t li, const lights::RectangleEmitter& e, int k, bool scatter, int bands,
                    std::vector<LightNode>& out) {
  const int sub = 8;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const glm::dvec2 uv((i + 0.5) / k, (j + 0.5) / k);
      BandSpectrum mean(bands);
      for (int b = 0; b < sub; ++b)
        for (int a = 0; a < sub; ++a) {
          const glm::dvec2 q((i + (a + 0.5) / sub) / k, (j + (b + 0.5) / sub) / k);
          mean += e.radiance(q, e.normal());
        }
      LightNode n;
      n.light = li;
      // The node's position on the rectangle, as point + wi * distance from any point in front.
      const lights::LightSample s0 = e.sample_incident(glm::dvec3(0), {0.5, 0.5});
      const glm::dvec3 front = s0.wi * s0.distance + e.normal();  // 1 m in front of the centre
      const lights::LightSample s = e.sample_incident(front, uv);
      const glm::dvec3 q = front + s.wi * s.distance;
      n.position = q + 1e-6 * e.normal();
      n.normal = e.normal();
      n.radiance_area = mean * (e.area() / double(sub * sub * k * k));
      n.for_scatter = scatter;
      n.for_surface = !scatter;
      out.push_back(std::move(n));
    }
}

}  // namespace

LightDepth::LightDepth(const mesh::TetWalker& walker, const MediumOptics& medium, const SceneLights& lights,
                       LightDepthSettings settings)
    : bands_(medium.num_bands()), vertices_(walker.mesh().points.size()) {
  const auto start = std::chrono::steady_clock::now();
  require(settings.scatter_nodes >= 1 && settings.surface_nodes >= 1, "LightDepth: node counts must be >= 1");
  for (std::size_t li = 0; li < lights.size(); ++li) {
    const SceneLight& l = lights[li];
    if (l.kind == SceneLight::Kind::Point) {
      LightNode n;
      n.light = li;
      n.position = l.point->position();
      nodes_.push_back(std::move(n));
    } else if (l.kind == SceneLight::Kind::Area) {
      add_area_nodes(li, *l.area, settings.scatter_nodes, true, bands_, nodes_);
      add_area_nodes(li, *l.area, settings.surface_nodes, false, bands_, nodes_);
    } else {
      throw Error(ErrorCategory::NotImplemented,
                  "deterministic direct light handles point-like and rectangular area lights only: use "
                  "[projection] direct = \"montecarlo\"");
    }
  }
  for (LightNode& n : nodes_) n.tet = walker.locate(n.position);

  const mesh::TetMesh& mesh = walker.mesh();
  const std::size_t nb = std::size_t(bands_);
  g_.assign(nodes_.size() * vertices_ * nb, kInf);
  const long nv = long(vertices_);
  for (std::size_t ni = 0; ni < nodes_.size(); ++ni) {
    const LightNode& node = nodes_[ni];
    if (node.tet < 0) continue;  // outside the fluid: every vertex blocked
#pragma omp parallel for schedule(dynamic, 64)
    for (long v = 0; v < nv; ++v) {
      double* g = &g_[(ni * vertices_ + std::size_t(v)) * nb];
      const glm::dvec3 to = mesh.points[std::size_t(v)] - node.position;
      const double r = glm::length(to);
      if (!(r > 1e-12)) {
        // The vertex is at the node: the limit of tau / r is the node tet's extinction.
        for (std::size_t b = 0; b < nb; ++b) g[b] = medium.extinction(node.tet, int(b));
        continue;
      }
      // From the node to the vertex (not the reverse): the node lies inside the fluid, a
      // vertex often on a wall, where the walk's end at the target is what `reached` accepts.
      double tau[optics::kMaxBands] = {};
      bool thick = false;
      const mesh::WalkResult w = walker.walk(node.position, to / r, r, node.tet, [&](const mesh::RaySegment& s) {
        if (medium.is_vacuum()) return true;
        const double* e = medium.extinction_row(s.tet);
        double least = kInf;
        for (std::size_t b = 0; b < nb; ++b) {
          tau[b] += e[b] * (s.t1 - s.t0);
          least = std::min(least, tau[b]);
        }
        thick = least > Transmittance::kMaxOpticalDepth;
        return !thick;
      });
      const bool reached = thick || w.end == mesh::WalkEnd::MaxDistance ||
          (w.end == mesh::WalkEnd::Boundary && w.t_exit >= r * (1.0 - settings.tolerance));
      if (reached) {
        for (std::size_t b = 0; b < nb; ++b) g[b] = tau[b] / r;
        continue;
      }
      // Blocked. Where the node sends no light towards the vertex (a downlight's upper
      // hemisphere, outside a spot's cone, behind an area emitter) its visibility cannot matter:
      // I T = 0 either way, and I -> 0 continuously towards such directions. Marking it blocked
      // would make every tet along the source's horizon "mixed" (the luminaire's own housing
      // shades exactly that half-space), costing exact walks for nothing; so the vertex counts
      // as seen, with the path-mean extinction of the part walked.
      const glm::dvec3 out = to / r;
      const SceneLight& l = lights[node.light];
      const bool emits =
          l.kind == SceneLight::Kind::Point ? l.point->luminous_intensity(out) > 0 : glm::dot(out, node.normal) > 0;
      if (emits) continue;  // stays +inf: a real shadow
      for (std::size_t b = 0; b < nb; ++b) g[b] = w.t_exit > 1e-12 ? tau[b] / w.t_exit : medium.extinction(node.tet, int(b));
    }
  }
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace vst::direct
