#include "solver/stage/frame_problem.h"

#include <chrono>
#include <numbers>

#include "core/error.h"
#include "solver/lights/surface_emitter.h"
#include "solver/optics/thermal.h"

namespace vst::solver {

namespace {

// The surface table of frame_problem.h.
void fill_surfaces(const Case& c, const mesh::MeshFile& file, const optics::BandSet& bands, transport::TransportProblem& p) {
  const mesh::TetMesh& mesh = file.mesh;
  const int nb = bands.size();
  const bool grey = bands.mode() == optics::BandSet::Mode::Grey;
  const std::size_t np = mesh.patches.size();
  p.reflectance.assign(np * std::size_t(nb), 0.0);
  p.exitance.assign(np * std::size_t(nb), 0.0);
  p.open.assign(np, 0);
  for (std::size_t i = 0; i < np; ++i) {
    const mesh::Patch& mp = mesh.patches[i];
    if (mp.material < 0 || std::size_t(mp.material) >= file.material_names.size())
      throw Error(ErrorCategory::InputFile, "mesh patch " + std::to_string(i) + " has no material name");
    const std::string& name = file.material_names[std::size_t(mp.material)];
    const int mi = c.material_index(name);
    if (mi < 0)
      throw Error(ErrorCategory::InputFile,
                  "the mesh names material '" + name + "', which the case lacks: re-run `vst mesh` for this case");
    const Material& mat = c.materials[std::size_t(mi)];
    double* rho = p.reflectance.data() + i * std::size_t(nb);
    double* M = p.exitance.data() + i * std::size_t(nb);
    if (mat.open) {
      p.open[i] = 1;
      const optics::BandSpectrum L = bands.from_rgb(mat.open_luminance);
      for (int b = 0; b < nb; ++b) M[b] = std::numbers::pi * L[b];
      continue;
    }
    if (grey) {
      const double eB = optics::grey_surface_radiance(mat.emissivity, mat.temperature);
      for (int b = 0; b < nb; ++b) {
        rho[b] = 1.0 - mat.emissivity;
        M[b] = std::numbers::pi * eB;
      }
      continue;
    }
    const optics::BandSpectrum r = bands.from_rgb(mat.reflectance);
    for (int b = 0; b < nb; ++b) rho[b] = r[b];
    // An emitting [[surface]] region that holds patches is an area light of the direct engine
    // (scene_lights.cpp): its light is direct, not a source of the collided field.
    const bool is_area_light = mp.region >= 0 && std::size_t(mp.region) < c.surfaces.size() &&
        c.surfaces[std::size_t(mp.region)].material == mat.name;
    if (mat.luminance > 0 && !is_area_light) {
      const lights::SurfaceEmission plain(mat.luminance, mat.color, nullptr, bands);
      const optics::BandSpectrum L = plain.radiance(glm::dvec2(0.5));
      for (int b = 0; b < nb; ++b) M[b] = std::numbers::pi * L[b];
    }
  }
}

}  // namespace

FrameProblem::FrameProblem(const Case& c, const mesh::MeshFile& mesh_file, std::size_t frame,
                           const direct::DirectSettings& ds)
    : file(mesh_file),
      bands(optics::BandSet::from_settings(c.solver)),
      walker(mesh_file.mesh),
      medium(direct::MediumOptics::from_mesh_file(mesh_file, frame, c.medium, bands)),
      lights(direct::SceneLights::from_case(c, bands, mesh_file.mesh)) {
  problem.mesh = &file.mesh;
  problem.walker = &walker;
  problem.medium = &medium;
  problem.num_bands = bands.size();
  problem.time = frame < file.medium_times.size() ? file.medium_times[frame] : 0.0;
  fill_surfaces(c, file, bands, problem);
  if (!lights.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    direct = std::make_unique<direct::DirectLight>(walker, medium, lights, ds);
    problem.patch_direct = direct->patch_irradiance();
    if (!medium.is_vacuum()) problem.tet_direct = direct->tet_source();
    seconds_direct = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  problem.validate();
}

}  // namespace vst::solver
