#include "projection/surfaces.h"

#include <glm/geometric.hpp>

#include "core/error.h"
#include "solver/optics/thermal.h"

namespace vst::projection {

glm::dvec2 frame_uv(const lights::RectangleFrame& f, const glm::dvec3& x) {
  glm::dvec3 q = x - f.origin;
  return {glm::dot(q, f.edge_u) / glm::dot(f.edge_u, f.edge_u), glm::dot(q, f.edge_v) / glm::dot(f.edge_v, f.edge_v)};
}

SurfaceShading::SurfaceShading(const Case& c, const mesh::MeshFile& file, const optics::BandSet& bands) : bands_(bands) {
  const int nb = bands.size();
  const bool grey = bands.mode() == optics::BandSet::Mode::Grey;
  emissions_.resize(c.materials.size());
  plain_emissions_.resize(c.materials.size());
  for (std::size_t m = 0; m < c.materials.size(); ++m) {
    const Material& mat = c.materials[m];
    if (grey || mat.luminance <= 0 || mat.open) continue;
    emissions_[m] = std::make_unique<lights::SurfaceEmission>(mat, bands);
    if (emissions_[m]->textured())
      plain_emissions_[m] = std::make_unique<lights::SurfaceEmission>(mat.luminance, mat.color, nullptr, bands);
  }

  const mesh::TetMesh& mesh = file.mesh;
  patches_.resize(mesh.patches.size());
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    const mesh::Patch& mp = mesh.patches[p];
    PatchShading& s = patches_[p];
    if (mp.material < 0 || static_cast<std::size_t>(mp.material) >= file.material_names.size())
      throw Error(ErrorCategory::InputFile, "mesh patch " + std::to_string(p) + " has no material name");
    const std::string& name = file.material_names[static_cast<std::size_t>(mp.material)];
    s.material = c.material_index(name);
    if (s.material < 0)
      throw Error(ErrorCategory::InputFile,
                  "the mesh names material '" + name + "', which the case lacks: re-run `vst mesh` for this case");
    const Material& mat = c.materials[static_cast<std::size_t>(s.material)];
    s.region = mp.region >= 0 && static_cast<std::size_t>(mp.region) < c.surfaces.size() ? mp.region : -1;
    s.open = mat.open;
    s.reflectance = optics::BandSpectrum(nb);
    s.open_radiance = optics::BandSpectrum(nb);
    s.thermal = optics::BandSpectrum(nb);
    if (s.open) {
      s.open_radiance = bands.from_rgb(mat.open_luminance);
      continue;
    }
    if (grey) {
      s.reflectance = optics::BandSpectrum(nb, 1.0 - mat.emissivity);
      s.thermal = optics::BandSpectrum(nb, optics::grey_surface_radiance(mat.emissivity, mat.temperature));
    } else {
      s.reflectance = bands.from_rgb(mat.reflectance);
      s.emission = emissions_[static_cast<std::size_t>(s.material)].get();
    }
    if (s.emission && s.emission->textured()) {
      if (s.region >= 0) {
        // The region's axis-aligned normal into the fluid (the patch normal points out of it).
        const SurfaceRegion& r = c.surfaces[static_cast<std::size_t>(s.region)];
        glm::dvec3 n(0);
        const int axis = r.normal_axis();
        n[axis] = mp.normal[axis] > 0 ? -1.0 : 1.0;
        s.frame = lights::upright_frame(r.lo, r.hi, n);
        s.has_frame = true;
      } else {
        s.emission = plain_emissions_[static_cast<std::size_t>(s.material)].get();
      }
    }
  }
}

optics::BandSpectrum SurfaceShading::emitted(std::int32_t p, const glm::dvec3& x) const {
  const PatchShading& s = patch(p);
  if (s.emission) return s.emission->radiance(s.has_frame ? frame_uv(s.frame, x) : glm::dvec2(0.5));
  return s.thermal;
}

double SurfaceShading::emitted_luminance(std::int32_t p, const glm::dvec3& x) const {
  return bands_.luminance(emitted(p, x));
}

}  // namespace vst::projection
