#include "controller/golog/reachability.h"

#include <deque>
#include <unordered_map>

#include "controller/golog/task_choice.h"

namespace pegaso::golog {

namespace {

// The tasks a search uses: the library's, less its fallbacks unless allowed.
std::vector<int> searchedTasks(const Library& lib, bool fallbacks) {
  std::vector<int> out;
  for (int proc : lib.tasks())
    if (fallbacks || !lib.procs()[proc].fallback) out.push_back(proc);
  return out;
}

// A state met by the search: how it was reached (its parent's index, -1 for
// the start) and its depth in tasks.
struct Node {
  State state;
  int parent = -1;
  int depth = 0;
  IdealTask via;
};

bool parkingLeft(const Domain& d, const Goal& goal, const State& s) {
  for (int j = 0; j < d.numLandmarks(); ++j) {
    PlaceId l = d.landmark(j);
    bool base = false;
    for (int y = 0; y < d.numPayloads(); ++y) base = base || goal.goalOn(y, l);
    if (!base && s.clear(l)) return true;
  }
  return false;
}

std::string deadEndWhy(const Domain& d, const Goal& goal, const State& s) {
  if (s.holding() != State::kNone) return "no task of the library puts down " + d.name(s.holding());
  if (!parkingLeft(d, goal, s)) return "no clear landmark that no goal tower needs, to park on";
  return "no task of the library applies there";
}

class Search {
 public:
  Search(const Library& lib, const Goal& goal, const ReachLimits& limits)
      : lib_(lib), goal_(goal), limits_(limits), tasks_(searchedTasks(lib, limits.fallbacks)) {}

  Reachability run(const State& initial) {
    add(initial, -1, {});
    for (size_t next = 0; next < nodes_.size(); ++next) {
      if (goal_.holds(nodes_[next].state)) return reached(static_cast<int>(next));
      if (nodes_[next].depth == limits_.max_tasks) {
        cut_ = true;
        continue;
      }
      if (!expand(static_cast<int>(next))) return base(Reach::kUnproven);
    }
    return stuck();
  }

 private:
  // Adds the successors of node i; false once max_states is passed.
  bool expand(int i) {
    bool any = false;
    for (int proc : tasks_) {
      const std::string& name = lib_.procs()[proc].name;
      Traces t = doProc(lib_, goal_, proc, {}, nodes_[i].state, limits_.limits);
      for (Trace& tr : t.traces) {
        any = true;
        add(tr.final, i, IdealTask{name, std::move(tr.actions), tr.final});
        if (static_cast<int>(nodes_.size()) > limits_.max_states) return false;
      }
    }
    if (!any) dead_ends_.push_back(i);
    return true;
  }

  void add(const State& s, int parent, IdealTask via) {
    if (index_.count(s)) return;
    index_.emplace(s, static_cast<int>(nodes_.size()));
    int depth = parent < 0 ? 0 : nodes_[parent].depth + 1;
    nodes_.push_back(Node{s, parent, depth, std::move(via)});
  }

  Reachability base(Reach v) const {
    Reachability r;
    r.verdict = v;
    r.states = static_cast<int>(nodes_.size());
    return r;
  }

  Reachability reached(int i) const {
    Reachability r = base(Reach::kReached);
    for (int n = i; nodes_[n].parent >= 0; n = nodes_[n].parent)
      r.tasks.insert(r.tasks.begin(), nodes_[n].via);
    return r;
  }

  // The state nearest the goal, dead ends first (where the library stops).
  Reachability stuck() const {
    Reachability r = base(cut_ ? Reach::kTooLong : Reach::kUnreachable);
    const std::vector<int>& pool = dead_ends_.empty() ? all() : dead_ends_;
    int best = pool.front(), best_good = -1;
    for (int i : pool) {
      int good = wellPlaced(lib_, goal_, nodes_[i].state);
      if (good > best_good) best = i, best_good = good;
    }
    r.nearest = nodes_[best].state;
    const Domain& d = lib_.domain();
    if (cut_)
      r.why = "no sequence of at most " + std::to_string(limits_.max_tasks) +
              (limits_.max_tasks == 1 ? " task" : " tasks") + " (controller.max_tasks) reaches it";
    else if (!dead_ends_.empty())
      r.why = deadEndWhy(d, goal_, r.nearest);
    else
      r.why = "the library's tasks only lead back among the " + std::to_string(nodes_.size()) +
              " states already met";
    return r;
  }

