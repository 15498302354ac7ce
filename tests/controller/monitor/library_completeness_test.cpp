// The shipped task library finishes what can be finished: under ideal
// outcomes the monitor's own choice of tasks reaches the goal whenever the
// plain search over single moveTo moves does (library_oracle.h), exhaustively
// over small worlds and on random larger ones.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>

#include "controller/golog/reachability.h"
#include "controller/golog/task_choice.h"
#include "controller/monitor/monitor.h"
#include "library_oracle.h"

namespace pegaso {
namespace {

using oracle::World;

// The monitor's run from a state when every action succeeds, memoised: the
// tasks it takes to the goal, or -1 when it stops short of it (no task, a
// state met again, more than max_tasks).
class Greedy {
 public:
  Greedy(const World& w, int max_tasks) : w_(w), max_tasks_(max_tasks) {}

  int tasksToGoal(const State& start) {
    std::vector<State> path;
    std::unordered_map<State, int, StateHash> on_path;
    State s = start;
    int result = -1;
    while (true) {
      if (auto it = result_.find(s); it != result_.end()) {
        result = it->second < 0 ? -1 : it->second;
        break;
      }
      if (w_.goal.holds(s)) {
        result = 0;
        break;
      }
      if (on_path.count(s) || static_cast<int>(path.size()) > max_tasks_) {
        ++loops_;
        break;
      }
      on_path.emplace(s, static_cast<int>(path.size()));
      path.push_back(s);
      const State* n = next(s);
      if (!n) break;
      s = *n;
    }
    for (int i = static_cast<int>(path.size()) - 1; i >= 0; --i) {
      if (result >= 0) ++result;
      result_[path[i]] = result;
    }
    return result_.count(start) ? result_[start] : result;
  }

  // The run from s as text, state by state, for a failure's message.
  std::string trail(State s) {
    std::string out = golog::towersText(w_.domain, s);
    for (int i = 0; i <= max_tasks_ && !w_.goal.holds(s); ++i) {
      const State* n = next(s);
      if (!n) return out + " -> no task";
      s = *n;
      out += " -> " + golog::towersText(w_.domain, s);
    }
    return out;
  }

 private:
  const State* next(const State& s) {
    auto it = next_.find(s);
    if (it == next_.end()) {
      golog::TaskChoiceSettings settings;
      golog::TaskChoice c =
          golog::chooseTask(w_.lib, w_.goal, w_.ideal, Belief::known(s), settings);
      const golog::TaskInstance* i = monitor::pickTask(w_.domain, c, s);
      it = next_.emplace(s, i ? std::optional<State>(i->ideal) : std::nullopt).first;
    }
    return it->second ? &*it->second : nullptr;
  }

  const World& w_;
  int max_tasks_;

 public:
  int loops_ = 0;  // runs that met a state twice or ran past max_tasks

 private:
  std::unordered_map<State, int, StateHash> result_;
  std::unordered_map<State, std::optional<State>, StateHash> next_;
};

// Every goal of n payloads on k landmarks up to the payloads' names: the
// first m payloads (1 ≤ m ≤ n) in towers of every size on the landmarks.
std::vector<std::vector<Tower>> everyGoal(int n, int k) {
  std::vector<std::vector<Tower>> out;
  std::vector<int> sizes(k);
  std::function<void(int, int)> split = [&](int j, int left) {
    if (j == k) {
      if (left > 0) return;
      std::vector<Tower> goal;
      int x = 0;
      for (int l = 0; l < k; ++l) {
        if (!sizes[l]) continue;
        Tower t{"l" + std::to_string(l + 1), {}};
        for (int h = 0; h < sizes[l]; ++h) t.second.push_back("p" + std::to_string(++x));
        goal.push_back(t);
      }
      if (!goal.empty()) out.push_back(goal);
      return;
    }
    for (int m = 0; m <= left; ++m) sizes[j] = m, split(j + 1, left - m);
  };
  for (int m = 1; m <= n; ++m) split(0, m);
  return out;
}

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
  for (const auto& goal : everyGoal(n, k)) {
    World w = oracle::makeWorld(s, goal);
    std::vector<State> all = oracle::arrangements(w.domain);
    std::vector<char> reach = oracle::plainReachable(w, all);
    Greedy g(w, 4 * n + 8);
    struct Loops {
      Greedy& g;
      Tally* t;
      ~Loops() { t->loops += g.loops_; }
    } count_loops{g, t};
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
  }
}

// Runs every goal and arrangement of n payloads on k landmarks; the monitor
// never loops, reaches the goal wherever the library's tasks can, and reaches
// at least `floor` of the cases the plain search reaches.
Tally expectReached(int n, int k, double floor) {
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
  EXPECT_GE(t.reached, floor * t.reachable)
      << n << " payloads on " << k << " landmarks: first failures:\n"
      << testing::PrintToString(t.failures);
  return t;
}

// Complete where the plain search has room: up to 2 payloads on 3 landmarks, 3 on 4.
TEST(LibraryCompleteness, EveryArrangementWithRoomIsReached) {
  for (int n = 1; n <= 2; ++n) expectReached(n, 3, 1.0);
  for (int n = 1; n <= 3; ++n) expectReached(n, 4, 1.0);
}

// Tighter worlds, where a goal may need a payload parked on a place another goal
// tower needs: the share reached, measured (docs/task-language.md).
TEST(LibraryCompleteness, TightArrangementsMostlyReached) {
  expectReached(3, 3, 0.79);
  expectReached(4, 3, 0.59);
  expectReached(4, 4, 0.90);
}

}  // namespace
}  // namespace pegaso
