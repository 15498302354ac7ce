// The monitor's branches over a scripted world: the goal at the start, no
// executable task, every instance refused, an unexplained observation, a
// diagnosis doubted and one not, a fall followed by recover, max_tasks, and
// a world fault.
#include "controller/monitor/monitor.h"

#include <gtest/gtest.h>

#include <deque>
#include <string>
#include <vector>

#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "tests/fixtures/paths.h"

namespace pegaso::monitor {
namespace {

// A world that records what it is told and shows the states it was given,
// one a look, perceived exactly. Its truth is what it was scripted to show.
class ScriptedWorld : public World {
 public:
  ScriptedWorld(const Domain& d, std::deque<State> looks) : d_(d), looks_(std::move(looks)) {}
  void execute(const Action& a) override {
    if (fail_after >= 0 && static_cast<int>(executed.size()) == fail_after)
      throw WorldFault("physics diverged during " + toString(d_, a));
    executed.push_back(a);
  }
  Observation observe() override {
    if (looks_.empty()) throw std::logic_error("the script has no more looks");
    shown = looks_.front();
    looks_.pop_front();
    return {perceptsOf(d_, shown), shown};
  }
  Truth truth() const override {
    Truth t;
    t.state = shown;
    return t;
  }

  std::vector<Action> executed;
  int fail_after = -1;  // throws on this execute call (0-based), if >= 0
  State shown;

 private:
  const Domain& d_;
  std::deque<State> looks_;
};

struct Fixture : ::testing::Test {
  ScenarioFile s = loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"));
  Domain d = Domain::fromScenario(s);
  golog::Library lib = golog::loadLibrary(s.tasks_path, d);
  golog::Goal goal = golog::Goal::fromScenario(d, s);
  FailureModel model = FailureModel::fromSpec(d, s.model);
  MonitorSettings settings = MonitorSettings::fromSpec(s.controller, s.model);
  State initial = State::initial(d, s);