  std::vector<int> all() const {
    std::vector<int> v(nodes_.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<int>(i);
    return v;
  }

  const Library& lib_;
  const Goal& goal_;
  ReachLimits limits_;
  std::vector<int> tasks_;
  std::vector<Node> nodes_;
  std::unordered_map<State, int, StateHash> index_;
  std::vector<int> dead_ends_;
  bool cut_ = false;
};

}  // namespace

Reachability searchGoal(const Library& lib, const Goal& goal, const State& initial,
                        const ReachLimits& limits) {
  if (!limits.fallbacks || !lib.hasFallbacks()) return Search(lib, goal, limits).run(initial);
  ReachLimits first = limits;
  first.fallbacks = false;
  Reachability r = Search(lib, goal, first).run(initial);
  if (r.verdict == Reach::kReached) return r;
  r = Search(lib, goal, limits).run(initial);
  r.with_fallbacks = true;
  return r;
}

std::vector<State> shortestFirstSteps(const Library& lib, const Goal& goal, const State& initial,
                                      const ReachLimits& limits, bool* gave_up) {
  if (gave_up) *gave_up = false;
  if (goal.holds(initial)) return {};
  // Breadth first, every parent of each state at the depth before it kept.
  std::vector<State> states{initial};
  std::vector<std::vector<int>> parents{{}};
  std::vector<int> depth{0};
  std::unordered_map<State, int, StateHash> index{{initial, 0}};
  std::vector<int> level{0}, goals;
  const std::vector<int> tasks = searchedTasks(lib, limits.fallbacks);
  bool over = false;
  for (int d = 0; goals.empty() && !over && !level.empty() && d < limits.max_tasks; ++d) {
    std::vector<int> next;
    for (int i : level)
      for (int proc : tasks) {
        if (over) break;
        for (Trace& tr : doProc(lib, goal, proc, {}, states[i], limits.limits).traces) {
          if (over) break;
          auto [it, added] = index.emplace(tr.final, static_cast<int>(states.size()));
          if (added) {
            states.push_back(std::move(tr.final));
            parents.push_back({i});
            depth.push_back(d + 1);
            next.push_back(it->second);
            if (goal.holds(states.back())) goals.push_back(it->second);
            over = static_cast<int>(states.size()) > limits.max_states;
          } else if (depth[it->second] == d + 1) {
            parents[it->second].push_back(i);
          }
        }
      }
    level = std::move(next);
  }
  if (gave_up) *gave_up = over;
  if (over) return {};
  // Back from the goal states to the first steps.
  std::vector<char> on_path(states.size(), 0);
  std::vector<int> todo = goals;
  std::vector<State> out;
  while (!todo.empty()) {
    int n = todo.back();
    todo.pop_back();
    if (on_path[n]) continue;
    on_path[n] = 1;
    if (depth[n] == 1) out.push_back(states[n]);
    for (int p : parents[n]) todo.push_back(p);
  }
  return out;
}

std::vector<State> stepsOutOfTheFallbacks(const Library& lib, const Goal& goal,
                                          const State& initial, const ReachLimits& limits) {
  ReachLimits others = limits;
  others.fallbacks = false;
  auto goesOn = [&](const State& x) {
    return goal.holds(x) || !shortestFirstSteps(lib, goal, x, others).empty();
  };
  // Breadth first over every task, the first step toward each state kept.
  std::vector<State> states{initial};
  std::vector<int> first{-1}, depth{0};
  std::unordered_map<State, int, StateHash> index{{initial, 0}};
  const std::vector<int> tasks = lib.tasks();
  for (size_t i = 0; i < states.size(); ++i) {
    if (depth[i] >= limits.max_tasks) break;
    for (int proc : tasks)
      for (Trace& tr : doProc(lib, goal, proc, {}, states[i], limits.limits).traces) {
        auto [it, added] = index.emplace(tr.final, static_cast<int>(states.size()));
        if (!added) continue;
        const int n = it->second;
        states.push_back(std::move(tr.final));
        first.push_back(i == 0 ? n : first[i]);
        depth.push_back(depth[i] + 1);
        if (goesOn(states[n])) return {states[first[n]]};
        if (n > limits.max_states) return {};
      }
  }
  return {};
}

std::string towersText(const Domain& d, const State& s) {
  Towers t = s.toTowers(d);
  auto list = [](const std::vector<std::string>& v) {
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
    return out + "]";
  };
  std::string out;
  for (auto& [l, stack] : t.towers)
    if (!stack.empty()) out += (out.empty() ? "" : ", ") + l + ": " + list(stack);
  if (!t.ground.empty())
    out += (out.empty() ? "" : ", ") + std::string("ground: ") + list(t.ground);
  if (!t.holding.empty()) out += (out.empty() ? "" : ", ") + std::string("holding: ") + t.holding;
  return out.empty() ? "nothing on the pallet" : out;
}

}  // namespace pegaso::golog
