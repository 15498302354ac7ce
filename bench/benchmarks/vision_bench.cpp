// Vision: time per observation (both cameras, 640x480, from images to
// percepts) on every shipped scenario's initial scene and on a rearranged
// one with a held payload; the stages apart (colour classes and points, the
// colour filter, detection); and a sweep of RGB and depth noise that prints how precision
// and recall of each percept type degrade, over a fixed set of rearranged
// states of scenarios/express_pallet.yaml.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <string>

#include "bench/physics/arrange_scene.h"
#include "bench/physics/perceive_scene.h"
#include "bench/scenario/yaml.h"
#include "reasoning/text.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "tests/fixtures/random_towers.h"
#include "tests/fixtures/world.h"
#include "vision/cloud.h"
#include "vision/noise.h"
#include "vision/perceiver.h"
#include "vision/score.h"

namespace pegaso {
namespace {

// One scene, rendered once: its views, the truth and the perceiver.
struct Scene {
  std::vector<vision::View> views;
  State truth;
};

struct Rig {
  explicit Rig(const std::string& file)
      : settled(file, 1),
        s(settled.s),
        world(settled.world),
        renderer(world.model()),
        perceiver(physics::visionScene(s, world)) {}
  Scene scene() { return {physics::renderViews(renderer, world, s), world.trueState()}; }
  // Rearranged into a random valid state drawn from `seed`.
  Scene rearranged(uint64_t seed, fixtures::RandomStateOptions o = {}) {
    std::mt19937_64 rng(seed);
    physics::arrangeScene(world, s, fixtures::randomTowers(s, rng, o), seed);
    return scene();
  }
  fixtures::SettledWorld settled;
  const ScenarioFile& s;
  sim::World& world;
  sim::Renderer renderer;
  vision::Perceiver perceiver;
};

// Built once and never destroyed: a Renderer destroyed by the exit handlers
// (after Mesa's own have run) crashes in OSMesaMakeCurrent.
Rig& rig(const std::string& file) {
  static auto* rigs = new std::map<std::string, std::unique_ptr<Rig>>;
  auto& r = (*rigs)[file];
  if (!r) r = std::make_unique<Rig>(file);
  return *r;
}

void observation(benchmark::State& state, const std::string& file, bool held) {
  Rig& r = rig(file);
  fixtures::RandomStateOptions o;
  o.held = 1.0;
  const Scene scene = held ? r.rearranged(11, o) : r.scene();
  int known = 0;
  for (auto _ : state) {
    vision::Perception p = r.perceiver.perceive(scene.views, &scene.truth);
    benchmark::DoNotOptimize(p.percepts.data());
    known = static_cast<int>(p.percepts.size());
  }
  state.counters["percepts"] = known;
  state.counters["pixels"] = static_cast<double>(scene.views.size()) * scene.views[0].bgr.total();
}

void pointsStage(benchmark::State& state) {
  Rig& r = rig("express_pallet.yaml");
  const Scene scene = r.scene();
  for (auto _ : state) {
    vision::Cloud c = vision::buildCloud(scene.views, r.perceiver.classes(), r.perceiver.spec());
    benchmark::DoNotOptimize(c.points.data());
  }
}

// The colour filter's estimate and, under heavy noise, its median: a view of
// express_pallet's initial scene clean (range(0) 0) or with RGB noise of
// 0.1 (range(0) 1).
void denoiseStage(benchmark::State& state) {
  Rig& r = rig("express_pallet.yaml");
  vision::View view = r.scene().views.at(0);
  std::mt19937_64 rng(3);
  if (state.range(0) == 1) vision::addNoise(view, {0.1, 0}, rng);
  for (auto _ : state) {
    cv::Mat m = vision::denoiseColor(view.bgr);
    benchmark::DoNotOptimize(m.data);
  }
}

void detectStage(benchmark::State& state) {
  Rig& r = rig("express_pallet.yaml");
  const Scene scene = r.scene();
  const vision::Cloud c =
      vision::buildCloud(scene.views, r.perceiver.classes(), r.perceiver.spec());
  for (auto _ : state) {
    vision::Detections d =
        vision::detect(c, scene.views, r.perceiver.spec(), r.perceiver.classes());
    benchmark::DoNotOptimize(d.objects.data());
  }
}

// The sweep's states: express_pallet's initial scene and rearrangements.
constexpr int kSweepStates = 24;

const std::vector<Scene>& sweepScenes() {
  static const std::vector<Scene> scenes = [] {
    Rig& r = rig("express_pallet.yaml");
    std::vector<Scene> out{r.scene()};
    for (int i = 1; out.size() < kSweepStates; ++i) {
      try {
        out.push_back(r.rearranged(5000 + i));
      } catch (const std::runtime_error&) {
        // no room or no arm pose for this draw: the next one
      }
    }
    return out;
  }();
  return scenes;
}

void noiseSweep(benchmark::State& state, double rgb_sigma, double depth_sigma) {
  Rig& r = rig("express_pallet.yaml");
  const auto& scenes = sweepScenes();
  const Domain& d = r.world.domain();
  vision::Confusion c;
  for (auto _ : state) {
    c = {};
    std::mt19937_64 rng(77);
    for (const Scene& scene : scenes) {
      std::vector<vision::View> views = scene.views;  // addNoise leaves the scenes' pixels be
      for (auto& v : views) vision::addNoise(v, {rgb_sigma, depth_sigma}, rng);
      const vision::Perception p = r.perceiver.perceive(views, &scene.truth);
      c.add(perceptsOf(d, scene.truth), p.percepts);
    }
  }
  for (int k = 0; k < 4; ++k) {
    const auto kind = static_cast<PerceptKind>(k);
    state.counters[std::string("P_") + vision::kindName(kind)] = c.precision(kind);
    state.counters[std::string("R_") + vision::kindName(kind)] = c.recall(kind);
  }
}

void registerAll() {
  for (const char* file : {"express_pallet.yaml", "large.yaml", "single.yaml"}) {
    benchmark::RegisterBenchmark((std::string("Observation/") + file).c_str(), observation, file,
                                 false)
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(15)
        ->ReportAggregatesOnly(true);
  }
  benchmark::RegisterBenchmark("Observation/express_pallet.yaml/held", observation,
                               "express_pallet.yaml", true)
      ->Unit(benchmark::kMillisecond)
      ->Repetitions(15)
      ->ReportAggregatesOnly(true);
  benchmark::RegisterBenchmark("Stage/points", pointsStage)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Stage/denoise", denoiseStage)
      ->ArgName("noisy")
      ->Arg(0)
      ->Arg(1)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Stage/detect", detectStage)->Unit(benchmark::kMillisecond);
  const std::pair<double, double> grid[] = {{0, 0},     {0.01, 0},   {0.02, 0},     {0.05, 0},
                                            {0.10, 0},  {0, 0.0005}, {0, 0.001},    {0, 0.002},
                                            {0, 0.005}, {0, 0.01},   {0.02, 0.002}, {0.05, 0.005}};
  for (auto [rgb, depth] : grid) {
    const std::string name = "NoiseSweep/rgb:" + fixed(rgb, 3) + "/depth:" + fixed(depth, 4);
    benchmark::RegisterBenchmark(name.c_str(), noiseSweep, rgb, depth)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
}

}  // namespace
}  // namespace pegaso

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pegaso::registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
