// One run of the MC: scored against the world's truth; a world that cannot
// be built, faults, or throws is a sim_fault with its message, the tasks
// done before it kept.
#include "bench/mc/trial.h"

#include <gtest/gtest.h>

#include "tests/bench/mc/fake_worlds.h"

namespace pegaso::mc {
namespace {

using testing::pallet;
using testing::ThrowingWorld;

TEST(Trial, AModelRunIsScoredTaskByTask) {
  const Trial trial(pallet(), loop::modelWorlds(pallet()));
  const RunRecord r = trial.run(3, 12345);
  EXPECT_EQ(r.run, 3);
  EXPECT_EQ(r.seed, 12345u);
  ASSERT_FALSE(r.tasks.empty());
  EXPECT_EQ(r.stop_reason, "goal");
  EXPECT_TRUE(r.goal_reached);
  EXPECT_TRUE(r.goal_true);
  EXPECT_FALSE(r.sim_fault.has_value());
  int64_t actions = 0, failures = 0;
  for (const TaskResult& t : r.tasks) {
    EXPECT_TRUE(t.state_correct) << "exact perception: the belief is the truth";
    EXPECT_GT(t.optimal, 0.0);
    EXPECT_LE(t.optimal, 1.0);
    EXPECT_EQ(t.history_correct, t.diagnosed_history == t.true_history);
    for (const std::string& step : t.true_history) {
      actions += step.rfind("<", 0) == 0;
      failures += step.rfind("<0,", 0) == 0;
    }
  }
  double expected_failures = 0;
  int64_t observed = 0;
  for (Kind k : {Kind::kGoToFailure, Kind::kGraspFailure, Kind::kMoveToFailure}) {
    expected_failures += r.injected[static_cast<int>(k)].expected;
    observed += r.injected[static_cast<int>(k)].observed;
  }
  EXPECT_EQ(observed, failures);
  EXPECT_GT(expected_failures, 0.05 * static_cast<double>(actions) - 1e-9);
  EXPECT_EQ(trial.run(3, 12345).tasks.size(), r.tasks.size()) << "one seed, one run";
}

TEST(Trial, TheTrueModelsOptimumIsTheBelievedOneUnlessTheInjectionDiffers) {
  const Trial same(pallet(), loop::modelWorlds(pallet()));
  for (const TaskResult& t : same.run(0, 321).tasks) EXPECT_EQ(t.optimal_true, t.optimal);
  ScenarioFile harder = pallet();
  harder.injection = harder.model;
  harder.injection->grasp = {0.5, {}};
  const Trial mismatched(harder, loop::modelWorlds(harder));
  const RunRecord r = mismatched.run(0, 321);
  ASSERT_FALSE(r.tasks.empty());
  int differ = 0;
  for (const TaskResult& t : r.tasks) {
    EXPECT_GT(t.optimal_true, 0.0);
    EXPECT_LE(t.optimal_true, 1.0);
    differ += t.optimal_true != t.optimal;
  }
  // Every task of express_pallet's library grasps once: with grasps failing
  // half the time its histories' probabilities change.
  EXPECT_EQ(differ, static_cast<int>(r.tasks.size()));
}

TEST(Trial, AWorldFaultMidwayKeepsTheTasksBeforeIt) {
  // Every task of express_pallet's library has four actions: the fault at
  // the sixth action ends the second task.
  const Trial trial(pallet(), [](const Domain& d, uint64_t seed) {
    return std::make_unique<ThrowingWorld<monitor::WorldFault>>(d, pallet(), seed, 5,
                                                                "physics diverged");
  });
  const RunRecord r = trial.run(0, 99);
  EXPECT_EQ(r.stop_reason, "sim_fault");
  EXPECT_EQ(r.sim_fault, "physics diverged");
  EXPECT_FALSE(r.goal_reached);
  ASSERT_EQ(r.tasks.size(), 1u);
  double expected = 0;
  for (const Tally& t : r.injected) expected += t.expected;
  EXPECT_GT(expected, 0.0) << "the unfinished task's actions are tallied too";
}

TEST(Trial, AWorldThatCannotBeBuiltIsASimFault) {
  const Trial trial(pallet(), [](const Domain&, uint64_t) -> std::unique_ptr<monitor::World> {
    throw std::runtime_error("osmesa: cannot create a context");
  });
  const RunRecord r = trial.run(7, 1);
  EXPECT_EQ(r.stop_reason, "sim_fault");
  EXPECT_EQ(r.sim_fault, "osmesa: cannot create a context");
  EXPECT_TRUE(r.tasks.empty());
  EXPECT_FALSE(r.goal_true);
}

TEST(Trial, AnythingElseAWorldThrowsIsASimFaultToo) {
  const Trial trial(pallet(), [](const Domain& d, uint64_t seed) {
    return std::make_unique<ThrowingWorld<std::logic_error>>(d, pallet(), seed, -1,
                                                             "observe: no camera");
  });
  const RunRecord r = trial.run(0, 5);
  EXPECT_EQ(r.stop_reason, "sim_fault");
  EXPECT_EQ(r.sim_fault, "observe: no camera");
  EXPECT_TRUE(r.tasks.empty());
}

TEST(Trial, ATaskThatLookedAgainRecordsItsLooks) {
  // A weak vision (says 1 for 70% of the atoms that hold, 20% of the
  // others): the model world's exact looks leave the state in doubt.
  ScenarioFile s = pallet();
  for (auto& kind : s.vision.sensor_model.rates) kind[0] = {0.7, 0.2, 0, 0};
  s.controller.max_looks = 3;
  const RunRecord once = Trial(s, loop::modelWorlds(s)).run(0, 321);
  s.controller.look_again_below = 0.9;
  const RunRecord again = Trial(s, loop::modelWorlds(s)).run(0, 321);
  ASSERT_FALSE(once.tasks.empty());
  for (const TaskResult& t : once.tasks) EXPECT_FALSE(t.looks.has_value());
  int looked_again = 0;
  for (const TaskResult& t : again.tasks) {
    if (!t.looks) continue;
    ++looked_again;
    EXPECT_GE(*t.looks, 2);
    EXPECT_LE(*t.looks, 3);
  }
  EXPECT_GT(looked_again, 0);
}

}  // namespace
}  // namespace pegaso::mc
