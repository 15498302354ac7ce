// chooseTask on the 8-payload scenario (scenarios/large.yaml): every
// executable instance of every task with its expected progress and EP, in the
// initial state and in each state of the run that takes the top instance with
// every action succeeding; and Do(δ, s) alone for the whole library. The
// figure to keep under 50 ms: the median of BM_ChooseTaskLarge/initial.
#include <benchmark/benchmark.h>

#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "controller/golog/task_choice.h"

namespace pegaso {
namespace {

struct Large {
  ScenarioFile sc = loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/large.yaml");
  Domain d = Domain::fromScenario(sc);
  golog::Library lib = golog::loadLibrary(sc.tasks_path, d);
  golog::Goal goal = golog::Goal::fromScenario(d, sc);
  FailureModel model = FailureModel::fromSpec(d, sc.model);
  golog::TaskChoiceSettings settings = golog::TaskChoiceSettings::fromSpec(sc.controller);
  std::vector<State> run;  // the states met before each task, up to the goal

  Large() {
    State s = State::initial(d, sc);
    for (int t = 0; t < sc.controller.max_tasks; ++t) {
      golog::TaskChoice c = chooseTask(lib, goal, model, Belief::known(s), settings);
      if (c.goal_reached || !c.chosen()) break;
      run.push_back(s);
      s = c.chosen()->ideal;
    }
  }
};

const Large& large() {
  static const Large l;
  return l;
}

void BM_ChooseTaskLargeInitial(benchmark::State& state) {
  const Large& l = large();
  Belief b = Belief::known(l.run.front());
  size_t instances = 0;
  for (auto _ : state) {
    golog::TaskChoice c = chooseTask(l.lib, l.goal, l.model, b, l.settings);
    instances = c.instances.size();
    benchmark::DoNotOptimize(c);
  }
  state.counters["instances"] = static_cast<double>(instances);
}
BENCHMARK(BM_ChooseTaskLargeInitial)
    ->Name("BM_ChooseTaskLarge/initial")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(11)
    ->ReportAggregatesOnly(true);

// The mean over the states of the run: one chooseTask per iteration.
void BM_ChooseTaskLargeRun(benchmark::State& state) {
  const Large& l = large();
  size_t i = 0, instances = 0;
  for (auto _ : state) {
    golog::TaskChoice c = chooseTask(l.lib, l.goal, l.model, Belief::known(l.run[i]), l.settings);
    instances += c.instances.size();
    benchmark::DoNotOptimize(c);
    i = (i + 1) % l.run.size();
  }
  state.counters["tasks"] = static_cast<double>(l.run.size());
  state.counters["instances"] =
      benchmark::Counter(static_cast<double>(instances), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ChooseTaskLargeRun)
    ->Name("BM_ChooseTaskLarge/run")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(11)
    ->ReportAggregatesOnly(true);

// The interpreter alone: Do(t, s) for every task of the library.
void BM_DoAllTasksLarge(benchmark::State& state) {
  const Large& l = large();
  const State& s = l.run.front();
  for (auto _ : state)
    for (int t : l.lib.tasks())
      benchmark::DoNotOptimize(golog::doProc(l.lib, l.goal, t, {}, s, l.settings.limits));
}
BENCHMARK(BM_DoAllTasksLarge)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pegaso

BENCHMARK_MAIN();
