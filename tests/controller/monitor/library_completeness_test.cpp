// The shipped task library finishes what can be finished: under ideal
// outcomes the monitor's own choice of tasks reaches the goal whenever the
// plain search over single moveTo moves does (library_oracle.h), exhaustively
// over small worlds (random larger ones: library_moves_test.cpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "controller/golog/reachability.h"
#include "library_oracle.h"

namespace pegaso {
namespace {

using oracle::World;

std::string goalText(const std::vector<Tower>& goal) {
  std::string s;
  for (auto& [l, stack] : goal) {
    s += (s.empty() ? "" : ", ") + l + ": [";
    for (size_t i = 0; i < stack.size(); ++i) s += (i ? ", " : "") + stack[i];
    s += "]";
  }
  return s;
}

struct Tally {
  long cases = 0, reachable = 0, reached = 0, longest = 0, bfs = 0, loops = 0;
  std::vector<std::string> failures;
};

void exhaust(int n, int k, Tally* t) {
  const Scenario s = oracle::worldScenario(n, k);
  for (const auto& goal : oracle::everyGoal(n, k)) {
    World w = oracle::makeWorld(s, goal);
    std::vector<State> all = oracle::arrangements(w.domain);
    std::vector<char> reach = oracle::plainReachable(w, all);
    oracle::Greedy g(w, 4 * n + 8);
    for (size_t i = 0; i < all.size(); ++i) {
      ++t->cases;
      if (!reach[i]) continue;
      ++t->reachable;
      int tasks = g.tasksToGoal(all[i]);
      if (tasks >= 0) {
        ++t->reached;
        t->longest = std::max<long>(t->longest, tasks);
      } else {
        golog::ReachLimits lim;
        lim.max_tasks = 4 * n + 8;
        t->bfs += golog::searchGoal(w.lib, w.goal, all[i], lim).verdict == golog::Reach::kReached;
        if (t->failures.size() < 5)
          t->failures.push_back("goal " + goalText(goal) + ": " + g.trail(all[i]));
      }
    }
    t->loops += g.loops_;
  }
}

// Runs every goal and arrangement of n payloads on k landmarks; the monitor
// never loops, reaches the goal wherever the library's tasks can, and so in
// every case the plain search reaches.
Tally expectReached(int n, int k) {
  Tally t;
  exhaust(n, k, &t);
  std::printf(
      "%d payloads, %d landmarks: %ld cases, %ld reachable, %ld reached (%ld more by some"
      " sequence of tasks), longest %ld tasks\n",
      n, k, t.cases, t.reachable, t.reached, t.bfs, t.longest);
  EXPECT_EQ(t.loops, 0) << n << " payloads on " << k << " landmarks";
  // The monitor goes toward the goal: wherever some sequence of the library's
  // tasks reaches it, its own choice does.
  EXPECT_EQ(t.bfs, 0) << n << " payloads on " << k << " landmarks";
  EXPECT_EQ(t.reached, t.reachable) << n << " payloads on " << k << " landmarks: first failures:\n"
                                    << testing::PrintToString(t.failures);
  return t;
}

// Where the plain search has room: up to 2 payloads on 3 landmarks, 3 on 4.
TEST(LibraryCompleteness, EveryArrangementWithRoomIsReached) {
  for (int n = 1; n <= 2; ++n) expectReached(n, 3);
  for (int n = 1; n <= 3; ++n) expectReached(n, 4);
}

// Tighter worlds, where a goal may need a payload parked on a place another goal
// tower needs, which only the fallback task `shift` does (docs/task-language.md).
TEST(LibraryCompleteness, TightArrangementsAreReachedToo) {
  expectReached(3, 3);
  expectReached(4, 3);
  expectReached(4, 4);
}

}  // namespace
}  // namespace pegaso
