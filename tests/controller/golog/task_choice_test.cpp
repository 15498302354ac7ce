// chooseTask: every executable instance with its expected progress and EP,
// ranked as docs/task-language.md says, and refused below min_safety.
#include "controller/golog/task_choice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "reasoning/expected_probability.h"
#include "tests/controller/golog/test_util.h"

namespace pegaso {
namespace {

using namespace golog::testing;

class ChooseTask : public ::testing::Test {
 protected:
  Domain d = world(4, 5);  // p1..p4, l1..l5
  golog::Library lib = golog::loadLibrary(
      std::string(PEGASO_SOURCE_DIR) + "/scenarios/tasks/express_pallet.golog", d);
  golog::Goal goal = golog::Goal::fromTowers(d, {{"l3", {"p1", "p3"}}, {"l4", {"p2"}}});
  FailureModel model = FailureModel::fromSpec(d, ModelSpec{});  // docs/theory.md's defaults
  State mixed = towers(d, {{{"l1", {"p1", "p2"}}, {"l2", {"p3"}}}, {"p4"}, "", "l0"});

  golog::TaskChoice choose(const State& s, double min_safety = 0) {
    golog::TaskChoiceSettings settings;
    settings.min_safety = min_safety;
    return chooseTask(lib, goal, model, Belief::known(s), settings);
  }
  std::string row(const golog::TaskInstance& i) { return i.task + ": " + toString(d, i.trace); }
};

TEST_F(ChooseTask, RanksByExpectedProgressThenEpThenTaskAndTraceOrder) {
  golog::TaskChoice c = choose(mixed);
  EXPECT_FALSE(c.goal_reached);
  EXPECT_FALSE(c.bounded.any());
  std::vector<std::string> rows;
  for (const auto& i : c.instances) rows.push_back(row(i));
  auto four = [&](const char* task, const char* x, const char* y) {
    std::string t = task;
    return t.append(": ").append(
        toString(d, parsePlan(d, std::string("goTo(") + x + "); grasp(" + x + "); moveTo(" + x +
                                     ", " + y + "); goTo(l0)")));
  };
  EXPECT_EQ(rows, (std::vector<std::string>{
                      four("found", "p2", "l4"),     // lays a goal base
                      four("unstack", "p2", "l5"),   // a failed grasp may shift p2 onto l4
                      four("clearWay", "p2", "l5"),  // the same trace: task order
                      four("pile", "p2", "p3"),      // so may this one's
                      four("recover", "p4", "l3"),   // the rest tie: task order, trace order

                      four("recover", "p4", "l4"),
                      four("recover", "p4", "l5"),
                  }));
  ASSERT_NE(c.chosen(), nullptr);
  EXPECT_EQ(c.chosen(), &c.instances[0]);
}

TEST_F(ChooseTask, ProgressAndEpByHand) {
  golog::TaskChoice c = choose(mixed);
  // found p2 -> l4: goTo .95, then either grasp .9 and moveTo .9, or a failed
  // grasp (.1) whose shift (.1, split over the clear l3, l4, l5) lands p2 on l4.
  double placed = 0.95 * (0.9 * 0.9 + 0.1 * 0.1 / 3);
  EXPECT_NEAR(c.instances[0].progress, placed, 1e-12);
  EXPECT_NEAR(c.instances[0].ep, placed, 1e-12);  // the same leaves reach the ideal outcome
  // unstack p2 -> l5 places p2 only through that shift.
  EXPECT_NEAR(c.instances[1].progress, 0.95 * 0.1 * 0.1 / 3, 1e-12);
  EXPECT_NEAR(c.instances[1].ep, 0.95 * 0.9 * 0.9 + 0.95 * 0.1 * 0.1 / 3, 1e-12);
  EXPECT_NEAR(c.instances[2].progress, c.instances[1].progress, 1e-12);
  EXPECT_EQ(c.instances[4].progress, 0);
  EXPECT_EQ(c.instances[4].ep, c.instances[5].ep);
  EXPECT_TRUE(c.instances[1].ideal.on(id(d, "p2"), id(d, "l5")));
}

TEST_F(ChooseTask, MinSafetyRefusesButStillLists) {
  golog::TaskChoice strict = choose(mixed, 0.9);
  EXPECT_EQ(strict.instances.size(), 7u);
  for (const auto& i : strict.instances) EXPECT_FALSE(i.safe);
  EXPECT_EQ(strict.chosen(), nullptr);
  golog::TaskChoice loose = choose(mixed, 0.75);
  for (const auto& i : loose.instances) EXPECT_TRUE(i.safe);
}

TEST_F(ChooseTask, NothingRunsAtTheGoal) {
  golog::TaskChoice c =
      choose(towers(d, {{{"l3", {"p1", "p3"}}, {"l4", {"p2"}}}, {"p4"}, "", "l0"}));
  EXPECT_TRUE(c.goal_reached);
  EXPECT_TRUE(c.instances.empty());
  EXPECT_EQ(c.chosen(), nullptr);
}

TEST_F(ChooseTask, TracesComeFromTheMostProbableWorld) {
  State other = towers(d, {{{"l3", {"p1"}}, {"l2", {"p3"}}, {"l1", {"p2"}}}, {"p4"}, "", "l0"});
  Belief b = Belief::weighted({{mixed, 0.3}, {other, 0.7}});
  EXPECT_EQ(golog::believedState(b), other);
  golog::TaskChoice c = chooseTask(lib, goal, model, b, {});
  // build p3 -> p1 is executable in the believed world only (in the other, p2
  // covers p1): its trace is listed, and its progress counts both worlds.
  std::string build =
      "build: " + toString(d, parsePlan(d, "goTo(p3); grasp(p3); moveTo(p3, p1); goTo(l0)"));
  auto it = std::find_if(c.instances.begin(), c.instances.end(),
                         [&](const auto& i) { return row(i) == build; });
  ASSERT_NE(it, c.instances.end());
  golog::TaskChoice alone = chooseTask(lib, goal, model, Belief::known(other), {});
  auto solo = std::find_if(alone.instances.begin(), alone.instances.end(),
                           [&](const auto& i) { return row(i) == build; });
  ASSERT_NE(solo, alone.instances.end());
  EXPECT_LT(it->ep, solo->ep);
  EXPECT_NEAR(it->ep, 0.7 * solo->ep, 1e-12);  // impossible in the other world
}

TEST_F(ChooseTask, AWorldWhereTheTraceIsNotExecutableCountsAsAFailure) {
  // p2 already held: found's goTo(p2) and grasp(p2) are impossible there,
  // though its moveTo(p2, l4) alone would reach the ideal outcome.
  State held = towers(d, {{{"l1", {"p1"}}, {"l2", {"p3"}}}, {"p4"}, "p2", "p2"});
  Belief b = Belief::weighted({{mixed, 0.6}, {held, 0.4}});
  std::string found =
      "found: " + toString(d, parsePlan(d, "goTo(p2); grasp(p2); moveTo(p2, l4); goTo(l0)"));
  auto find = [&](const golog::TaskChoice& c) {
    auto it = std::find_if(c.instances.begin(), c.instances.end(),
                           [&](const auto& i) { return row(i) == found; });
    if (it == c.instances.end()) throw std::logic_error("found is not listed");
    return *it;
  };
  const golog::TaskInstance both = find(chooseTask(lib, goal, model, b, {}));
  const golog::TaskInstance alone = find(choose(mixed));
  EXPECT_NEAR(both.ep, 0.6 * alone.ep, 1e-12);
  // Counted as the event tree has it, the held world would add its moveTo's success.
  const double tree = evaluatePlan(d, model, b, both.trace, idealGoal(d, both.ideal)).ep;
  EXPECT_GT(tree, both.ep + 0.3);
}

TEST_F(ChooseTask, WellPlacedCountsGoodTowers) {
  EXPECT_EQ(wellPlaced(lib, goal, mixed), 0);
  EXPECT_EQ(wellPlaced(lib, goal, towers(d, {{{"l3", {"p1", "p3"}}}, {"p2", "p4"}, "", "l0"})), 2);
  // A library without goodTower gets docs/task-language.md's definition.
  golog::Library bare = golog::parseLibrary("proc park() goTo(l0) end", d, "bare");
  EXPECT_EQ(wellPlaced(bare, goal, towers(d, {{{"l3", {"p1", "p3"}}}, {"p2", "p4"}, "", "l0"})), 2);
}

}  // namespace
}  // namespace pegaso
