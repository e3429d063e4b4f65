// The bare tet walk (issue 16 target: >= 3e7 tet steps/s per core): rays from fixed interior
// points in fixed directions through an irregular Kuhn-split box (~10^5 tets, jittered
// nodes), walked to the wall with the allocation-free visitor form; the visitor only sums the
// segment lengths (so nothing is optimised away). Counters: steps/s and ns per step on one
// core. Not a ctest: run ./mesh_walk_benchmark.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "mesh/field/tet_walker.h"
#include "tests/mesh/field/structured_mesh.h"

namespace {

using namespace vst::mesh;

struct WalkScene {
  testing::StructuredDomain d;
  TetMesh ordered;  // the same mesh after order_for_locality
  std::unique_ptr<TetWalker> walker, ordered_walker;
  std::vector<glm::dvec3> origins, dirs;
  std::vector<std::int32_t> starts, ordered_starts;
};

WalkScene& scene() {
  static std::unique_ptr<WalkScene> sc = [] {
    auto s = std::make_unique<WalkScene>();
    testing::StructuredDomainOptions o;
    o.cells = {48, 16, 20};
    o.size = {10, 2, 2.5};
    o.node_jitter = 0.25;
    o.width_variation = 0.3;
    s->d = testing::make_structured_domain(o);
    s->walker = std::make_unique<TetWalker>(s->d.mesh);
    s->ordered = s->d.mesh;
    order_for_locality(s->ordered);
    s->ordered_walker = std::make_unique<TetWalker>(s->ordered);
    // A fixed low-discrepancy set of rays (golden-ratio sequences), no random numbers.
    const double phi1 = 0.6180339887498949, phi2 = 0.7548776662466927, phi3 = 0.5698402909980532;
    for (int i = 0; i < 4096; ++i) {
      const double a = std::fmod(0.5 + i * phi1, 1.0), b = std::fmod(0.5 + i * phi2, 1.0), c = std::fmod(0.5 + i * phi3, 1.0);
      const glm::dvec3 p(0.2 + 9.6 * a, 0.1 + 1.8 * b, 0.1 + 2.3 * c);
      const double z = 1 - 2 * std::fmod(0.25 + i * phi2, 1.0), ph = 2 * std::numbers::pi * std::fmod(0.1 + i * phi3, 1.0);
      const double rr = std::sqrt(std::max(0.0, 1 - z * z));
      s->origins.push_back(p);
      s->dirs.push_back({rr * std::cos(ph), rr * std::sin(ph), z});
      s->starts.push_back(s->walker->locate(p));
      s->ordered_starts.push_back(s->ordered_walker->locate(p));
    }
    return s;
  }();
  return *sc;
}

// range(0): 0 the mesh in the generator's order, 1 after order_for_locality.
void BM_Walk(benchmark::State& state) {
  WalkScene& sc = scene();
  const bool ordered = state.range(0) == 1;
  const TetWalker& walker = ordered ? *sc.ordered_walker : *sc.walker;
  const std::vector<std::int32_t>& starts = ordered ? sc.ordered_starts : sc.starts;
  std::uint64_t steps = 0;
  double length = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < sc.origins.size(); ++i) {
      auto visit = [&](const RaySegment& s) {
        length += s.t1 - s.t0;
        ++steps;
        return true;
      };
      walker.walk(sc.origins[i], sc.dirs[i], std::numeric_limits<double>::infinity(), starts[i], visit);
    }
    benchmark::DoNotOptimize(length);
  }
  state.counters["steps/s"] = benchmark::Counter(double(steps), benchmark::Counter::kIsRate);
  state.counters["ns/step"] = benchmark::Counter(double(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["tets"] = double(sc.d.mesh.num_tets());
}
BENCHMARK(BM_Walk)->ArgName("ordered")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
