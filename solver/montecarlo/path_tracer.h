#pragma once
// The unbiased Monte Carlo reference: a volumetric path tracer on the same tet mesh, optics,
// lights and wall properties as the deterministic solvers, used as their yardstick.
//
// Settings (PathTracerSettings):
// | field          | unit | default | meaning                                                       |
// |----------------|------|---------|---------------------------------------------------------------|
// | rr_depth       | -    | 4       | scattering/reflection vertices before Russian roulette may end |
// |                |      |         | a path: survival q = clamp(w / rr_threshold, rr_min_survival, |
// |                |      |         | 1), w = max_b of the MIS-weighted throughput after the vertex's|
// |                |      |         | albedo; the weight is divided by q (unbiased)                 |
// | rr_threshold   | -    | 0.1     | roulette only once w < rr_threshold (a weight window's lower  |
// |                |      |         | bound): bright paths are never cut                            |
// | rr_min_survival| -    | 0.5     | floor of q: weights grow at most 1/q per vertex, so no path   |
// |                |      |         | survives rarely with a huge weight (which would make per-pixel|
// |                |      |         | standard errors unreliable at small N)                        |
// | max_depth      | -    | 100000  | safety cap on vertices per path; paths cut there are counted  |
// |                |      |         | (PathStats::capped): a cap that is hit biases the result low  |
// | collided_only  | -    | false   | drop the uncollided light of the light sources (what a solver's|
// |                |      |         | collided field L_c holds, solver/transport/problem.h)          |
// | tolerance      | -    | 1e-9    | shadow-ray tolerance (solver/direct/transmittance.h)          |
//
// Results, per band in the band set's units (photometric cd/m^2, lx; grey W m^-2 sr^-1, W/m^2):
// | estimator         | symbol      | definition                                                   |
// |-------------------|-------------|--------------------------------------------------------------|
// | radiance          | L(x, -d)    | radiance arriving at x from direction d (travelling along -d)|
// | fluence           | G(x)        | ∫_{4pi} L(x, w) dw at a fluid point                           |
// | irradiance        | E(x; n)     | ∫ L(x, w) (n . w)^+ dw at a fluid or wall point, n unit (at a |
// |                   |             | wall: into the fluid)                                        |
// | patch_irradiance  | E_patch     | mean of E over the patch area (uniform area sampling)        |
// | tet_fluence       | G_tet       | mean of G over the tet volume (uniform volume sampling)      |
// Each N-sample estimate returns mean and standard error per band (estimate.h).
//
// Transport (the radiative transfer equation with diffuse walls, openings and sources):
// - Free flights: exact analog sampling through the walked tet segments (free_flight.h).
// - Collisions: emission kappa B (grey gas) is scored at every real collision, then the path
//   scatters with weight sigma_s / beta (absorption as weight; Novák et al. 2018, sec. 4).
// - Walls: emission (arrays/callback, area lights from the light), openings absorb (their
//   ambient L_open is emission), diffuse reflection with cosine-weighted bounces.
// - Next-event estimation at every wall vertex to every light: point-like lights exactly (one
//   shadow ray with the exact piecewise transmittance), area lights by their own sampling,
//   combined with cosine / phase sampling hits by the balance heuristic (Veach 1997; PBRT 4th
//   ed. sec. 14.2.3). At medium vertices the same for area lights; point-like lights are
//   instead integrated over every flight's whole ray (to the wall) by one equiangular distance
//   sample per light (Kulla & Fajardo 2012, weighted by the band-mean phase function as the
//   direct engine does): collision-point NEE to a point light has unbounded variance (a
//   collision at distance r scores 1/r^2 with a density ~ r^2 dr), the ray form only a
//   logarithmic divergence for rays passing the light. Both estimate the same in-scatter term.
//   Phase functions: sampling by inversion (HG, tabulated) and evaluation for NEE
//   (solver/optics/phase.h).
// - Bands: hero-band spectral MIS. Each path picks a hero band uniformly; free flights and
//   phase directions are sampled for the hero, and every band's contribution is divided by
//   the band-mean of the path pdfs the other heroes would have had (one-sample MIS with the
//   balance heuristic over bands: Wilkie et al. 2014 "Hero wavelength spectral sampling";
//   the r_u / r_l pdf ratios of PBRT 4th ed. sec. 14.2). Unbiased for every band, bounded
//   weights (at most nb times a single-band estimate), and all bands share one path.
// - Russian roulette after rr_depth vertices on the MIS-weighted throughput, floored (unbiased).
//
// Determinism: sample i of an estimate uses seed mix_seed(seed, i); samples are merged in
// fixed blocks (estimate.h), so results are bit-identical for any OpenMP thread count.
// A non-finite or negative sample throws vst::Error(Numerical) naming the point or ray.
// Thread safety: every const member may be called from many threads at once.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/field/tet_walker.h"
#include "solver/direct/medium_optics.h"
#include "solver/direct/sampling.h"
#include "solver/direct/scene_lights.h"
#include "solver/direct/transmittance.h"
#include "solver/montecarlo/estimate.h"
#include "solver/montecarlo/surfaces.h"

