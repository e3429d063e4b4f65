#pragma once
// Light sources from the case file ([[light]], and [[surface]] regions with a luminous
// material). Photometric files are read here; paths in vst::Light are already resolved.
//
// | Light::type | source                 | case-file inputs used                                       |
// |-------------|------------------------|-------------------------------------------------------------|
// | point       | PointLight             | position, intensity (cd), color                             |
// | spot        | SpotLight              | position, direction (axis), intensity, cone_angle,          |
// |             |                        | falloff_angle (deg), color                                  |
// | ies         | PhotometricLight       | position, direction (nadir), up (C0), file, multiplier, color |
// | eulumdat    | PhotometricLight       | as ies                                                      |
//
// color is a chromaticity: the band intensity is I_Y * bands.emission(color, 1), so the
// luminous intensity stays exactly what the photometry says. Invalid inputs throw
// vst::Error(CaseFile) at light.where with the offending key; unreadable files throw InputFile.
#include <memory>

#include "core/case.h"
#include "solver/lights/light.h"
#include "solver/lights/surface_emitter.h"

namespace vst::lights {

std::unique_ptr<LightSource> make_light(const Light& light, const optics::BandSet& bands);

// A [[surface]] region of an emitting material as a rectangle light; outward_normal points
// into the domain (the side the emission leaves to).
std::unique_ptr<RectangleEmitter> make_surface_emitter(const SurfaceRegion& region, const Material& material,
                                                       const glm::dvec3& outward_normal, const optics::BandSet& bands);

}  // namespace vst::lights
