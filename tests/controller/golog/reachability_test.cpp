// The search that proves a goal reachable by a task library under ideal
// outcomes (controller/golog/reachability.h).
#include "controller/golog/reachability.h"

#include <gtest/gtest.h>

#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"

namespace pegaso {
namespace {

struct Loaded {
  ScenarioFile s;
  Domain d;
  golog::Library lib;
  golog::Goal goal;
  explicit Loaded(const std::string& name)
      : s(loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/" + name)),
        d(Domain::fromScenario(s)),
        lib(golog::loadLibrary(s.tasks_path, d)),
        goal(golog::Goal::fromScenario(d, s)) {}
  golog::Reachability search(int max_tasks, int max_states = 20000, bool fallbacks = true) const {
    golog::ReachLimits limits;
    limits.max_tasks = max_tasks;
    limits.max_states = max_states;
    limits.fallbacks = fallbacks;
    return golog::searchGoal(lib, goal, State::initial(d, s), limits);
  }
};

TEST(Reachability, TheShortestSequenceChainsIdealOutcomesToTheGoal) {
  for (const char* name : {"express_pallet.yaml", "large.yaml", "single.yaml"}) {
    Loaded l(name);
    golog::Reachability r = l.search(l.s.controller.max_tasks);
    ASSERT_EQ(r.verdict, golog::Reach::kReached) << name;
    EXPECT_EQ(r, l.s.reach) << name << ": the loader keeps what the search found";
    State s = State::initial(l.d, l.s);
    for (const golog::IdealTask& t : r.tasks) {
      // Each step is a trace of its task from the state before it.
      golog::Traces traces = golog::doProc(l.lib, l.goal, t.task, s, golog::Limits{});
      bool found = false;
      for (const golog::Trace& tr : traces.traces)
        found = found || (tr.actions == t.trace && tr.final == t.after);
      EXPECT_TRUE(found) << name << ": " << t.task << " from " << s.toString(l.d);
      s = t.after;
    }
    EXPECT_TRUE(l.goal.holds(s)) << name;
    // Shortest among the sequences without the fallback task (which the
    // search turns to only when those fail): one task fewer is not enough.
    for (const golog::IdealTask& t : r.tasks) EXPECT_NE(t.task, "shift") << name;
    if (!r.tasks.empty()) {
      EXPECT_EQ(l.search(static_cast<int>(r.tasks.size()) - 1, 20000, false).verdict,
                golog::Reach::kTooLong)
          << name;
    }
  }
}

TEST(Reachability, ExpressPalletNeedsEightTasks) {
  Loaded l("express_pallet.yaml");
  golog::Reachability r = l.search(20);
  ASSERT_EQ(r.verdict, golog::Reach::kReached);
  EXPECT_EQ(r.tasks.size(), 8u);  // three payloads parked or moved once more than six placements
  EXPECT_EQ(r.tasks.front().task, "found");
}

TEST(Reachability, ABudgetTooSmallLeavesItUnproven) {
  Loaded l("express_pallet.yaml");
  golog::Reachability r = l.search(20, 5);
  EXPECT_EQ(r.verdict, golog::Reach::kUnproven);
  EXPECT_TRUE(r.tasks.empty());
}

TEST(Reachability, TowersTextWritesTowersAsAScenarioDoes) {
  Loaded l("express_pallet.yaml");
  EXPECT_EQ(golog::towersText(l.d, State::initial(l.d, l.s)), "l1: [p1, p2, p3], l2: [p4, p5, p6]");
}

}  // namespace
}  // namespace pegaso
