#pragma once
// What the projection needs to know about the surface a view ray ends on, per patch.
//
// | property          | photometric band sets                          | grey (thermal) band set          |
// |-------------------|------------------------------------------------|----------------------------------|
// | reflectance rho   | BandSet::from_rgb(material.reflectance)        | 1 - emissivity (opaque grey      |
// |                   |                                                | diffuse wall, Kirchhoff's law)   |
// | emission L_e      | material luminance / colour / texture          | emissivity sigma T^4 / pi        |
// |                   | (lights::SurfaceEmission), cd/m^2              | (thermal.h), W m^-2 sr^-1        |
// | opening           | material.open: radiance = open_luminance       | the same (from_rgb), nothing is  |
// |                   | (from_rgb), nothing reflected                  | reflected                        |
//
// Texture mapping: a patch in a [[surface]] region maps the hit point to (u, v) in the
// region's rectangle through lights::upright_frame(lo, hi, n) with n the normal into the
// fluid (the side the emission leaves to), exactly as the region's RectangleEmitter does. A
// textured material outside any region has no mapping: it emits its mean luminance in the
// material's colour, untextured.
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "core/case.h"
#include "mesh/io/mesh_file.h"
#include "solver/lights/surface_emitter.h"
#include "solver/optics/bands.h"

namespace vst::projection {

struct PatchShading {
  int material = -1;  // index into the case's materials
  int region = -1;    // index into the case's [[surface]] regions, or -1
  bool open = false;
  optics::BandSpectrum reflectance;                   // -, per band
  optics::BandSpectrum open_radiance;                 // band radiance of an opening
  optics::BandSpectrum thermal;                       // grey mode: emissivity B(T); otherwise zero
  const lights::SurfaceEmission* emission = nullptr;  // photometric emission, or null
  bool has_frame = false;
  lights::RectangleFrame frame;  // region frame for texture coordinates
};

class SurfaceShading {
public:
  // Maps the mesh file's material names onto the case's materials (vst::Error InputFile if the
  // mesh names a material the case lacks: the mesh was made from another case) and loads
  // textures once (vst::Error InputFile if unreadable).
  SurfaceShading(const Case& c, const mesh::MeshFile& file, const optics::BandSet& bands);

  const PatchShading& patch(std::int32_t p) const { return patches_[static_cast<std::size_t>(p)]; }
  std::size_t size() const { return patches_.size(); }
  // Emitted band radiance of patch p at point x on it (cd/m^2; grey: W m^-2 sr^-1).
  optics::BandSpectrum emitted(std::int32_t p, const glm::dvec3& x) const;
  // Emitted luminance (Y) there, unattenuated: for classifying sign pixels by pictogram part.
  double emitted_luminance(std::int32_t p, const glm::dvec3& x) const;
  int num_bands() const { return bands_.size(); }

private:
  optics::BandSet bands_;
  std::vector<PatchShading> patches_;
  // Per case material (or null): as stated, and without its texture (for patches outside a region).
  std::vector<std::unique_ptr<lights::SurfaceEmission>> emissions_, plain_emissions_;
};

// Texture coordinates of x in a frame (0..1 inside the rectangle).
glm::dvec2 frame_uv(const lights::RectangleFrame& f, const glm::dvec3& x);

}  // namespace vst::projection
