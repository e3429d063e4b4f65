// Cost of one more view (issue 16): the projection's hot loop on a smoky corridor-like box
// (10 m x 2 m x 2.5 m, ~10^4 irregular tets, a lamp in view, grey walls), the deterministic
// direct light (the default) against the stochastic estimator, on one core. Counters:
// rays/s, view tet steps/s and ns per tet step (all work of a ray divided by its primary
// tet steps). Not a ctest: run ./projection_view_benchmark.
#include <benchmark/benchmark.h>

#include <omp.h>

#include "projection/render.h"
#include "solver/direct/direct_light.h"
#include "solver/direct/light_depth.h"
#include "solver/direct/view_direct.h"
#include "solver/lights/point_light.h"
#include "tests/projection/scene_fixture.h"

namespace {

using namespace vst;
using namespace vst::projection;

using Scene = testing::LitBoxScene;

Scene& scene() {
  static std::unique_ptr<Scene> sc = [] {
    testing::BoxSceneOptions o;
    o.cells = {40, 8, 10};
    o.size = {10, 2, 2.5};
    o.extinction = 0.3;
    o.albedo = 0.75;
    o.asymmetry = 0.5;
    o.node_jitter = 0.2;
    testing::BoxScene s = testing::make_box_scene(o);
    Material grey;
    grey.name = "grey";
    grey.reflectance = Rgb(0.5);
    const int m = testing::add_material(s, grey);
    testing::set_wall_material(s, 2, 0.0, m);
    testing::set_wall_material(s, 1, 2.0, m);
    return testing::make_lit_box_scene(std::move(s), glm::dvec3(4.0, 1.0, 2.3), 100.0);
  }();
  return *sc;
}

// range(0): 1 deterministic, 0 stochastic; range(1): samples per pixel. 160 x 90 pixels.
void BM_View(benchmark::State& state) {
  Scene& sc = scene();
  omp_set_num_threads(1);
  const bool deterministic = state.range(0) == 1;
  const int spp = int(state.range(1));
  Camera c = testing::pinhole("cam", {0.3, 1.0, 1.6}, {9.5, 1.0, 1.8}, 60, 160, 90, spp);
  const CameraModel cam(c);
  RenderOptions ro;
  ro.frame_label = "frame 0";
  if (deterministic) ro.fixed_pattern = 0u;
  const std::int32_t start = sc.walker->locate(c.position);
  std::uint64_t rays = 0, steps = 0;
  double seconds = 0;
  for (auto _ : state) {
    const RenderResult r = render(cam, deterministic ? *sc.deterministic : *sc.stochastic, start, ro, nullptr);
    rays += r.rays;
    steps += r.tet_steps;
    seconds += r.seconds;
    benchmark::DoNotOptimize(r.image.pixel(0, 0));
  }
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
  state.counters["steps/s"] = benchmark::Counter(double(steps), benchmark::Counter::kIsRate);
  state.counters["ns/step"] = steps > 0 ? 1e9 * seconds / double(steps) : 0.0;
  state.counters["tets"] = double(sc.s.file.mesh.num_tets());
}
BENCHMARK(BM_View)->ArgNames({"deterministic", "spp"})->Args({1, 1})->Args({1, 4})->Args({0, 4})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
