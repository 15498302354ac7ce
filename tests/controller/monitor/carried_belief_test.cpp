// The belief carried between tasks (docs/theory.md, "The belief"): after a
// look that leaves p3's support unseen, the monitor keeps the diagnosis's
// posterior over the states after the first task of express_pallet, chooses
// the next task by EP averaged over it, and explains the next look from
// every state of it, so the state it doubted wins once a look shows it.
#include <gtest/gtest.h>

#include <deque>
#include <stdexcept>
#include <vector>

#include "bench/scenario/yaml.h"
#include "controller/monitor/monitor.h"
#include "reasoning/expected_probability.h"
#include "tests/controller/monitor/looking_world.h"
#include "tests/fixtures/closed_loop.h"
#include "tests/fixtures/paths.h"

namespace pegaso::monitor {
namespace {

struct CarriedBelief : ::testing::Test, fixtures::ClosedLoop {
  CarriedBelief() : ClosedLoop(loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"))) {
    settings.max_tasks = 2;
  }
  golog::TaskInstance first =
      *chooseTask(lib, goal, model, Belief::known(initial), settings.choice).chosen();
  PlaceId p3 = *d.find("p3");
  // The truth after the first task: its grasp failed and p3 fell, the rest
  // went as planned (the end effector home).
  State fallen() const {
    State s = initial;
    applyExogenous(d, s, Exogenous::fall(p3));
    return idealOutcome(d, s, Plan{first.trace.back()});
  }
  // Every percept of s but those about where p3 stands and what is on or
  // around it: no look shows p3.
  Percepts withoutP3(const State& s) const {
    Percepts out;
    for (const Percept& p : perceptsOf(d, s))
      if (!(p.kind == PerceptKind::kIsOn && p.x == p3) && p.kind != PerceptKind::kIsClear)
        out.push_back(p);
    return out;
  }
};

TEST_F(CarriedBelief, KeepsThePosteriorChoosesOverItAndRecoversFromIt) {
  ASSERT_EQ(toString(d, first.trace), "goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0)");
  const State truth = fallen();
  ASSERT_EQ(truth.support(p3), d.ground());
  // The second look is whatever the second task would show from the truth
  // when all its steps do what they can: every percept, seen right.
  LookingWorld probe(d, {withoutP3(truth)}, truth);
  settings.max_tasks = 1;
  const TaskRecord one = run(probe).tasks.at(0);
  // The first look leaves p3's place open: the belief keeps every state the
  // diagnosis found, p3 moved to l3 most probably, its fall among the rest.
  const Belief& b = one.belief_after;
  ASSERT_GT(b.worlds.size(), 1u);
  EXPECT_EQ(one.belief_source, BeliefSource::kExplained);
  EXPECT_EQ(b.worlds.front().first, one.believed_after);
  EXPECT_EQ(one.believed_after, first.ideal);
  double sum = 0, fell = 0;
  for (const auto& [s, p] : b.worlds) {
    sum += p;
    if (s == truth) fell = p;
  }
  EXPECT_NEAR(sum, 1, 1e-12);
  EXPECT_GT(fell, 0);
  EXPECT_LT(fell, b.worlds.front().second);
  EXPECT_EQ(b, one.diagnosis.posterior);

  // The second task is chosen under that belief: its EP is the EP from each
  // state where its trace is executable, weighed by the state's mass.
  settings.max_tasks = 2;
  const golog::TaskChoice choice = chooseTask(lib, goal, model, b, settings.choice);
  const golog::TaskInstance& second = *choice.chosen();
  double ep = 0;
  for (const auto& [s, p] : b.worlds) {
    State x = s;
    bool executable = true;
    for (const Action& a : second.trace)
      if ((executable = executable && poss(d, x, a))) progressInPlace(d, x, a);
    if (executable)
      ep +=
          p * evaluatePlan(d, model, Belief::known(s), second.trace, idealGoal(d, second.ideal)).ep;
  }
  EXPECT_NEAR(second.ep, ep, 1e-12);
  const State after = idealOutcome(d, truth, second.trace);
  LookingWorld w(d, {withoutP3(truth), perceptsOf(d, after)}, after);
  const RunResult r = run(w);
  ASSERT_EQ(r.tasks.size(), 2u);
  const TaskRecord& t = r.tasks[1];
  EXPECT_EQ(toString(d, t.chosen.trace), toString(d, second.trace));
  EXPECT_NEAR(t.chosen.ep, ep, 1e-12);
  // Explained from the state where p3 fell, not reset: the belief recovered.
  ASSERT_TRUE(t.diagnosis.consistent);
  EXPECT_EQ(b.worlds.at(t.diagnosis.best.world).first, truth);
  EXPECT_EQ(t.believed_after, after);
  EXPECT_EQ(t.belief_after.worlds.size(), 1u);
}

}  // namespace
}  // namespace pegaso::monitor