  State state(const std::string& json) { return parseState(d, json, "the test's state"); }
  RunResult run(World& w, const State& from, const golog::Library* l = nullptr) {
    Monitor m(d, l ? *l : lib, goal, model, settings);
    return m.run(w, from);
  }
  // The state every step of the chosen trace reaches when it succeeds.
  State ideal(const State& from) {
    golog::TaskChoice c = chooseTask(lib, goal, model, Belief::known(from), settings.choice);
    return c.chosen()->ideal;
  }
};

const char* kGoal =
    R"({"towers": {"l3": ["p3", "p1", "p5"], "l4": ["p4", "p6", "p2"]}, "ee": "l0"})";

TEST_F(Fixture, StopsAtOnceWhenTheGoalHoldsAtTheStart) {
  ScriptedWorld w(d, {});
  RunResult r = run(w, state(kGoal));
  EXPECT_EQ(r.stop, StopReason::kGoal);
  EXPECT_TRUE(r.tasks.empty());
  EXPECT_TRUE(w.executed.empty());
  EXPECT_EQ(r.final_believed, state(kGoal));
}

TEST_F(Fixture, NoExecutableTaskStopsWithNoTask) {
  // A library whose one task never applies.
  golog::Library never =
      golog::parseLibrary("proc idle() ?(holding(p1)); goTo(l0) end\n", d, "never.golog");
  ScriptedWorld w(d, {});
  RunResult r = run(w, initial, &never);
  EXPECT_EQ(r.stop, StopReason::kNoTask);
  EXPECT_TRUE(r.refused.empty());
  EXPECT_TRUE(w.executed.empty());
}

TEST_F(Fixture, EveryInstanceRefusedStopsWithNoSafeTask) {
  settings.choice.min_safety = 0.99;  // no pick-and-place is that safe
  ScriptedWorld w(d, {});
  RunResult r = run(w, initial);
  EXPECT_EQ(r.stop, StopReason::kNoSafeTask);
  ASSERT_FALSE(r.refused.empty());
  for (const golog::TaskInstance& i : r.refused) EXPECT_LT(i.ep, 0.99);
  EXPECT_TRUE(w.executed.empty());
}

TEST_F(Fixture, ExecutesTheChosenTraceBlindlyAndBelievesTheExplainedState) {
  const State after = ideal(initial);
  settings.max_tasks = 1;
  ScriptedWorld w(d, {after});
  RunResult r = run(w, initial);
  ASSERT_EQ(r.tasks.size(), 1u);
  const TaskRecord& t = r.tasks[0];
  EXPECT_EQ(w.executed, t.chosen.trace);
  EXPECT_EQ(t.executed, 4);
  EXPECT_TRUE(t.diagnosis.consistent);
  EXPECT_EQ(t.belief_source, BeliefSource::kExplained);
  for (const Step& step : t.diagnosis.best.event) EXPECT_TRUE(step.control && step.success);
  EXPECT_EQ(t.believed_after, after);
  EXPECT_EQ(r.stop, StopReason::kMaxTasks);
}

TEST_F(Fixture, AnUnexplainedObservationResetsTheBeliefToThePerceivedState) {
  // p6 and p5 swapped on l2: no event of one pick-and-place explains it.
  const State odd =
      state(R"({"towers": {"l1": ["p1", "p2", "p3"], "l2": ["p4", "p6", "p5"]}, "ee": "l0"})");
  settings.max_tasks = 1;
  ScriptedWorld w(d, {odd});
  RunResult r = run(w, initial);
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_FALSE(r.tasks[0].diagnosis.consistent);
  EXPECT_EQ(r.tasks[0].belief_source, BeliefSource::kPerceived);
  EXPECT_EQ(r.tasks[0].believed_after, odd);
  EXPECT_EQ(r.final_believed, odd);
}

TEST_F(Fixture, AnUnexplainedObservationThatFixesNoStateKeepsTheExpectedOne) {
  class Blind : public ScriptedWorld {
   public:
    using ScriptedWorld::ScriptedWorld;
    Observation observe() override {
      // isHolding(p1) and not isHolding(p1): nothing agrees, nothing is fixed.
      return {
          {Percept::isHolding(0, PerceptValue::kTrue), Percept::isHolding(0, PerceptValue::kFalse)},
          std::nullopt};
    }
  };
  settings.max_tasks = 1;
  Blind w(d, {});
  RunResult r = run(w, initial);
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_FALSE(r.tasks[0].diagnosis.consistent);
  EXPECT_EQ(r.tasks[0].belief_source, BeliefSource::kExpected);
  EXPECT_EQ(r.tasks[0].believed_after, r.tasks[0].chosen.ideal);
}

// A soft sensor model: every percept right with probability 0.95.
SensorModel soft() {
  SensorModel m;
  for (auto& kind : m.rates) kind = {SensorRates{0.95, 0.05, 1, 1}};
  return m;
}

TEST_F(Fixture, ADiagnosisVisionContradictsIsDoubtedAndThePerceptsBelieved) {
  // p6 and p5 swapped on l2: under a soft model some history explains it
  // (its state's percepts all but a dozen wrong), but the swapped state
  // makes them far likelier.
  const State odd =
      state(R"({"towers": {"l1": ["p1", "p2", "p3"], "l2": ["p4", "p6", "p5"]}, "ee": "l0"})");
  settings.max_tasks = 1;
  settings.sensor = soft();
  for (double ratio : {0.0, 1e6}) {
    settings.doubt_ratio = ratio;
    ScriptedWorld w(d, {odd});
    RunResult r = run(w, initial);
    ASSERT_EQ(r.tasks.size(), 1u);
    const TaskRecord& t = r.tasks[0];
    EXPECT_TRUE(t.diagnosis.consistent);
    EXPECT_NE(t.diagnosis.state, odd);
    if (ratio == 0) {
      EXPECT_FALSE(t.doubted);
      EXPECT_EQ(t.belief_source, BeliefSource::kExplained);
      EXPECT_NE(t.believed_after, odd);
      continue;
    }
    EXPECT_TRUE(t.doubted);
    EXPECT_EQ(t.belief_source, BeliefSource::kDoubted);
    EXPECT_EQ(t.believed_after, odd);
    const Percepts seen = perceptsOf(d, odd);
    EXPECT_GT(t.vision.likelihood,
              1e6 * perceptLikelihood(d, settings.sensor, t.diagnosis.state, seen));
  }
}

TEST_F(Fixture, ADiagnosisVisionAgreesWithIsNotDoubted) {
  settings.max_tasks = 1;
  settings.sensor = soft();
  settings.doubt_ratio = 1e6;
  ScriptedWorld w(d, {ideal(initial)});
  RunResult r = run(w, initial);
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_FALSE(r.tasks[0].doubted);
  EXPECT_EQ(r.tasks[0].belief_source, BeliefSource::kExplained);
  ASSERT_FALSE(r.tasks[0].vision.belief.worlds.empty());
  EXPECT_EQ(r.tasks[0].vision.belief.worlds.front().first, ideal(initial));
  EXPECT_EQ(r.tasks[0].believed_after, ideal(initial));
}

TEST_F(Fixture, AFallIsDiagnosedAndRecoverBringsThePayloadBackFirst) {
  // p3 stands at its goal; the first task parks p2 (its goal tower is not
  // ready), and the robot then sees p2 on the ground.
  const State start =
      state(R"({"towers": {"l1": ["p1", "p2"], "l2": ["p4", "p5", "p6"], "l3": ["p3"]}})");
  golog::TaskChoice first = chooseTask(lib, goal, model, Belief::known(start), settings.choice);
  ASSERT_EQ(first.chosen()->task, "unstack");
  ASSERT_EQ(toString(d, first.chosen()->trace[0]), "goTo(p2)");
  const State fallen = state(R"({"towers": {"l1": ["p1"], "l2": ["p4", "p5", "p6"], "l3": ["p3"]},
                                 "ground": ["p2"], "ee": "lost"})");
  // Without recovery first, building p1 onto p3 would come before p2.
  golog::TaskChoice then = chooseTask(lib, goal, model, Belief::known(fallen), settings.choice);
  ASSERT_EQ(then.chosen()->task, "build");
  settings.max_tasks = 2;
  ScriptedWorld w(d, {fallen, start});
  RunResult r = run(w, start);
  ASSERT_EQ(r.tasks.size(), 2u);
  const TaskRecord& t = r.tasks[0];
  ASSERT_TRUE(t.diagnosis.consistent);
  bool fell = false;
  for (const Step& step : t.diagnosis.best.event)
    fell |= !step.control && step.exogenous == Exogenous::fall(*d.find("p2"));
  EXPECT_TRUE(fell) << toString(d, t.diagnosis.best.event);
  EXPECT_EQ(t.believed_after, fallen);
  EXPECT_EQ(r.tasks[1].chosen.task, "recover");
  EXPECT_EQ(toString(d, r.tasks[1].chosen.trace[0]), "goTo(p2)");
  EXPECT_FALSE(r.tasks[1].chosen.ideal.badPosition(d, *d.find("p2")));
}

TEST_F(Fixture, LookingAfterEachActionGivesUpTheTraceAtTheFirstSurprise) {
  settings.observe_each_action = true;
  settings.max_tasks = 1;
  const Plan trace =
      chooseTask(lib, goal, model, Belief::known(initial), settings.choice).chosen()->trace;
  ASSERT_EQ(trace.size(), 4u);
  // The first goTo went as planned; after the grasp its payload is on the ground.
  const State at = progress(d, initial, trace[0]);
  State lost = at;
  lost.setOn(trace[0].x, d.ground());
  lost.setEE(d.lost());
  ScriptedWorld w(d, {at, lost});
  RunResult r = run(w, initial);
  ASSERT_EQ(r.tasks.size(), 1u);
  const TaskRecord& t = r.tasks[0];
  EXPECT_EQ(t.executed, 2);
  EXPECT_EQ(w.executed, Plan(trace.begin(), trace.begin() + 2));
  ASSERT_TRUE(t.diagnosis.consistent);
  // Both looks explained: the goTo seen done, then the grasp failed and its payload fell.
  const std::string x = d.name(trace[0].x);
  EXPECT_EQ(toString(d, t.diagnosis.best.event),
            "<1,goTo(" + x + ")>; <0,grasp(" + x + ")>; fall(" + x + ")");
  EXPECT_EQ(t.believed_after, lost);
}

TEST_F(Fixture, LookingAfterEachActionGoesOnWhileAllIsAsPlanned) {
  settings.observe_each_action = true;
  settings.max_tasks = 1;
  const Plan trace =
      chooseTask(lib, goal, model, Belief::known(initial), settings.choice).chosen()->trace;
  std::deque<State> looks;
  State s = initial;
  for (const Action& a : trace) looks.push_back(s = progress(d, s, a));
  ScriptedWorld w(d, looks);
  RunResult r = run(w, initial);
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_EQ(r.tasks[0].executed, 4);
  EXPECT_EQ(w.executed, trace);
  EXPECT_EQ(r.tasks[0].believed_after, s);
}

TEST_F(Fixture, MaxTasksBoundsTheRun) {
  settings.max_tasks = 3;
  // The world never changes: every task's observation is the initial scene.
  ScriptedWorld w(d, {initial, initial, initial, initial});
  RunResult r = run(w, initial);
  EXPECT_EQ(r.stop, StopReason::kMaxTasks);
  EXPECT_EQ(r.tasks.size(), 3u);
  for (const TaskRecord& t : r.tasks) EXPECT_EQ(t.believed_after, initial);
}

TEST_F(Fixture, AWorldFaultStopsTheRunWithSimFault) {
  ScriptedWorld w(d, {});
  w.fail_after = 2;
  RunResult r = run(w, initial);
  EXPECT_EQ(r.stop, StopReason::kSimFault);
  EXPECT_NE(r.fault.find("physics diverged during"), std::string::npos) << r.fault;
  EXPECT_TRUE(r.tasks.empty());
  EXPECT_EQ(w.executed.size(), 2u);
}

TEST_F(Fixture, CallsBackAfterEveryTask) {
  settings.max_tasks = 2;
  ScriptedWorld w(d, {initial, initial});
  Monitor m(d, lib, goal, model, settings);
  std::vector<int> seen;
  RunResult r = m.run(w, initial, [&](const TaskRecord& t) { seen.push_back(t.index); });
  EXPECT_EQ(seen, (std::vector<int>{0, 1}));
}

TEST(StopReason, HasTheReportsNames) {
  EXPECT_STREQ(stopReasonName(StopReason::kGoal), "goal");
  EXPECT_STREQ(stopReasonName(StopReason::kNoTask), "no_task");
  EXPECT_STREQ(stopReasonName(StopReason::kNoSafeTask), "no_safe_task");
  EXPECT_STREQ(stopReasonName(StopReason::kMaxTasks), "max_tasks");
  EXPECT_STREQ(stopReasonName(StopReason::kSimFault), "sim_fault");
}

}  // namespace
}  // namespace pegaso::monitor
