// Acting in physics, per action of a pick-and-place on the express pallet
// (goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0), every action succeeding):
// wall and CPU time of the whole action, its physics steps, its planning
// time, the ratio of the action's CPU time (planning included, and without
// it) to raw mj_step's for the same number of steps from the state the
// action started in (the arm holding still), and its simulated seconds. Then planning alone per
// action, and the simulated seconds of the whole pick-and-place.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "bench/physics/acting.h"
#include "bench/scenario/yaml.h"

namespace pegaso {
namespace {

constexpr const char* kPlan = "goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0)";

ScenarioFile scenario() {
  ScenarioFile s = loadScenario(PEGASO_SOURCE_DIR "/scenarios/express_pallet.yaml");
  ModelSpec m = s.model;
  for (SuccessSpec* p : {&m.goTo, &m.grasp, &m.moveTo}) p->p = 1.0;
  s.injection = m;
  return s;
}

// This thread's CPU time (s): on a shared machine, steadier than wall time.
double cpuNow() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// CPU seconds of n raw mj_step calls from `start` (a copy of a world's data).
double rawSteps(const mjModel* m, const mjData* start, int n) {
  sim::DataPtr d = sim::makeData(m);
  mj_copyData(d.get(), m, start);
  const double t0 = cpuNow();
  for (int i = 0; i < n; ++i) mj_step(m, d.get());
  return cpuNow() - t0;
}

// Action `range(0)` of the plan, from the state the earlier ones reach.
void BM_Action(benchmark::State& state) {
  const ScenarioFile s = scenario();
  const Plan plan = parsePlan(Domain::fromScenario(s), kPlan);
  const size_t index = static_cast<size_t>(state.range(0));
  double wall = 0, cpu = 0, planner = 0, raw = 0, sim = 0, steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::World w(s, s.sim, s.vision, 1);
    w.settle();
    physics::Actor actor(s, w, 1);
    for (size_t i = 0; i < index; ++i) actor.execute(plan[i]);
    sim::DataPtr start = sim::makeData(w.model());
    mj_copyData(start.get(), w.model(), w.data());
    state.ResumeTiming();
    const double c0 = cpuNow();
    const physics::ActionReport r = actor.execute(plan[index]);
    cpu += cpuNow() - c0;
    state.PauseTiming();
    raw += rawSteps(w.model(), start.get(), r.physics_steps);
    wall += r.wall_seconds;
    planner += r.planner_seconds;
    sim += r.sim_seconds;
    steps += r.physics_steps;
    if (r.mismatch()) state.SkipWithError("realisation mismatch");
    state.ResumeTiming();
  }
  const double n = static_cast<double>(state.iterations());
  state.SetLabel(toString(Domain::fromScenario(s), plan[index]));
  state.counters["wall_ms"] = 1e3 * wall / n;
  state.counters["planner_ms"] = 1e3 * planner / n;
  state.counters["physics_steps"] = steps / n;
  state.counters["cpu_ms"] = 1e3 * cpu / n;
  state.counters["raw_mj_step_cpu_ms"] = 1e3 * raw / n;
  state.counters["ratio"] = cpu / raw;
  state.counters["ratio_no_planner"] = (cpu - planner) / raw;
  state.counters["sim_s"] = sim / n;
}
BENCHMARK(BM_Action)->DenseRange(0, 3)->Iterations(8)->Unit(benchmark::kMillisecond);

// findPath alone for action `range(0)`, in the state the earlier ones reach.
void BM_FindPath(benchmark::State& state) {
  const ScenarioFile s = scenario();
  const Plan plan = parsePlan(Domain::fromScenario(s), kPlan);
  const size_t index = static_cast<size_t>(state.range(0));
  sim::World w(s, s.sim, s.vision, 1);
  w.settle();
  physics::Actor actor(s, w, 1);
  for (size_t i = 0; i < index; ++i) actor.execute(plan[i]);
  const State now = w.trueState();
  const planner::PlanningScene scene = planner::planningScene(w);
  int checks = 0, iterations = 0;
  for (auto _ : state) {
    auto path = actor.planner().findPath(plan[index], now, scene);
    if (!path) state.SkipWithError("no path");
    if (path) checks = path->collision_checks, iterations = path->ik_iterations;
    benchmark::DoNotOptimize(path);
  }
  state.SetLabel(toString(w.domain(), plan[index]));
  state.counters["collision_checks"] = checks;
  state.counters["ik_iterations"] = iterations;
}
BENCHMARK(BM_FindPath)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// The whole pick-and-place (goTo, grasp, moveTo; then home): simulated seconds.
void BM_PickAndPlace(benchmark::State& state) {
  const ScenarioFile s = scenario();
  const Plan plan = parsePlan(Domain::fromScenario(s), kPlan);
  double pick_place = 0, total = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::World w(s, s.sim, s.vision, 1);
    w.settle();
    physics::Actor actor(s, w, 1);
    state.ResumeTiming();
    for (size_t i = 0; i < plan.size(); ++i) {
      const double t = actor.execute(plan[i]).sim_seconds;
      total += t;
      if (i < 3) pick_place += t;
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pick_place_sim_s"] = pick_place / n;
  state.counters["with_home_sim_s"] = total / n;
  state.counters["realtime_factor"] =
      benchmark::Counter(total, benchmark::Counter::kIsRate);  // simulated s per wall s
}
BENCHMARK(BM_PickAndPlace)->Iterations(4)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pegaso

BENCHMARK_MAIN();
