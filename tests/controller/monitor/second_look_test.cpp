// The second look (docs/design.md, "The second look"): while the explained
// state's posterior is under look_again_below, the monitor looks again, at
// most max_looks looks at one point, and diagnoses with every look's
// percepts. A scripted world shows a sparse vision (each payload's support
// and the end effector's place, nothing else) whose first look misses p3 on
// l3 after the first task of express_pallet.
#include <gtest/gtest.h>

#include <deque>
#include <stdexcept>
#include <utility>
#include <vector>

#include "bench/scenario/yaml.h"
#include "controller/monitor/monitor.h"
#include "tests/controller/monitor/looking_world.h"
#include "tests/fixtures/closed_loop.h"
#include "tests/fixtures/paths.h"

namespace pegaso::monitor {
namespace {

// Vision that says 1 for 95% of the atoms that hold and for 2% of those
// that do not, in every kind.
SensorModel noisy() {
  SensorModel m;
  for (auto& kind : m.rates) kind[0] = {0.95, 0.02, 1000, 1000};
  return m;
}

struct SecondLook : ::testing::Test, fixtures::ClosedLoop {
  SecondLook() : ClosedLoop(loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"))) {
    settings.max_tasks = 1;
  }
  // The first task's trace (goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0))
  // and the state it reaches when every step succeeds: the truth here.
  golog::TaskInstance first =
      *chooseTask(lib, goal, model, Belief::known(initial), settings.choice).chosen();
  PlaceId p3 = *d.find("p3"), l3 = *d.find("l3");

