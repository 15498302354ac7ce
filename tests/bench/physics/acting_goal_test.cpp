// Done with every success probability 1: in each shipped scenario, executing
// in physics the task instance that `pegaso tasks` ranks first (chosen on the
// true state, the guard PossG answered by the local planner), again and
// again, reaches the goal with no realisation mismatch.
#include <gtest/gtest.h>

#include "bench/physics/acting.h"
#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "controller/golog/task_choice.h"
#include "tests/fixtures/world.h"

namespace pegaso::physics {
namespace {

ModelSpec alwaysSucceeds(ModelSpec m) {
  for (SuccessSpec* s : {&m.goTo, &m.grasp, &m.moveTo}) {
    s->p = 1.0;
    s->per_object.clear();
  }
  return m;
}

class ActingGoal : public ::testing::TestWithParam<const char*> {};

TEST_P(ActingGoal, TopRankedTasksReachTheGoalInPhysics) {
  ScenarioFile loaded = loadScenario(fixtures::shippedScenarioPath(GetParam()));
  loaded.injection = alwaysSucceeds(loaded.injected());
  const uint64_t seed = loaded.seed;
  fixtures::SettledWorld settled(std::move(loaded), seed);
  const ScenarioFile& s = settled.s;
  sim::World& w = settled.world;
  const Domain d = Domain::fromScenario(s);
  const golog::Library lib = golog::loadLibrary(s.tasks_path, d);
  const golog::Goal goal = golog::Goal::fromScenario(d, s);
  const FailureModel model = FailureModel::fromSpec(d, s.model);  // as `pegaso tasks` ranks
  const golog::TaskChoiceSettings settings = golog::TaskChoiceSettings::fromSpec(s.controller);
  Actor actor(s, w, s.seed);
  ASSERT_EQ(actor.initial(), State::initial(d, s));
  std::string log;
  for (int task = 0; task <= s.controller.max_tasks; ++task) {
    const State now = w.trueState();
    const planner::PlanningScene scene = planner::planningScene(w);
    auto possG = [&](const State& st, const Action& a) {
      return actor.planner().possG(a, st, &scene);
    };
    const golog::TaskChoice c = chooseTask(lib, goal, model, Belief::known(now), settings, possG);
    if (c.goal_reached) {
      EXPECT_TRUE(goal.holds(w.trueState()));
      EXPECT_TRUE(actor.mismatches().empty());
      return;
    }
    const golog::TaskInstance* best = c.chosen();
    ASSERT_NE(best, nullptr) << "no executable instance in " << now.toString(d) << "\n" << log;
    log += best->task + ": " + toString(d, best->trace) + "\n";
    for (const Action& a : best->trace) {
      const ActionReport r = actor.execute(a);
      ASSERT_TRUE(r.outcome.success) << toString(d, a);
      ASSERT_TRUE(r.planned) << toString(d, a) << " in " << r.expected.toString(d);
      ASSERT_FALSE(r.mismatch()) << log << "after " << toString(d, a) << ": expected "
                                 << r.expected.toString(d) << ", physical "
                                 << r.physical.toString(d);
    }
    ASSERT_FALSE(w.unstable());
  }
  FAIL() << "no goal within " << s.controller.max_tasks << " tasks:\n" << log;
}

INSTANTIATE_TEST_SUITE_P(Shipped, ActingGoal,
                         ::testing::Values("express_pallet.yaml", "single.yaml", "large.yaml"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace pegaso::physics
