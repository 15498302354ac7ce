// The MuJoCo world of scenarios/express_pallet.yaml: raw mj_step, the
// World's step (gravity compensation and the final mj_forward included),
// building a world, reading the true state, and rendering a frame (scene
// update, render, readPixels, row flip and metric depth) from each camera
// at 640x480 and 320x240. Counters: steps/s, frames/s.
#include <benchmark/benchmark.h>

#include "bench/scenario/yaml.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace pegaso {
namespace {

const ScenarioFile& expressPallet() {
  static const ScenarioFile s = loadScenario(PEGASO_SOURCE_DIR "/scenarios/express_pallet.yaml");
  return s;
}

void BM_MjStep(benchmark::State& state) {
  sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision, expressPallet().seed);
  w.settle();
  const mjModel* m = w.model();
  mjData* d = w.data();
  for (auto _ : state) mj_step(m, d);
  state.counters["steps/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MjStep);

// World::step(n) for n = 1 and 100: the bench's overhead over mj_step.
void BM_WorldStep(benchmark::State& state) {
  sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision, expressPallet().seed);
  w.settle();
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) w.step(n);
  state.counters["steps/s"] =
      benchmark::Counter(state.iterations() * n, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldStep)->Arg(1)->Arg(100);

void BM_BuildWorld(benchmark::State& state) {
  for (auto _ : state) {
    sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision,
                 expressPallet().seed);
    benchmark::DoNotOptimize(w.data());
  }
}
BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMillisecond);

void BM_TrueState(benchmark::State& state) {
  sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision, expressPallet().seed);
  w.settle();
  for (auto _ : state) benchmark::DoNotOptimize(w.trueState());
}
BENCHMARK(BM_TrueState);

// One frame: args width, height, camera (0 top, 1 side).
void BM_Render(benchmark::State& state) {
  sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision, expressPallet().seed);
  w.settle();
  sim::Renderer r(w.model());
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const char* camera = state.range(2) == 0 ? "top" : "side";
  state.SetLabel(camera);
  for (auto _ : state) benchmark::DoNotOptimize(r.render(w, camera, width, height));
  state.counters["frames/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render)
    ->ArgNames({"w", "h", "cam"})
    ->Args({640, 480, 0})
    ->Args({640, 480, 1})
    ->Args({320, 240, 0})
    ->Args({320, 240, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();  // llvmpipe rasterises on worker threads

}  // namespace
}  // namespace pegaso

BENCHMARK_MAIN();
