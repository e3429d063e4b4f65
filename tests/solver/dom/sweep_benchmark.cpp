// Sweep throughput of the DOM kernel: cell-direction updates per second on one core
// (one direction at a time, the unit OpenMP distributes), for both schemes, on Kuhn box
// meshes of growing size. Not a ctest: run ./dom_sweep_benchmark.
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include "solver/dom/angular_set.h"
#include "solver/dom/sweep.h"
#include "tests/solver/dom/dom_scenes.h"

namespace {

using namespace vst;

void BM_SweepDirection(benchmark::State& state) {
  dom::testing::GreyBox box;
  const int n = int(state.range(0));
  box.cells = {n, n, n};
  box.node_jitter = 0.2;
  dom::testing::Scene sc(box);
  const dom::SweepGeometry g(sc.domain.mesh);
  const dom::Scheme scheme = state.range(1) == 0 ? dom::Scheme::Step : dom::Scheme::Exponential;
  const auto q = dom::make_angular_set("S8");
  std::vector<dom::SweepOrder> orders;
  for (const auto& s : q.dir) orders.push_back(dom::sweep_order(g, s));
  const std::size_t nt = g.num_tets(), nb = g.num_boundary_faces();
  std::vector<double> src(nt, 1.0), beta(nt, 2.0), bin(nb, 0.5), cell(nt), face(nt), bout(nb);
  std::vector<double> lag(4096, 0.0), lag_out(4096);
  std::size_t updates = 0, m = 0;
  for (auto _ : state) {
    updates += dom::sweep_direction(g, orders[m], scheme, q.dir[m], src.data(), beta.data(), bin.data(), lag.data(),
                                    cell.data(), face.data(), bout.data(), lag_out.data());
    benchmark::DoNotOptimize(cell.data());
    m = (m + 1) % q.size();
  }
  state.counters["cells"] = double(nt);
  state.counters["updates_per_s"] = benchmark::Counter(double(updates), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepDirection)->ArgsProduct({{8, 16, 32}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_SweepOrder(benchmark::State& state) {
  dom::testing::GreyBox box;
  box.cells = {16, 16, 16};
  box.node_jitter = 0.2;
  dom::testing::Scene sc(box);
  const dom::SweepGeometry g(sc.domain.mesh);
  const glm::dvec3 s = glm::normalize(glm::dvec3{0.3, 0.5, 0.81});
  for (auto _ : state) benchmark::DoNotOptimize(dom::sweep_order(g, s));
  state.counters["cells"] = double(g.num_tets());
}
BENCHMARK(BM_SweepOrder)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
