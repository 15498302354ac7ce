// The MuJoCo world of scenarios/express_pallet.yaml: raw mj_step, the
// World's step (gravity compensation and the final mj_forward included),
// building a world, settling it, starting a renderer, reading the true state, and rendering a frame
// (scene update, render, readPixels, row flip and metric depth) from each camera at 640x480 and
// 320x240. Counters: steps/s, frames/s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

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

// What a run pays before its first action besides building its world:
// settling it and starting a renderer (an OSMesa context, MuJoCo's
// GPU-side copy of the model).
void BM_Settle(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision,
                 expressPallet().seed);
    state.ResumeTiming();
    w.settle();
  }
}
BENCHMARK(BM_Settle)->Unit(benchmark::kMillisecond);

// Arg: the buffer (0 the model's, 1 the observations' 640 x 480).
void BM_MakeRenderer(benchmark::State& state) {
  sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision, expressPallet().seed);
  sim::RenderOptions options;
  if (state.range(0) == 1) options.width = 640, options.height = 480;
  for (auto _ : state) {
    sim::Renderer r(w.model(), options);
    benchmark::DoNotOptimize(&r);
  }
}
BENCHMARK(BM_MakeRenderer)
    ->ArgName("fit")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// "l1", "p12": a letter and a number.
std::string numbered(char letter, int i) {
  char text[16];
  std::snprintf(text, sizeof text, "%c%d", letter, i);
  return text;
}

// express_pallet's world with n 5 cm boxes in towers on 8 landmarks (dealt
// round: 2 boxes stand alone, 16 two high, 32 four high).
ScenarioFile restingBoxes(int n, bool sleep) {
  ScenarioFile s = expressPallet();
  s.landmarks.clear();
  s.payloads.clear();
  s.initial_towers.clear();
  s.goal_towers.clear();
  for (int l = 0; l < 8; ++l) {
    LandmarkSpec spec;
    spec.name = numbered('l', l + 1);
    spec.at = {l < 4 ? 0.40 : 0.60, -0.24 + 0.16 * (l % 4)};
    s.landmarks.push_back(spec);
    s.initial_towers.push_back({spec.name, {}});
  }
  for (int x = 0; x < n; ++x) {
    PayloadSpec p = expressPallet().payloads[0];
    p.name = numbered('p', x + 1);
    s.payloads.push_back(p);
    s.initial_towers[x % 8].second.push_back(p.name);
  }
  std::erase_if(s.initial_towers, [](const Tower& t) { return t.second.empty(); });
  s.sim.sleep = sleep;
  return s;
}

// A step of the arm swaying in free space at home (its base joint 0.05 rad
// either way, 1 Hz) while n boxes rest in their towers; args: n, sleep.
void BM_StepResting(benchmark::State& state) {
  const ScenarioFile s = restingBoxes(static_cast<int>(state.range(0)), state.range(1) != 0);
  sim::World w(s, s.sim, s.vision, s.seed);
  w.settle();
  const std::array<double, sim::kArmJoints> home = w.armQpos();
  long t = 0;
  auto sway = [&] {
    std::array<double, sim::kArmJoints> q = home;
    q[0] += 0.05 * std::sin(2 * M_PI * w.timestep() * static_cast<double>(t++));
    w.setArmTarget(q);
    w.advance(1);
  };
  for (int i = 0; i < 500; ++i) sway();
  for (auto _ : state) sway();
  state.counters["asleep"] = w.sleeper() ? w.sleeper()->asleepCount() : 0;
  state.counters["steps/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepResting)
    ->ArgNames({"payloads", "sleep"})
    ->ArgsProduct({{2, 4, 8, 16, 32}, {0, 1}});

void BM_TrueState(benchmark::State& state) {
  sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision, expressPallet().seed);
  w.settle();
  for (auto _ : state) benchmark::DoNotOptimize(w.trueState());
}
BENCHMARK(BM_TrueState);

// One frame: args width, height, camera (0 top, 1 side), buffer (0 the
// model's, 1 the frame's size: the observations' renderer).
void BM_Render(benchmark::State& state) {
  sim::World w(expressPallet(), expressPallet().sim, expressPallet().vision, expressPallet().seed);
  w.settle();
  sim::RenderOptions options;
  if (state.range(3) == 1) options.width = state.range(0), options.height = state.range(1);
  sim::Renderer r(w.model(), options);
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const char* camera = state.range(2) == 0 ? "top" : "side";
  state.SetLabel(camera);
  for (auto _ : state) benchmark::DoNotOptimize(r.render(w, camera, width, height));
  state.counters["frames/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render)
    ->ArgNames({"w", "h", "cam", "fit"})
    ->ArgsProduct({{640}, {480}, {0, 1}, {0, 1}})
    ->ArgsProduct({{320}, {240}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();  // llvmpipe rasterises on worker threads

}  // namespace
}  // namespace pegaso

BENCHMARK_MAIN();
