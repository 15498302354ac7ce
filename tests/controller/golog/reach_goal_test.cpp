// Each shipped scenario: from its initial state, taking the top-ranked safe
// instance again and again, with every action succeeding, reaches the goal
// within max_tasks.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>

#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "controller/golog/task_choice.h"
#include "tests/fixtures/paths.h"

namespace pegaso {
namespace {

class ReachGoal : public ::testing::TestWithParam<const char*> {};

TEST_P(ReachGoal, TopRankedInstancesReachTheGoal) {
  ScenarioFile sc = loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/" + GetParam());
  Domain d = Domain::fromScenario(sc);
  golog::Library lib = golog::loadLibrary(sc.tasks_path, d);
  golog::Goal goal = golog::Goal::fromScenario(d, sc);
  FailureModel model = FailureModel::fromSpec(d, sc.model);
  golog::TaskChoiceSettings settings = golog::TaskChoiceSettings::fromSpec(sc.controller);
  State s = State::initial(d, sc);
  std::vector<std::string> chosen;
  for (int task = 0; task <= sc.controller.max_tasks; ++task) {
    golog::TaskChoice c = chooseTask(lib, goal, model, Belief::known(s), settings);
    EXPECT_FALSE(c.bounded.any()) << c.bounded.describe();
    if (c.goal_reached) {
      EXPECT_TRUE(goal.holds(s));
      EXPECT_LE(task, sc.controller.max_tasks);
      return;
    }
    const golog::TaskInstance* best = c.chosen();
    ASSERT_NE(best, nullptr) << "no safe instance after " << task << " tasks in " << s.toString(d);
    chosen.push_back(best->task + ": " + toString(d, best->trace));
    s = best->ideal;
  }
  std::string log;
  for (auto& c : chosen) log += c + "\n";
  FAIL() << "no goal within " << sc.controller.max_tasks << " tasks:\n" << log;
}

INSTANTIATE_TEST_SUITE_P(Shipped, ReachGoal, ::testing::ValuesIn(fixtures::kShippedScenarios),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

TEST(ReachGoal, EveryShippedScenarioIsCovered) {
  int n = 0;
  for (auto& e : std::filesystem::directory_iterator(std::string(PEGASO_SOURCE_DIR) + "/scenarios"))
    n += e.path().extension() == ".yaml";
  EXPECT_EQ(n, std::size(fixtures::kShippedScenarios));
}

}  // namespace
}  // namespace pegaso
