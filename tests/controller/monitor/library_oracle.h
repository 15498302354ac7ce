// The oracle of the shipped library's completeness: worlds of n payloads on k
// landmarks, every arrangement of them, and a plain search over single moveTo
// moves (tests/controller/monitor/library_completeness_test.cpp).
#pragma once

#include <algorithm>
#include <deque>
#include <functional>
#include <numeric>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "controller/golog/ast.h"
#include "controller/golog/goal.h"
#include "controller/golog/parser.h"
#include "controller/golog/reachability.h"
#include "controller/golog/task_choice.h"
#include "controller/monitor/monitor.h"
#include "reasoning/domain.h"
#include "reasoning/failure_model.h"
#include "reasoning/scenario.h"
#include "reasoning/state.h"

namespace pegaso::oracle {

// A world: payloads p1..pn, landmarks l1..lk, a goal and the shipped task
// library; its failure model makes every action succeed.
struct World {
  Scenario scenario;
  Domain domain;
  golog::Library lib;
  golog::Goal goal;
  FailureModel ideal;
};

// A scenario without a goal; payload x is a sphere where round[x], else a box.
inline Scenario worldScenario(int n, int k, const std::vector<bool>& round = {}) {
  Scenario s;
  for (int x = 0; x < n; ++x) {
    PayloadSpec p;
    p.name = "p" + std::to_string(x + 1);
    bool r = x < static_cast<int>(round.size()) && round[x];
    p.shape = r ? Shape::kSphere : Shape::kBox;
    p.size = r ? std::array<double, 3>{0.025, 0, 0} : std::array<double, 3>{0.025, 0.025, 0.025};
    s.payloads.push_back(p);
  }
  for (int j = 0; j < k; ++j) s.landmarks.push_back({"l" + std::to_string(j + 1), {0.4, 0.2 * j}});
  s.tasks_path = PEGASO_SOURCE_DIR "/scenarios/tasks/express_pallet.golog";
  return s;
}

inline World makeWorld(Scenario s, const std::vector<Tower>& goal) {
  s.goal_towers = goal;
  World w;
  w.domain = Domain::fromScenario(s);
  w.lib = golog::loadLibrary(s.tasks_path, w.domain);
  w.goal = golog::Goal::fromTowers(w.domain, goal);
  ModelSpec ideal;
  ideal.goTo.p = ideal.grasp.p = ideal.moveTo.p = 1;
  w.ideal = FailureModel::fromSpec(w.domain, ideal);
  w.scenario = std::move(s);
  return w;
}

// Every goal of n payloads on k landmarks up to the payloads' names: the
// first m payloads (1 ≤ m ≤ n) in towers of every size on the landmarks.
inline std::vector<std::vector<Tower>> everyGoal(int n, int k) {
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

// Every arrangement of the payloads in towers on the landmarks (none on the
// ground, nothing held, the arm at l0) with nothing on a payload without a flat top.
inline std::vector<State> arrangements(const Domain& d) {
  const int n = d.numPayloads(), k = d.numLandmarks();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<State> out;
  std::vector<int> sizes(k, 0);
  // Every split of `order` into k consecutive towers, sizes[j] payloads on l(j+1).
  auto emit = [&] {
    State s(d);
    int i = 0;
    for (int j = 0; j < k; ++j)
      for (int h = 0; h < sizes[j]; ++h, ++i) {
        PlaceId under = h == 0 ? d.landmark(j) : order[i - 1];
        if (h > 0 && !d.flatTop(under)) return;
        s.setOn(order[i], under);
      }
    out.push_back(s);
  };
  std::function<void(int, int)> split = [&](int j, int left) {
    if (j == k - 1) {
      sizes[j] = left;
      emit();
      return;
    }
    for (int m = 0; m <= left; ++m) sizes[j] = m, split(j + 1, left - m);
  };
  do split(0, n);
  while (std::next_permutation(order.begin(), order.end()));
  return out;
}

// The payloads of goal towers whose every goal atom holds in s.
inline std::vector<char> finishedTowerPayloads(const World& w, const State& s) {
  std::vector<char> out(w.domain.numPayloads(), 0);
  for (const Tower& t : w.scenario.goal_towers) {
    PlaceId under = *w.domain.find(t.first);
    bool done = true;
    for (const std::string& name : t.second) {
      PlaceId x = *w.domain.find(name);
      done = done && s.on(x, under);
      under = x;
    }
    if (done)
      for (const std::string& name : t.second) out[*w.domain.find(name)] = 1;
  }
  return out;
}

// The plain search's moves from s: a clear payload onto a clear landmark or a
// clear payload with a flat top, never onto a payload of a finished goal tower.
inline std::vector<State> plainMoves(const World& w, const State& s) {
  const Domain& d = w.domain;
  std::vector<char> finished = finishedTowerPayloads(w, s);
  std::vector<State> out;
  for (int x = 0; x < d.numPayloads(); ++x) {
    if (!s.clear(x)) continue;
    for (PlaceId to = 0; to < d.l0(); ++to) {
      if (to == x || s.on(x, to) || !s.clear(to)) continue;
      if (d.isPayload(to) && (!d.flatTop(to) || finished[to])) continue;
      State t = s;
      t.setOn(x, to);
      out.push_back(t);
    }
  }
  return out;
}

// Whether the plain search reaches the goal from s, best first (fewest goal
// atoms unmet), within max_states distinct states; *path, when given, gets
// the states of the sequence found, start first.
enum class Plain { kReached, kUnreachable, kUnknown };
inline Plain plainSearch(const World& w, const State& start, int max_states,
                         std::vector<State>* path = nullptr) {
  auto unmet = [&](const State& s) {
    int n = 0;
    for (auto [x, y] : w.goal.onAtoms()) n += !s.on(x, y);
    return n;
  };
  using Item = std::pair<int, int>;  // unmet atoms, index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::vector<State> seen{start};
  std::vector<int> parent{-1};
  std::unordered_map<State, int, StateHash> index{{start, 0}};
  open.push({unmet(start), 0});
  while (!open.empty()) {
    auto [h, i] = open.top();
    open.pop();
    if (h == 0) {
      if (path)
        for (int n = i; n >= 0; n = parent[n]) path->insert(path->begin(), seen[n]);
      return Plain::kReached;
    }
    for (State& t : plainMoves(w, seen[i])) {
      if (index.count(t)) continue;
      if (static_cast<int>(seen.size()) >= max_states) return Plain::kUnknown;
      index.emplace(t, static_cast<int>(seen.size()));
      parent.push_back(i);
      open.push({unmet(t), static_cast<int>(seen.size())});
      seen.push_back(std::move(t));
    }
  }
  return Plain::kUnreachable;
}

// Over a closed set of states (every arrangement): those from which the plain
// search reaches the goal, by a backward search from the goal states.
inline std::vector<char> plainReachable(const World& w, const std::vector<State>& all) {
  std::unordered_map<State, int, StateHash> index;
  for (size_t i = 0; i < all.size(); ++i) index.emplace(all[i], static_cast<int>(i));
  std::vector<std::vector<int>> into(all.size());  // predecessors
  for (size_t i = 0; i < all.size(); ++i)
    for (const State& t : plainMoves(w, all[i])) into[index.at(t)].push_back(static_cast<int>(i));
  std::vector<char> reach(all.size(), 0);
  std::deque<int> todo;
  for (size_t i = 0; i < all.size(); ++i)
    if (w.goal.holds(all[i])) reach[i] = 1, todo.push_back(static_cast<int>(i));
  while (!todo.empty()) {
    int t = todo.front();
    todo.pop_front();
    for (int s : into[t])
      if (!reach[s]) reach[s] = 1, todo.push_back(s);
  }
  return reach;
}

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

}  // namespace pegaso::oracle