  // The sparse vision of s: each payload's support and the end effector's place.
  Percepts sparse(const State& st) const {
    Percepts out;
    for (const Percept& p : perceptsOf(d, st))
      if (p.value == PerceptValue::kTrue && p.kind != PerceptKind::kIsClear) out.push_back(p);
    return out;
  }
  Percepts right() const { return sparse(first.ideal); }
  // The same with isOn(p3,l3) seen false: one wrong atom.
  Percepts wrong() const {
    Percepts out = right();
    for (Percept& p : out)
      if (p.kind == PerceptKind::kIsOn && p.x == p3 && p.y == l3) p.value = PerceptValue::kFalse;
    return out;
  }
  TaskRecord task(LookingWorld& w) const {
    RunResult r = run(w);
    if (r.tasks.size() != 1) throw std::logic_error("the run did not do one task");
    return r.tasks[0];
  }
};

TEST_F(SecondLook, TheScriptIsTheFirstTask) {
  ASSERT_EQ(toString(d, first.trace), "goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0)");
  EXPECT_EQ(first.ideal.support(p3), l3);
  EXPECT_NE(wrong(), right());
}

TEST_F(SecondLook, OneLookBelievesTheWrongAtom) {
  settings.sensor = noisy();
  LookingWorld w(d, {wrong(), right()}, first.ideal);
  const TaskRecord t = task(w);
  EXPECT_EQ(w.observed, 1);
  ASSERT_EQ(t.looks.size(), 1u);
  EXPECT_FALSE(lookedAgain(t));
  ASSERT_TRUE(t.diagnosis.consistent);
  // The look alone explains a fall of p3: what one wrong atom does.
  EXPECT_EQ(t.believed_after.support(p3), d.ground());
  EXPECT_LT(t.diagnosis.state_posterior, 0.9);
  EXPECT_EQ(t.looks[0].state_posterior, t.diagnosis.state_posterior);
}

TEST_F(SecondLook, ANoisyDoubtfulLookIsTakenAgainAndTheTrueStateBelieved) {
  settings.sensor = noisy();
  settings.look_again_below = 0.9;
  settings.max_looks = 3;
  LookingWorld w(d, {wrong(), right(), right()}, first.ideal);
  const TaskRecord t = task(w);
  EXPECT_EQ(w.executed, first.trace);  // looking again acts no more
  EXPECT_EQ(w.observed, 2);
  ASSERT_EQ(t.looks.size(), 2u);
  EXPECT_TRUE(lookedAgain(t));
  EXPECT_EQ(t.looks[0].number, 1);
  EXPECT_EQ(t.looks[1].number, 2);
  EXPECT_EQ(t.looks[0].executed, 4);
  EXPECT_EQ(t.looks[1].executed, 4);
  EXPECT_EQ(t.looks[0].observation.percepts, wrong());
  EXPECT_EQ(t.observation.percepts, right());  // the last look
  EXPECT_LT(t.looks[0].state_posterior, 0.9);
  EXPECT_EQ(t.looks[0].explained.support(p3), d.ground());
  EXPECT_GE(t.looks[1].state_posterior, 0.9);
  ASSERT_TRUE(t.diagnosis.consistent);
  EXPECT_EQ(t.looks[1].state_posterior, t.diagnosis.state_posterior);
  EXPECT_EQ(t.belief_source, BeliefSource::kExplained);
  EXPECT_EQ(t.believed_after, first.ideal);
}

TEST_F(SecondLook, BothLooksWeighTheDiagnosisNotJustTheLast) {
  settings.sensor = noisy();
  settings.look_again_below = 0.9;
  LookingWorld two(d, {wrong(), right()}, first.ideal);
  settings.max_looks = 2;
  const TaskRecord after_two = task(two);
  settings.max_looks = 1;
  LookingWorld one(d, {right()}, first.ideal);
  const TaskRecord right_alone = task(one);
  // The right look alone is surer than the right one after the wrong one.
  ASSERT_TRUE(right_alone.diagnosis.consistent);
  EXPECT_LT(after_two.diagnosis.state_posterior, right_alone.diagnosis.state_posterior);
}

TEST_F(SecondLook, MaxLooksCapsTheLooks) {
  settings.sensor = noisy();
  settings.look_again_below = 1;  // never sure enough
  for (int max : {1, 2, 3}) {
    settings.max_looks = max;
    LookingWorld w(d, {wrong(), wrong(), wrong(), wrong()}, first.ideal);
    const TaskRecord t = task(w);
    EXPECT_EQ(w.observed, max);
    ASSERT_EQ(t.looks.size(), static_cast<size_t>(max));
    EXPECT_EQ(t.looks.back().number, max);
    for (const Look& l : t.looks) EXPECT_LT(l.state_posterior, 1);
  }
}

TEST_F(SecondLook, TheExactModelAndAConsistentLookChangeNothing) {
  const Percepts all = perceptsOf(d, first.ideal);
  LookingWorld once(d, {all}, first.ideal);
  const TaskRecord before = task(once);
  settings.look_again_below = 0.9;
  settings.max_looks = 3;
  LookingWorld w(d, {all, all, all}, first.ideal);
  const TaskRecord t = task(w);
  EXPECT_EQ(w.observed, 1);  // every atom seen: the state's posterior is 1
  ASSERT_EQ(t.looks.size(), 1u);
  EXPECT_EQ(t.diagnosis.state_posterior, 1);
  EXPECT_EQ(t.diagnosis.best.event, before.diagnosis.best.event);
  EXPECT_EQ(t.diagnosis.best.probability, before.diagnosis.best.probability);
  EXPECT_EQ(t.believed_after, before.believed_after);
}

TEST_F(SecondLook, TheExactModelWantsEveryLookToAgree) {
  settings.look_again_below = 0.9;
  settings.max_looks = 2;
  // p3's support unseen: the exact model cannot tell a fall from the plan.
  Percepts unsure;
  for (const Percept& p : right())
    if (!(p.kind == PerceptKind::kIsOn && p.x == p3)) unsure.push_back(p);
  LookingWorld agreeing(d, {unsure, right()}, first.ideal);
  const TaskRecord t = task(agreeing);
  EXPECT_EQ(agreeing.observed, 2);
  EXPECT_LT(t.looks[0].state_posterior, 0.9);
  EXPECT_EQ(t.believed_after, first.ideal);
  // A second look that disagrees with the first leaves nothing explained.
  LookingWorld disagreeing(d, {right(), wrong()}, first.ideal);
  settings.look_again_below = 1.5;  // look again even when sure
  const TaskRecord u = task(disagreeing);
  EXPECT_EQ(disagreeing.observed, 2);
  EXPECT_TRUE(u.looks[0].consistent);
  EXPECT_FALSE(u.diagnosis.consistent);
  // Two looks that fix different states: the last one is believed.
  LookingWorld moved_back(d, {right(), sparse(initial)}, initial);
  const TaskRecord v = task(moved_back);
  EXPECT_FALSE(v.diagnosis.consistent);
  EXPECT_EQ(v.belief_source, BeliefSource::kPerceived);
  EXPECT_EQ(v.believed_after, initial);
}

TEST_F(SecondLook, AnUnexplainedLookIsNotTakenAgain) {
  settings.look_again_below = 0.9;
  settings.max_looks = 3;
  // p1 seen held and on l1: no state agrees, and no later look can change that.
  Percepts impossible = right();
  impossible.push_back(Percept::isHolding(*d.find("p1"), PerceptValue::kTrue));
  LookingWorld w(d, {impossible, right(), right()}, first.ideal);
  const TaskRecord t = task(w);
  EXPECT_EQ(w.observed, 1);
  ASSERT_EQ(t.looks.size(), 1u);
  EXPECT_FALSE(t.looks[0].consistent);
  EXPECT_EQ(t.looks[0].state_posterior, 0);
  EXPECT_FALSE(t.diagnosis.consistent);
}

TEST_F(SecondLook, LookingAfterEachActionLooksAgainAtThePointInDoubt) {
  settings.sensor = noisy();
  settings.observe_each_action = true;
  settings.max_looks = 2;
  // After moveTo(p3,l3) the first look misses p3 on l3; every other look
  // sees every atom.
  std::vector<State> at;
  for (const Action& a : first.trace)
    at.push_back(progress(d, at.empty() ? initial : at.back(), a));
  Percepts missed = sparse(at[2]);
  for (Percept& p : missed)
    if (p.kind == PerceptKind::kIsOn && p.x == p3) p.value = PerceptValue::kFalse;
  // One look there: in doubt, and the next look is taken after goTo(l0).
  LookingWorld once(d, {perceptsOf(d, at[0]), perceptsOf(d, at[1]), missed, perceptsOf(d, at[3])},
                    first.ideal);
  const TaskRecord t1 = task(once);
  ASSERT_EQ(t1.looks.size(), 4u);
  EXPECT_LT(t1.looks[2].state_posterior, 0.9);
  EXPECT_EQ(t1.looks[3].executed, 4);
  // Looking again there: the point's second look, then on with the trace.
  settings.look_again_below = 0.9;
  LookingWorld again(
      d, {perceptsOf(d, at[0]), perceptsOf(d, at[1]), missed, sparse(at[2]), perceptsOf(d, at[3])},
      first.ideal);
  const TaskRecord t = task(again);
  EXPECT_EQ(t.executed, 4);
  EXPECT_EQ(again.observed, 5);
  ASSERT_EQ(t.looks.size(), 5u);
  std::vector<int> executed, numbers;
  for (const Look& l : t.looks) {
    executed.push_back(l.executed);
    numbers.push_back(l.number);
  }
  EXPECT_EQ(executed, (std::vector<int>{1, 2, 3, 3, 4}));
  EXPECT_EQ(numbers, (std::vector<int>{1, 1, 1, 2, 1}));
  EXPECT_EQ(t.looks[2].state_posterior, t1.looks[2].state_posterior);
  EXPECT_GE(t.looks[3].state_posterior, 0.9);
  EXPECT_EQ(t.looks[3].explained, at[2]);
  EXPECT_EQ(t.believed_after, first.ideal);
}

TEST_F(SecondLook, TheMemoryKeepsEachLooksPercepts) {
  // One monitor that diagnosed wrong+right must diagnose right alone afresh.
  settings.sensor = noisy();
  settings.look_again_below = 0.9;
  settings.max_looks = 2;
  const Monitor m(d, lib, goal, model, settings);
  LookingWorld two(d, {wrong(), right()}, first.ideal);
  const RunResult a = m.run(two, initial);
  LookingWorld one(d, {right(), right()}, first.ideal);
  const RunResult b = m.run(one, initial);
  LookingWorld fresh_one(d, {right(), right()}, first.ideal);
  const RunResult c = run(fresh_one);  // a fresh monitor
  ASSERT_EQ(a.tasks.size(), 1u);
  ASSERT_EQ(b.tasks.size(), 1u);
  ASSERT_EQ(c.tasks.size(), 1u);
  EXPECT_EQ(a.tasks[0].looks.size(), 2u);
  EXPECT_EQ(b.tasks[0].looks.size(), c.tasks[0].looks.size());
  EXPECT_EQ(b.tasks[0].diagnosis.state_posterior, c.tasks[0].diagnosis.state_posterior);
  EXPECT_NE(a.tasks[0].diagnosis.state_posterior, b.tasks[0].diagnosis.state_posterior);
}

}  // namespace
}  // namespace pegaso::monitor
