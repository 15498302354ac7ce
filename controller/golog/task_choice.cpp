#include "controller/golog/task_choice.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "controller/golog/eval.h"
#include "controller/golog/parser.h"
#include "controller/golog/reachability.h"
#include "reasoning/action.h"
#include "reasoning/expected_probability.h"

namespace pegaso::golog {

namespace {

// docs/task-language.md's goodTower, for a library that does not define it.
constexpr const char* kGoodTower =
    "pred goodTower(x) := (exists l in Land: on(x, l) & goalOn(x, l))\n"
    "                   | (exists y in Payload: on(x, y) & goalOn(x, y) & goodTower(y)).\n";

// The library that defines goodTower/1: lib, or the prelude kept in *holder.
const golog::Library& goodTowerLibrary(const golog::Library& lib,
                                       std::optional<golog::Library>* holder) {
  int p = lib.findPred("goodTower");
  if (p >= 0 && lib.preds()[p].params.size() == 1) return lib;
  holder->emplace(golog::parseLibrary(kGoodTower, lib.domain(), "<goodTower>"));
  return **holder;
}

int countGood(const golog::Library& lib, const golog::Goal& goal, const State& s) {
  golog::Evaluator ev(lib.domain(), &lib, &goal);
  ev.setState(s);
  int pred = lib.findPred("goodTower");
  int n = 0;
  for (PlaceId x = 0; x < lib.domain().numPayloads(); ++x) n += ev.callPred(pred, &x);
  return n;
}

// The worlds of b in which every action of the trace is possible on its way
// when all succeed; in the others the instance counts as failed
// (docs/theory.md, "The closed loop"). Their weights are not rescaled.
Belief executableWorlds(const Domain& d, const Belief& b, const Plan& trace) {
  Belief out;
  for (const auto& [w, p] : b.worlds) {
    State s = w;
    bool possible = true;
    for (size_t i = 0; i < trace.size() && possible; ++i)
      if ((possible = poss(d, s, trace[i]))) progressInPlace(d, s, trace[i]);
    if (possible) out.worlds.emplace_back(w, p);
  }
  return out;
}

// A ranking key: values within 1e-9 of each other fall on the same integer.
long long key(double v) { return std::llround(v * 1e9); }

}  // namespace

const TaskInstance* TaskChoice::chosen() const {
  for (const auto& i : instances)
    if (i.safe) return &i;
  return nullptr;
}

TaskChoiceSettings TaskChoiceSettings::fromSpec(const ControllerSpec& c) {
  TaskChoiceSettings s;
  s.limits = golog::Limits::fromSpec(c);
  s.min_safety = c.min_safety;
  s.max_tasks = c.max_tasks;
  return s;
}

const State& believedState(const Belief& b) {
  if (b.worlds.empty()) throw std::invalid_argument("believedState: an empty belief");
  auto best = b.worlds.begin();
  for (auto it = b.worlds.begin(); it != b.worlds.end(); ++it)
    if (it->second > best->second) best = it;
  return best->first;
}

int wellPlaced(const golog::Library& lib, const golog::Goal& goal, const State& s) {
  std::optional<golog::Library> prelude;
  return countGood(goodTowerLibrary(lib, &prelude), goal, s);
}

TaskChoice chooseTask(const golog::Library& lib, const golog::Goal& goal, const FailureModel& model,
                      const Belief& belief, const TaskChoiceSettings& settings,
                      const golog::FindPath& find_path) {
  const Domain& d = lib.domain();
  const State& s = believedState(belief);
  TaskChoice out;
  if (goal.holds(s)) {
    out.goal_reached = true;
    return out;
  }
  // The progress of a leaf: its well-placed payloads.
  std::optional<golog::Library> prelude;
  const golog::Library& value_lib = goodTowerLibrary(lib, &prelude);
  auto value = [&](const State& leaf) { return double(countGood(value_lib, goal, leaf)); };

  std::vector<int> tasks = lib.tasks();
  auto evaluate = [&](bool fallback) {
    for (size_t t = 0; t < tasks.size(); ++t) {
      if (lib.procs()[tasks[t]].fallback != fallback) continue;
      golog::Traces traces = golog::doProc(lib, goal, tasks[t], {}, s, settings.limits, find_path);
      out.bounded |= traces.bounded;
      for (size_t i = 0; i < traces.traces.size(); ++i) {
        TaskInstance inst;
        inst.task = lib.procs()[tasks[t]].name;
        inst.task_order = static_cast<int>(t);
        inst.trace_order = static_cast<int>(i);
        inst.trace = std::move(traces.traces[i].actions);
        inst.ideal = std::move(traces.traces[i].final);
        PlanEvaluation e =
            evaluatePlan(d, model, belief, inst.trace, idealGoal(d, inst.ideal), value);
        inst.progress = e.expected_value;
        inst.ep = e.ep;
        if (belief.worlds.size() > 1) {
          const Belief possible = executableWorlds(d, belief, inst.trace);
          inst.ep = possible.worlds.empty()
                        ? 0
                        : evaluatePlan(d, model, possible, inst.trace, idealGoal(d, inst.ideal)).ep;
        }
        inst.safe = inst.ep >= settings.min_safety;
        out.instances.push_back(std::move(inst));
      }
    }
  };
  golog::ReachLimits reach;
  reach.max_tasks = settings.max_tasks;
  reach.max_states = settings.reach_states;
  reach.limits = settings.limits;
  // The fallback tasks join only where the others are proven unable to go on
  // toward the goal within max_tasks, and then lead back to where they can.
  reach.fallbacks = false;
  evaluate(false);
  bool gave_up = false;
  std::vector<State> steps = golog::shortestFirstSteps(lib, goal, s, reach, &gave_up);
  reach.fallbacks = true;
  if (steps.empty() && !gave_up && lib.hasFallbacks()) {
    evaluate(true);
    steps = golog::stepsOutOfTheFallbacks(lib, goal, s, reach);
  }
  std::stable_sort(out.instances.begin(), out.instances.end(), [](const auto& a, const auto& b) {
    if (key(a.progress) != key(b.progress)) return key(a.progress) > key(b.progress);
    if (key(a.ep) != key(b.ep)) return key(a.ep) > key(b.ep);
    if (a.task_order != b.task_order) return a.task_order < b.task_order;
    return a.trace_order < b.trace_order;
  });
  auto grounded = [&](const State& x) {
    int n = 0;
    for (int p = 0; p < d.numPayloads(); ++p) n += x.badPosition(d, p);
    return n;
  };
  const int bad = grounded(s);
  for (TaskInstance& i : out.instances) {
    i.toward_goal = std::find(steps.begin(), steps.end(), i.ideal) != steps.end();
    if (bad > 0 && !i.toward_goal && grounded(i.ideal) < bad)
      i.keeps_goal =
          golog::searchGoal(lib, goal, i.ideal, reach).verdict != golog::Reach::kUnreachable;
  }
  return out;
}

}  // namespace pegaso::golog
