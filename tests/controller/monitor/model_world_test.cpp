// The model world: the theory's own loop. Its true history follows the
// injected model, its true state is that history's progression, and with
// exact perception the monitor's belief is the true state after every task.
#include "controller/monitor/model_world.h"

#include <gtest/gtest.h>

#include <string>

#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "controller/monitor/monitor.h"
#include "tests/fixtures/paths.h"

namespace pegaso::monitor {
namespace {

struct Loop {
  explicit Loop(const std::string& file, bool certain = false)
      : s(load(file, certain)),
        d(Domain::fromScenario(s)),
        lib(golog::loadLibrary(s.tasks_path, d)),
        goal(golog::Goal::fromScenario(d, s)),
        model(FailureModel::fromSpec(d, s.model)) {}
  // With `certain`, every action succeeds, in belief and in the world.
  static ScenarioFile load(const std::string& file, bool certain) {
    ScenarioFile s = loadScenario(fixtures::shippedScenarioPath(file));
    if (certain) {
      ModelSpec sure;
      sure.goTo = sure.grasp = sure.moveTo = {1.0, {}};
      s.model = sure;
      s.injection.reset();
    }
    return s;
  }
  RunResult run(uint64_t seed, ModelWorld** world_out = nullptr) {
    world = std::make_unique<ModelWorld>(d, FailureModel::fromSpec(d, s.injected()),
                                         State::initial(d, s), seed);
    Monitor m(d, lib, goal, model, MonitorSettings::fromSpec(s.controller, s.model));
    if (world_out) *world_out = world.get();
    return m.run(*world, State::initial(d, s), [&](const TaskRecord& t) {
      const Truth truth = world->truth();
      // Exact perception: the belief after every task is the truth.
      EXPECT_EQ(t.believed_after, truth.state) << "task " << t.index << " seed " << seed;
      EXPECT_EQ(truth.state, stateAfter(d, State::initial(d, s), truth.history));
    });
  }
  ScenarioFile s;
  Domain d;
  golog::Library lib;
  golog::Goal goal;
  FailureModel model;
  std::unique_ptr<ModelWorld> world;
};

class EveryScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryScenario, CertainActionsReachTheGoalWithIdealDiagnoses) {
  Loop loop(GetParam(), /*certain=*/true);
  RunResult r = loop.run(1);
  EXPECT_EQ(r.stop, StopReason::kGoal);
  EXPECT_FALSE(r.tasks.empty());
  for (const TaskRecord& t : r.tasks) {
    ASSERT_TRUE(t.diagnosis.consistent);
    ASSERT_EQ(t.diagnosis.best.event.size(), t.chosen.trace.size());
    for (const Step& step : t.diagnosis.best.event) EXPECT_TRUE(step.control && step.success);
    EXPECT_EQ(t.believed_after, t.chosen.ideal);
  }
  EXPECT_TRUE(loop.goal.holds(loop.world->truth().state));
}

TEST_P(EveryScenario, WithFailuresEveryRunStopsAndTheBeliefFollowsTheTruth) {
  Loop loop(GetParam());
  int failures = 0, goals = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    RunResult r = loop.run(seed);
    const Truth truth = loop.world->truth();
    for (const Step& step : truth.history) failures += step.control && !step.success;
    goals += r.stop == StopReason::kGoal;
    EXPECT_EQ(r.stop == StopReason::kGoal, loop.goal.holds(truth.state)) << "seed " << seed;
    EXPECT_EQ(r.final_believed, truth.state);
  }
  EXPECT_GT(failures, 0);  // the runs did meet failures
  EXPECT_GT(goals, 30);    // and mostly recovered from them
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryScenario, ::testing::ValuesIn(fixtures::kShippedScenarios));

TEST(ModelWorld, OneSeedFixesTheRun) {
  Loop a("express_pallet.yaml"), b("express_pallet.yaml");
  a.run(11);
  b.run(11);
  EXPECT_EQ(a.world->truth().history, b.world->truth().history);
  Loop c("express_pallet.yaml");
  bool differs = false;
  for (uint64_t seed = 12; seed < 20 && !differs; ++seed) {
    c.run(seed);
    differs = c.world->truth().history != a.world->truth().history;
  }
  EXPECT_TRUE(differs);
}

TEST(ModelWorld, ObservesEveryAtomOfTheTrueState) {
  Loop loop("single.yaml");
  const State s0 = State::initial(loop.d, loop.s);
  ModelWorld w(loop.d, loop.model, s0, 3);
  Observation o = w.observe();
  EXPECT_EQ(o.percepts, perceptsOf(loop.d, s0));
  ASSERT_TRUE(o.state);
  EXPECT_EQ(*o.state, s0);
  w.execute(parseAction(loop.d, "goTo(l0)"));
  EXPECT_EQ(w.truth().history.size(), 1u + (w.truth().history.size() > 1));
}

}  // namespace
}  // namespace pegaso::monitor
