// N-sample estimates of PathTracer (path_tracer.h): samples in fixed blocks, blocks in
// parallel, merged in block order, so every result is the same for any thread count.
#include <mutex>
#include <sstream>

#include <omp.h>

#include "core/error.h"
#include "core/parallel.h"
#include "solver/montecarlo/path_tracer.h"

namespace vst::montecarlo {
namespace {

std::string point_text(const glm::dvec3& x) {
  std::ostringstream s;
  s << "(" << x.x << ", " << x.y << ", " << x.z << ")";
  return s.str();
}

// Runs samples [block * kBlockSamples, ...) of `one(seed_i, stats)` into one accumulator.
template <class One>
SampleStats run_block(int bands, int block, int samples, std::uint64_t seed, const One& one, PathStats& stats,
                      const std::function<std::string()>& where) {
  SampleStats acc(bands);
  const int end = std::min(samples, (block + 1) * kBlockSamples);
  for (int i = block * kBlockSamples; i < end; ++i) {
    const BandSpectrum v = one(mix_seed(seed, std::uint64_t(i)), stats);
    acc.add(v, [&] { return where() + ", sample " + std::to_string(i); });
  }
  return acc;
}

// parallel: OpenMP over blocks (false inside an outer parallel loop over items).
template <class One>
Estimate run(int bands, int samples, std::uint64_t seed, const One& one, PathStats* stats_out,
             const std::function<std::string()>& where, bool parallel) {
  require(samples >= 1, "PathTracer: samples must be >= 1");
  const int blocks = (samples + kBlockSamples - 1) / kBlockSamples;
  std::vector<SampleStats> acc(static_cast<std::size_t>(blocks));
  PathStats stats;
  if (!parallel || blocks == 1) {
    for (int k = 0; k < blocks; ++k) acc[std::size_t(k)] = run_block(bands, k, samples, seed, one, stats, where);
  } else {
    std::mutex m;
    ExceptionCapture capture;  // the first failing block in sample order, whatever the schedule
    PathStats total;
#pragma omp parallel
    {
      PathStats local;
#pragma omp for schedule(dynamic, 1)
      for (int k = 0; k < blocks; ++k)
        capture.run(k, [&] { acc[std::size_t(k)] = run_block(bands, k, samples, seed, one, local, where); });
      std::lock_guard<std::mutex> lock(m);
      total += local;
    }
    capture.rethrow();
    stats = total;
  }
  SampleStats sum(bands);
  for (const SampleStats& a : acc) sum.merge(a);
  if (stats_out) *stats_out += stats;
  return sum.estimate();
}

// Items in parallel, each item's samples serially (same blocks: same bits as run(parallel)).
template <class Item>
std::vector<Estimate> run_items(std::size_t items, const Item& item, PathStats* stats_out) {
  std::vector<Estimate> out(items);
  std::mutex m;
  ExceptionCapture capture;  // the first failing item, whatever the schedule
  PathStats total;
#pragma omp parallel
  {
    PathStats local;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t i = 0; i < std::int64_t(items); ++i)
      capture.run(i, [&] { out[std::size_t(i)] = item(std::size_t(i), local); });
    std::lock_guard<std::mutex> lock(m);
    total += local;
  }
  capture.rethrow();
  if (stats_out) *stats_out += total;
  return out;
}

}  // namespace

Estimate PathTracer::radiance(const glm::dvec3& origin, const glm::dvec3& dir, std::int32_t start_tet, int samples,
                              std::uint64_t seed, PathStats* stats) const {
  auto one = [&](std::uint64_t s, PathStats& st) { return sample_radiance(origin, dir, start_tet, s, st); };
  return run(
      bands_, samples, seed, one, stats,
      [&] { return "Monte Carlo radiance of the ray from " + point_text(origin) + " along " + point_text(dir); }, true);
}

Estimate PathTracer::fluence(const direct::ScenePoint& x, int samples, std::uint64_t seed, PathStats* stats) const {
  const direct::ScenePoint p = located(x);
  auto one = [&](std::uint64_t s, PathStats& st) { return sample_fluence(p, s, st); };
  return run(
      bands_, samples, seed, one, stats, [&] { return "Monte Carlo fluence at " + point_text(x.position); }, true);
}

Estimate PathTracer::irradiance(const direct::ScenePoint& x, const glm::dvec3& normal, int samples, std::uint64_t seed,
                                PathStats* stats) const {
  const direct::ScenePoint p = located(x);
  auto one = [&](std::uint64_t s, PathStats& st) { return sample_irradiance(p, normal, s, st); };
  return run(
      bands_, samples, seed, one, stats, [&] { return "Monte Carlo irradiance at " + point_text(x.position); }, true);
}

Estimate PathTracer::patch_irradiance(std::int32_t patch, int samples, std::uint64_t seed, PathStats* stats) const {
  auto one = [&](std::uint64_t s, PathStats& st) { return sample_patch_irradiance(patch, s, st); };
  return run(
      bands_, samples, seed, one, stats, [&] { return "Monte Carlo irradiance of patch " + std::to_string(patch); }, true);
}

Estimate PathTracer::tet_fluence(std::int32_t tet, int samples, std::uint64_t seed, PathStats* stats) const {
  auto one = [&](std::uint64_t s, PathStats& st) { return sample_tet_fluence(tet, s, st); };
  return run(
      bands_, samples, seed, one, stats, [&] { return "Monte Carlo fluence of tet " + std::to_string(tet); }, true);
}

std::vector<Estimate> PathTracer::all_patch_irradiance(int samples, std::uint64_t seed, PathStats* stats) const {
  return run_items(
      mesh_.patches.size(),
      [&](std::size_t p, PathStats& st) {
        if (patch_faces_[p].empty()) return Estimate{BandSpectrum(bands_), BandSpectrum(bands_), 0, 0, 0};
        auto one = [&](std::uint64_t s, PathStats& ps) { return sample_patch_irradiance(std::int32_t(p), s, ps); };
        PathStats local;
        Estimate e = run(
            bands_, samples, mix_seed(seed, p), one, &local,
            [&] { return "Monte Carlo irradiance of patch " + std::to_string(p); }, false);
        st += local;
        return e;
      },
      stats);
}

std::vector<Estimate> PathTracer::all_tet_fluence(int samples, std::uint64_t seed, PathStats* stats) const {
  return run_items(
      mesh_.num_tets(),
      [&](std::size_t t, PathStats& st) {
        auto one = [&](std::uint64_t s, PathStats& ps) { return sample_tet_fluence(std::int32_t(t), s, ps); };
        PathStats local;
        Estimate e = run(
            bands_, samples, mix_seed(seed, t), one, &local,
            [&] { return "Monte Carlo fluence of tet " + std::to_string(t); }, false);
        st += local;
        return e;
      },
      stats);
}

}  // namespace vst::montecarlo
