// The shipped task library (scenarios/tasks/express_pallet.golog): on
// hand-built states, the traces of each task are exactly the expected sets.
#include <gtest/gtest.h>

#include <map>

#include "tests/controller/golog/test_util.h"

namespace pegaso::golog {
namespace {

using namespace testing;

class ShippedTasks : public ::testing::Test {
 protected:
  Domain d = world(4, 5);  // p1..p4, l1..l5
  Library lib =
      loadLibrary(std::string(PEGASO_SOURCE_DIR) + "/scenarios/tasks/express_pallet.golog", d);
  // The goal: l3: [p1, p3], l4: [p2]; p4 belongs nowhere.
  Goal goal = Goal::fromTowers(d, {{"l3", {"p1", "p3"}}, {"l4", {"p2"}}});

  std::set<std::string> tasks(const std::string& task, const State& s) {
    return textSet(d, doProc(lib, goal, task, s, Limits{}));
  }
  std::set<std::string> move(const std::string& x, const std::vector<std::string>& to) {
    std::vector<std::string> v;
    for (auto& y : to) {
      std::string t = "goTo(";  // appended piecewise: GCC 12 -Wrestrict false positive
      t.append(x).append("); grasp(").append(x).append("); moveTo(").append(x);
      v.push_back(t.append(", ").append(y).append("); goTo(l0)"));
    }
    return planSet(d, v);
  }
};

TEST_F(ShippedTasks, MixedTowersAndAPayloadOnTheGround) {
  State s = towers(d, {{{"l1", {"p1", "p2"}}, {"l2", {"p3"}}}, {"p4"}, "", "l0"});
  // Only l5 is free and no goal tower's base; p3 is parked on l2 already.
  EXPECT_EQ(tasks("unstack", s), move("p2", {"l5"}));
  EXPECT_EQ(tasks("found", s), move("p2", {"l4"}));
  EXPECT_EQ(tasks("build", s), std::set<std::string>{});
  EXPECT_EQ(tasks("putDown", s), std::set<std::string>{});
  EXPECT_EQ(tasks("recover", s), move("p4", {"l3", "l4", "l5"}));
}

TEST_F(ShippedTasks, BuildOntoAGoodTower) {
  State s = towers(d, {{{"l1", {"p2"}}, {"l2", {"p3"}}, {"l3", {"p1"}}}, {"p4"}, "", "l0"});
  EXPECT_EQ(tasks("unstack", s), std::set<std::string>{});  // p2 and p3 are parked
  EXPECT_EQ(tasks("found", s), move("p2", {"l4"}));
  EXPECT_EQ(tasks("build", s), move("p3", {"p1"}));
  EXPECT_EQ(tasks("recover", s), move("p4", {"l4", "l5"}));
}

TEST_F(ShippedTasks, UnstackClearsGoalBasesAndTowersButLeavesParkedPayloads) {
  // p3 sits on l3, the base p1 needs; p2 covers p1; p4 is parked on l2.
  State s = towers(d, {{{"l1", {"p1", "p2"}}, {"l2", {"p4"}}, {"l3", {"p3"}}}, {}, "", "l0"});
  auto unstack = move("p2", {"l5"});
  unstack.merge(move("p3", {"l5"}));
  EXPECT_EQ(tasks("unstack", s), unstack);
  EXPECT_EQ(tasks("found", s), move("p2", {"l4"}));
  EXPECT_EQ(tasks("recover", s), std::set<std::string>{});
}

TEST_F(ShippedTasks, PutDownWhatIsHeld) {
  State s = towers(d, {{{"l1", {"p2"}}, {"l2", {"p3"}}, {"l3", {"p1"}}}, {}, "p4", "p4"});
  EXPECT_EQ(tasks("putDown", s), planSet(d, {"moveTo(p4, p1); goTo(l0)", "moveTo(p4, l4); goTo(l0)",
                                             "moveTo(p4, l5); goTo(l0)"}));
  // With a payload in the gripper, no other task can start (goTo needs an empty hand).
  for (const char* t : {"unstack", "found", "build", "recover"})
    EXPECT_EQ(tasks(t, s), std::set<std::string>{}) << t;
}

TEST_F(ShippedTasks, AtTheGoalOnlyTheStrayPayloadMoves) {
  State s = towers(d, {{{"l3", {"p1", "p3"}}, {"l4", {"p2"}}}, {"p4"}, "", "l0"});
  for (const char* t : {"unstack", "found", "build", "putDown"})
    EXPECT_EQ(tasks(t, s), std::set<std::string>{}) << t;
  EXPECT_EQ(tasks("recover", s), move("p4", {"l1", "l2", "l5"}));
}

TEST_F(ShippedTasks, AGoalFormulaGivesTheSameGoalOnAsTowers) {
  State s = towers(d, {{{"l1", {"p2"}}, {"l2", {"p3"}}, {"l3", {"p1"}}}, {"p4"}, "", "l0"});
  Goal formula = Goal::fromSentence(d, parseFormula("on(p1, l3) & on(p3, p1) & on(p2, l4)", d));
  for (int t : lib.tasks())
    EXPECT_EQ(textSet(d, doProc(lib, formula, t, {}, s, Limits{})),
              textSet(d, doProc(lib, goal, t, {}, s, Limits{})))
        << lib.procs()[t].name;
}

}  // namespace
}  // namespace pegaso::golog
