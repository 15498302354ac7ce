// The closed loop (controller/monitor/monitor.h) on scenarios/express_pallet.yaml
// with its own failure model and seed: one whole run of the monitor over the
// physics world (bench/physics/physics_world.h), the world built and settled outside
// the timing; its wall time split into physics, planning, rendering, vision
// and reasoning (counters in seconds), and its ratio to the raw work under
// it: as many raw mj_step calls as each action stepped, on the same model
// from the data the action started from, plus a render of every camera from
// the data of each observation (sim::Renderer::render: scene update, draw,
// read-back, row flip and metric depth). total_s is the run's wall time less
// the copying of the data (the Time column includes it). The same run,
// filmed and not (what clips cost). Then the model
// world's runs per second (controller/monitor/model_world.h): the same loop
// with no simulator. Quote the medians of the repetitions.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench/physics/internal/physics_world_impl.h"
#include "bench/physics/physics_world.h"
#include "bench/scenario/yaml.h"
#include "controller/monitor/model_world.h"
#include "controller/monitor/monitor.h"
#include "sim/renderer.h"
#include "tests/fixtures/closed_loop.h"
#include "tests/fixtures/paths.h"

namespace pegaso {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

const fixtures::ClosedLoop& expressPallet() {
  static const auto* loop =
      new fixtures::ClosedLoop(loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml")));
  return *loop;
}

// The physics world, with a copy of the simulator's data before each action
// and at each observation (the copies' time is kept, to take out of the run's).
class Recording : public monitor::World {
 public:
  explicit Recording(physics::PhysicsWorld& w) : w_(w) {}
  void execute(const Action& a) override {
    before_actions.push_back(copy());
    w_.execute(a);
    steps.push_back(w_.reports().back().physics_steps);
  }
  monitor::Observation observe() override {
    at_observations.push_back(copy());
    return w_.observe();
  }
  monitor::Truth truth() const override { return w_.truth(); }

  std::vector<sim::DataPtr> before_actions, at_observations;
  std::vector<int> steps;  // per action
  double copy_seconds = 0;

 private:
  sim::DataPtr copy() {
    const auto t0 = Clock::now();
    const mjModel* m = physics::PhysicsWorldInternals::simWorld(w_).model();
    sim::DataPtr d = sim::makeData(m);
    mj_copyData(d.get(), m, physics::PhysicsWorldInternals::simWorld(w_).data());
    copy_seconds += since(t0);
    return d;
  }
  physics::PhysicsWorld& w_;
};

// Seconds of the raw work under a recorded run: from the data before each
// action, as many mj_step calls as it stepped (the arm holding its last
// command); from the data at each observation, a render of every camera.
std::pair<double, double> rawWork(Recording& rec, physics::PhysicsWorld& w, const ScenarioFile& s) {
  const mjModel* m = physics::PhysicsWorldInternals::simWorld(w).model();
  const auto t0 = Clock::now();
  for (size_t i = 0; i < rec.steps.size(); ++i)
    for (int k = 0; k < rec.steps[i]; ++k) mj_step(m, rec.before_actions[i].get());
  const double step = since(t0);
  sim::Renderer r(m);
  const auto t1 = Clock::now();
  for (const sim::DataPtr& d : rec.at_observations)
    for (const std::string& camera : s.vision.cameras)
      benchmark::DoNotOptimize(r.render(d.get(), camera, s.vision.width, s.vision.height));
  return {step, since(t1)};
}

void BM_ClosedLoopPhysics(benchmark::State& state) {
  const fixtures::ClosedLoop& loop = expressPallet();
  monitor::StageSeconds stages;
  double wall = 0, raw_step = 0, raw_render = 0, steps = 0, frames = 0, tasks = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto world = std::make_unique<physics::PhysicsWorld>(loop.s, loop.s.seed);
    Recording rec(*world);
    state.ResumeTiming();
    const auto t0 = Clock::now();
    const monitor::RunResult r = loop.run(rec);
    wall += since(t0) - rec.copy_seconds;
    state.PauseTiming();
    if (r.stop != monitor::StopReason::kGoal) state.SkipWithError("the goal was not reached");
    monitor::StageSeconds s = world->truth().seconds;
    s.reasoning = r.reasoning_seconds;
    stages += s;
    const physics::PhysicsWorldCounts& c = world->counts();
    const auto [step_s, render_s] = rawWork(rec, *world, loop.s);
    raw_step += step_s;
    raw_render += render_s;
    steps += c.physics_steps;
    frames += c.frames;
    tasks += r.tasks.size();
    world.reset();
    state.ResumeTiming();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["physics_s"] = stages.physics / n;
  state.counters["planning_s"] = stages.planning / n;
  state.counters["render_s"] = stages.render / n;
  state.counters["vision_s"] = stages.vision / n;
  state.counters["reasoning_s"] = stages.reasoning / n;
  state.counters["other_s"] = (wall - stages.sum()) / n;  // the monitor's glue, truth reads
  state.counters["total_s"] = wall / n;
  state.counters["raw_step_s"] = raw_step / n;
  state.counters["raw_render_s"] = raw_render / n;
  state.counters["ratio"] = wall / (raw_step + raw_render);
  state.counters["steps"] = steps / n;
  state.counters["frames"] = frames / n;
  state.counters["tasks"] = tasks / n;
}
BENCHMARK(BM_ClosedLoopPhysics)
    ->Iterations(1)
    ->Repetitions(5)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();  // llvmpipe rasterises on worker threads

// The same run with every task filmed (bench/physics/clips.h) or not
// (argument 1 or 0), nothing copied: what filming costs against the run's
// physics. filming_s is the filming's own time (rendering, encoding),
// clip_kb the size of the run's clips.
void BM_ClosedLoopClips(benchmark::State& state) {
  const fixtures::ClosedLoop& loop = expressPallet();
  const bool filmed = state.range(0) != 0;
  double wall = 0, physics = 0, filming = 0, bytes = 0, frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto world = std::make_unique<physics::PhysicsWorld>(loop.s, loop.s.seed);
    if (filmed) world->recordClips();
    state.ResumeTiming();
    const auto t0 = Clock::now();
    const monitor::RunResult r = loop.run(*world, [&](const monitor::TaskRecord&) {
      if (!filmed) return;
      const physics::TaskClips clips = *world->takeClips();
      for (const physics::CameraClip& c : clips.cameras) {
        bytes += c.webm.size();
        frames += c.frames;
      }
    });
    wall += since(t0);
    state.PauseTiming();
    if (r.stop != monitor::StopReason::kGoal) state.SkipWithError("the goal was not reached");
    physics += world->truth().seconds.physics;
    filming += world->filmingSeconds();
    world.reset();
    state.ResumeTiming();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["total_s"] = wall / n;
  state.counters["physics_s"] = physics / n;
  state.counters["filming_s"] = filming / n;
  state.counters["clip_kb"] = bytes / 1024 / n;
  state.counters["clip_frames"] = frames / n;
}
BENCHMARK(BM_ClosedLoopClips)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Repetitions(5)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// Whole runs of the monitor over the model world, one seed each, by one
// monitor as a Monte Carlo's worker runs them (it remembers its choices and
// diagnoses from run to run).
void BM_ClosedLoopModelWorld(benchmark::State& state) {
  const fixtures::ClosedLoop& loop = expressPallet();
  const monitor::Monitor monitor = loop.monitor();
  uint64_t seed = 0;
  double tasks = 0;
  for (auto _ : state) {
    monitor::ModelWorld world(loop.d, loop.injection, loop.initial, ++seed);
    const monitor::RunResult r = monitor.run(world, loop.initial);
    tasks += r.tasks.size();
    benchmark::DoNotOptimize(r.stop);
  }
  state.counters["runs/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
  state.counters["tasks"] = tasks / state.iterations();
}
BENCHMARK(BM_ClosedLoopModelWorld)->Iterations(2000)->Repetitions(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pegaso

BENCHMARK_MAIN();
