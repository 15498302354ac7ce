// The shipped task library can make every move the plain search makes
// (library_oracle.h): so wherever that search reaches the goal, some sequence
// of the library's tasks does, by the same moves. Exhaustively over every
// arrangement of up to 5 payloads on 3 and 4 landmarks, and along the plain
// search's own sequences in random worlds of 8 payloads on 3 to 7 landmarks,
// where the monitor's choice is measured too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <unordered_set>

#include "library_oracle.h"

namespace pegaso {
namespace {

using oracle::World;

// The ideal outcomes of every instance of every task of the library from s.
std::unordered_set<State, StateHash> librarySteps(const World& w, const State& s) {
  std::unordered_set<State, StateHash> out;
  for (int proc : w.lib.tasks())
    for (golog::Trace& tr : golog::doProc(w.lib, w.goal, proc, {}, s, golog::Limits{}).traces)
      out.insert(std::move(tr.final));
  return out;
}

// The plain moves from s that no task of the library makes, as text.
std::vector<std::string> missingMoves(const World& w, const State& s) {
  std::unordered_set<State, StateHash> steps = librarySteps(w, s);
  std::vector<std::string> out;
  for (const State& t : oracle::plainMoves(w, s))
    if (!steps.count(t))
      out.push_back(golog::towersText(w.domain, s) + " -> " + golog::towersText(w.domain, t));
  return out;
}

// A goal with its towers on l1, l2, … in order of non-increasing height: the
// library's tasks range over every landmark alike, so these stand for every
// goal up to the landmarks' names.
bool canonical(const std::vector<Tower>& goal) {
  for (size_t i = 0; i < goal.size(); ++i) {
    if (goal[i].first != "l" + std::to_string(i + 1)) return false;
    if (i > 0 && goal[i].second.size() > goal[i - 1].second.size()) return false;
  }
  return true;
}

TEST(LibraryMoves, EveryPlainMoveOfUpToFivePayloadsIsATask) {
  for (int k = 3; k <= 4; ++k)
    for (int n = 1; n <= 5; ++n) {
      const Scenario s = oracle::worldScenario(n, k);
      long states = 0, moves = 0, goals = 0;
      std::vector<std::string> missing;
      for (const auto& goal : oracle::everyGoal(n, k)) {
        if (!canonical(goal)) continue;
        ++goals;
        World w = oracle::makeWorld(s, goal);
        for (const State& a : oracle::arrangements(w.domain)) {
          ++states;
          moves += static_cast<long>(oracle::plainMoves(w, a).size());
          for (std::string& m : missingMoves(w, a))
            if (missing.size() < 5) missing.push_back(std::move(m));
        }
      }
      std::printf("%d payloads, %d landmarks: %ld goals, %ld states, %ld plain moves\n", n, k,
                  goals, states, moves);
      EXPECT_GT(moves, 0);
      EXPECT_TRUE(missing.empty()) << n << " payloads on " << k << " landmarks\n"
                                   << testing::PrintToString(missing);
    }
}

// A random arrangement of the payloads on the landmarks, boxes only.
State randomArrangement(const Domain& d, std::mt19937& rng) {
  std::vector<int> order(d.numPayloads());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<PlaceId> top(d.numLandmarks());
  for (int j = 0; j < d.numLandmarks(); ++j) top[j] = d.landmark(j);
  State s(d);
  std::uniform_int_distribution<int> pick(0, d.numLandmarks() - 1);
  for (int x : order) {
    int j = pick(rng);
    s.setOn(x, top[j]);
    top[j] = x;
  }
  return s;
}

// A random goal: m of the payloads (2 ≤ m ≤ n) in towers on random landmarks.
std::vector<Tower> randomGoal(const Domain& d, std::mt19937& rng) {
  State g = randomArrangement(d, rng);
  int m = std::uniform_int_distribution<int>(2, d.numPayloads())(rng);
  std::vector<Tower> goal;
  int kept = 0;
  for (auto& [l, stack] : g.toTowers(d).towers) {
    if (stack.empty() || kept >= m) continue;
    stack.resize(std::min<size_t>(stack.size(), m - kept));
    kept += static_cast<int>(stack.size());
    goal.push_back({l, stack});
  }
  return goal;
}

TEST(LibraryMoves, RandomWorldsOfEightPayloads) {
  std::mt19937 rng(2026);
  const int n = 8, max_tasks = 4 * n + 8;
  long worlds = 0, unknown = 0, plain_reached = 0, library_path = 0, monitor_reached = 0, tasks = 0;
  std::vector<std::string> missing, stopped;
  for (int k = 3; k <= 7; ++k)
    for (int trial = 0; trial < 8; ++trial) {
      const Scenario s = oracle::worldScenario(n, k);
      Domain d = Domain::fromScenario(s);
      std::vector<Tower> goal = randomGoal(d, rng);
      World w = oracle::makeWorld(s, goal);
      State start = randomArrangement(w.domain, rng);
      ++worlds;
      std::vector<State> path;
      oracle::Plain p = oracle::plainSearch(w, start, 200000, &path);
      unknown += p == oracle::Plain::kUnknown;
      if (p != oracle::Plain::kReached) continue;
      ++plain_reached;
      // The library makes each of the plain search's moves: it reaches the goal.
      bool all = true;
      for (size_t i = 0; i + 1 < path.size(); ++i)
        if (!librarySteps(w, path[i]).count(path[i + 1])) {
          all = false;
          if (missing.size() < 5)
            missing.push_back(golog::towersText(w.domain, path[i]) + " -> " +
                              golog::towersText(w.domain, path[i + 1]));
        }
      library_path += all;
      // And the monitor's own choice, every action succeeding.
      oracle::Greedy g(w, max_tasks);
      int t = g.tasksToGoal(start);
      if (t >= 0)
        ++monitor_reached, tasks += t;
      else if (stopped.size() < 3)
        stopped.push_back(std::to_string(k) + " landmarks: " + g.trail(start));
    }
  std::printf(
      "8 payloads on 3-7 landmarks: %ld worlds, %ld reached by the plain search (%ld past its"
      " budget), the library's tasks make every move of %ld, the monitor reaches %ld (%.1f tasks"
      " on average)\n",
      worlds, plain_reached, unknown, library_path, monitor_reached,
      monitor_reached ? double(tasks) / monitor_reached : 0.0);
  EXPECT_GE(plain_reached, 32);
  EXPECT_EQ(plain_reached + unknown, worlds) << "no world is without a way to its goal";
  EXPECT_EQ(library_path, plain_reached) << testing::PrintToString(missing);
  // The monitor's own choice, measured: past the breadth-first search's budget
  // its best-first step can lead it round in a cycle (docs/task-language.md).
  EXPECT_GE(monitor_reached, 0.85 * plain_reached) << testing::PrintToString(stopped);
}

}  // namespace
}  // namespace pegaso