namespace vst::montecarlo {

struct PathTracerSettings {
  int rr_depth = 4;
  double rr_threshold = 0.1;
  double rr_min_survival = 0.5;
  int max_depth = 100000;
  bool collided_only = false;
  double tolerance = direct::Transmittance::kDefaultTolerance;
};

// Work counters (sums over samples; integers, so identical for any thread count).
struct PathStats {
  std::uint64_t paths = 0;        // samples traced
  std::uint64_t vertices = 0;     // scattering + reflection vertices
  std::uint64_t tet_steps = 0;    // tet segments walked by free flights
  std::uint64_t shadow_rays = 0;  // next-event shadow rays
  std::uint64_t capped = 0;       // paths cut at max_depth (biased if > 0)
  std::uint64_t lost = 0;         // flights whose walk failed (start outside the fluid, broken mesh)
  PathStats& operator+=(const PathStats& o);
};

class PathTracer {
public:
  // walker (its mesh), medium and lights must outlive the tracer; band counts must agree.
  PathTracer(const mesh::TetWalker& walker, const direct::MediumOptics& medium, const direct::SceneLights& lights,
             SurfaceProperties surfaces, PathTracerSettings settings = {});

  int num_bands() const { return bands_; }
  const PathTracerSettings& settings() const { return settings_; }
  const mesh::TetWalker& walker() const { return walker_; }

  // One-sample estimators (seed: any value unique per sample). Add to stats.
  BandSpectrum sample_radiance(const glm::dvec3& origin, const glm::dvec3& dir, std::int32_t start_tet, std::uint64_t seed,
                               PathStats& stats) const;
  BandSpectrum sample_fluence(const direct::ScenePoint& x, std::uint64_t seed, PathStats& stats) const;
  BandSpectrum sample_irradiance(const direct::ScenePoint& x, const glm::dvec3& normal, std::uint64_t seed,
                                 PathStats& stats) const;
  BandSpectrum sample_patch_irradiance(std::int32_t patch, std::uint64_t seed, PathStats& stats) const;
  BandSpectrum sample_tet_fluence(std::int32_t tet, std::uint64_t seed, PathStats& stats) const;

  // N-sample estimates, OpenMP over blocks of samples. A point with tet = -1 and no boundary
  // face is located; a point outside the fluid is vst::Error(Internal) (callers check).
  Estimate radiance(const glm::dvec3& origin, const glm::dvec3& dir, std::int32_t start_tet, int samples, std::uint64_t seed,
                    PathStats* stats = nullptr) const;
  Estimate fluence(const direct::ScenePoint& x, int samples, std::uint64_t seed, PathStats* stats = nullptr) const;
  Estimate irradiance(const direct::ScenePoint& x, const glm::dvec3& normal, int samples, std::uint64_t seed,
                      PathStats* stats = nullptr) const;
  Estimate patch_irradiance(std::int32_t patch, int samples, std::uint64_t seed, PathStats* stats = nullptr) const;
  Estimate tet_fluence(std::int32_t tet, int samples, std::uint64_t seed, PathStats* stats = nullptr) const;
  // Every patch / every tet (OpenMP over items; item i uses seed mix_seed(seed, i)).
  std::vector<Estimate> all_patch_irradiance(int samples, std::uint64_t seed, PathStats* stats = nullptr) const;
  std::vector<Estimate> all_tet_fluence(int samples, std::uint64_t seed, PathStats* stats = nullptr) const;

  struct Vertex;
  struct State;

private:
  void trace(State& st, Vertex v, glm::dvec3 d, Rng& rng, BandSpectrum& L, PathStats& stats) const;
  // skip_points: point-like lights are left to ray_event (medium vertices).
  void next_event(const Vertex& v, const State& st, bool skip_points, Rng& rng, BandSpectrum& L, PathStats& stats) const;
  // In-scatter of point-like lights along the ray from o (walked segments up to t_end).
  void ray_event(const State& st, const glm::dvec3& o, const glm::dvec3& d, const std::vector<direct::PathSegment>& segments,
                 Rng& rng, BandSpectrum& L, PathStats& stats) const;
  // f_b(wi) and pdf_k(wi) of the vertex; false where both vanish.
  bool eval(const Vertex& v, const glm::dvec3& wi, double* f, double* pdf) const;
  glm::dvec3 sample_dir(const Vertex& v, int hero, Rng& rng) const;
  // From a start vertex (fluence / irradiance points): NEE there, then one sampled direction.
  BandSpectrum sample_from(const Vertex& v0, std::uint64_t seed, PathStats& stats) const;
  void add_wall_emission(const State& st, std::int32_t face, const glm::dvec3& x, const glm::dvec3& d,
                         BandSpectrum& L) const;
  direct::ScenePoint located(const direct::ScenePoint& x) const;
  State start_state(Rng& rng) const;

  const mesh::TetWalker& walker_;
  const mesh::TetMesh& mesh_;
  const direct::MediumOptics& medium_;
  const direct::SceneLights& lights_;
  SurfaceProperties surfaces_;
  PathTracerSettings settings_;
  direct::Transmittance transmittance_;
  int bands_ = 0;
  struct AreaFrame {
    glm::dvec3 origin{0}, edge_u{0}, edge_v{0};
  };
  std::vector<int> light_of_patch_;                     // area light index per patch, or -1
  std::vector<AreaFrame> frames_;                       // per light (area lights: the rectangle, from sample_emission)
  std::vector<std::vector<std::int32_t>> patch_faces_;  // boundary faces per patch
  std::vector<std::vector<double>> patch_cdf_;          // their cumulative areas (normalised)
  bool ray_nee_ = false;                                // the medium scatters and there are point-like lights
  std::optional<direct::PhaseAngleTable> phase_table_;  // band-mean phase in Kulla-Fajardo's angle
};

}  // namespace vst::montecarlo
