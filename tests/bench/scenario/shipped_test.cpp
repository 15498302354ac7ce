// The shipped scenarios say what they promise: the paper's express pallet,
// the same with a controller whose model is wrong, a single move, and a
// large world, each goal reachable with the paper's
// tasks (docs/task-language.md: unstack, found, build) from the initial state.
#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/scenario/yaml.h"

namespace pegaso {
namespace {

ScenarioFile shipped(const std::string& name) {
  return loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

// Each payload's support by name, from towers.
using Supports = std::map<std::string, std::string>;

Supports supportsOf(const std::vector<Tower>& towers) {
  Supports on;
  for (auto& [l, stack] : towers)
    for (size_t i = 0; i < stack.size(); ++i) on[stack[i]] = i == 0 ? l : stack[i - 1];
  return on;
}

// The fewest tasks of the paper's library that reach the goal towers from
// the initial state (payloads on ground stay there), or -1.
int tasksToGoal(const Scenario& s) {
  const Supports goal = supportsOf(s.goal_towers);
  std::set<std::string> goal_bases;
  for (auto& t : s.goal_towers) goal_bases.insert(t.first);
  auto isLandmark = [&](const std::string& n) { return s.landmark(n) != nullptr; };
  auto clear = [](const Supports& on, const std::string& y) {
    for (auto& [x, sup] : on)
      if (sup == y) return false;
    return true;
  };
  auto goodTower = [&](const Supports& on, std::string x) {
    while (true) {
      auto g = goal.find(x);
      if (g == goal.end() || on.at(x) != g->second) return false;
      if (isLandmark(g->second)) return true;
      x = g->second;
    }
  };
  auto reached = [&](const Supports& on) {
    for (auto& [x, y] : goal)
      if (on.at(x) != y) return false;
    return true;
  };
  std::map<Supports, int> depth{{supportsOf(s.initial_towers), 0}};
  std::deque<Supports> queue{supportsOf(s.initial_towers)};
  while (!queue.empty()) {
    Supports on = queue.front();
    queue.pop_front();
    int d = depth[on];
    if (reached(on)) return d;
    for (auto& [x, sup] : on) {
      if (!clear(on, x)) continue;
      std::vector<std::string> targets;
      for (auto& l : s.landmarks) {
        bool unstack = !goodTower(on, x) && !goal_bases.count(l.name);
        bool found = goal.count(x) && goal.at(x) == l.name && sup != l.name;
        if (clear(on, l.name) && (unstack || found)) targets.push_back(l.name);
      }
      for (auto& [y, ysup] : on)
        if (y != x && clear(on, y) && goodTower(on, y) && goal.count(x) && goal.at(x) == y)
          targets.push_back(y);
      for (auto& t : targets) {
        Supports next = on;
        next[x] = t;
        if (depth.emplace(next, d + 1).second) queue.push_back(next);
      }
    }
  }
  return -1;
}

std::set<std::string> colours(const Scenario& s) {
  std::set<std::string> c;
  for (auto& p : s.payloads) c.insert(p.color_name);
  return c;
}

void expectCommonFacts(const Scenario& s) {
  EXPECT_FALSE(s.description.empty());
  for (auto& t : s.initial_towers) EXPECT_LE(t.second.size(), 4u) << t.first;
  for (auto& t : s.goal_towers) EXPECT_LE(t.second.size(), 4u) << t.first;
  for (auto& p : s.payloads)
    for (double h : p.halfFootprint()) EXPECT_NEAR(h, 0.025, 0.01) << p.name;
  EXPECT_EQ(s.pallet.at, (std::array<double, 2>{0.5, 0.0}));
  EXPECT_EQ(s.pallet.size, (std::array<double, 2>{0.7, 0.6}));
}

TEST(ShippedScenarios, ExpressPalletIsThePapersWorld) {
  ScenarioFile s = shipped("express_pallet");
  expectCommonFacts(s);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_GE(s.payloads.size(), 4u);
  EXPECT_LE(s.payloads.size(), 6u);
  EXPECT_EQ(colours(s), (std::set<std::string>{"red", "blue"}));
  std::set<Shape> shapes;
  for (auto& p : s.payloads) shapes.insert(p.shape);
  EXPECT_EQ(shapes, (std::set<Shape>{Shape::kBox, Shape::kCylinder}));
  EXPECT_GE(s.landmarks.size(), 5u);
  // Two bad towers: each mixes the colours.
  ASSERT_EQ(s.initial_towers.size(), 2u);
  for (auto& [l, stack] : s.initial_towers) {
    std::set<std::string> c;
    for (auto& p : stack) c.insert(s.payload(p)->color_name);
    EXPECT_EQ(c.size(), 2u) << l;
  }
  // The goal: one tower per colour, every payload in it, on landmarks free at the start.
  ASSERT_EQ(s.goal_towers.size(), 2u);
  size_t in_goal = 0;
  std::set<std::string> used;
  for (auto& [l, stack] : s.goal_towers) {
    std::set<std::string> c;
    for (auto& p : stack) c.insert(s.payload(p)->color_name);
    EXPECT_EQ(c.size(), 1u) << l;
    in_goal += stack.size();
    used.insert(l);
    for (auto& t : s.initial_towers) EXPECT_NE(t.first, l);
  }
  EXPECT_EQ(in_goal, s.payloads.size());
  // A landmark free at the start that no goal tower needs, for unstack.
  int parking = 0;
  for (auto& l : s.landmarks) {
    bool occupied = false;
    for (auto& t : s.initial_towers) occupied = occupied || t.first == l.name;
    parking += !occupied && !used.count(l.name);
  }
  EXPECT_GE(parking, 1);
  EXPECT_GT(tasksToGoal(s), 0);
}

TEST(ShippedScenarios, ExpressPalletMismatchInjectsHarderGraspsThanItBelieves) {
  const ScenarioFile pallet = shipped("express_pallet"), s = shipped("express_pallet_mismatch");
  EXPECT_FALSE(s.description.empty());
  ASSERT_TRUE(s.injection.has_value());
  ModelSpec harder = pallet.model;
  harder.grasp = {0.8, {}};  // grasps fail twice as often as believed
  EXPECT_EQ(*s.injection, harder);
  // All else is the express pallet's.
  ScenarioFile same = s;
  same.file = pallet.file;
  same.name = pallet.name;
  same.description = pallet.description;
  same.injection = pallet.injection;
  EXPECT_EQ(same, pallet);
}

TEST(ShippedScenarios, SingleIsOneMove) {
  ScenarioFile s = shipped("single");
  expectCommonFacts(s);
  ASSERT_EQ(s.payloads.size(), 1u);
  ASSERT_EQ(s.initial_towers.size(), 1u);
  ASSERT_EQ(s.goal_towers.size(), 1u);
  EXPECT_NE(s.initial_towers[0].first, s.goal_towers[0].first);
  EXPECT_EQ(tasksToGoal(s), 1);
}

TEST(ShippedScenarios, LargeHasEightPayloadsOnSixLandmarks) {
  ScenarioFile s = shipped("large");
  expectCommonFacts(s);
  EXPECT_EQ(s.payloads.size(), 8u);
  EXPECT_EQ(s.landmarks.size(), 6u);
  EXPECT_GT(tasksToGoal(s), 0);
}

// The search itself: a deadlocked world (no landmark to park on) has no way to its goal.
TEST(ShippedScenarios, ReachabilityCheckFindsDeadlocks) {
  ScenarioFile s = shipped("express_pallet");
  s.landmarks.resize(4);  // drop l5, the only free landmark that no goal tower needs
  EXPECT_EQ(tasksToGoal(s), -1);
}

}  // namespace
}  // namespace pegaso
