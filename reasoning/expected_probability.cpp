#include "reasoning/expected_probability.h"

#include <algorithm>

#include "reasoning/state_layer.h"

namespace pegaso {

namespace {

// The last layer of the forward pass with, per distinct state, the mass of
// the leaves reaching it, how many they are, and the largest of them.
struct Forward {
  StateLayer layer;
  std::vector<double> mass, count, best;
};

Forward forward(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan) {
  Forward f;
  f.layer = initialLayer(b, [&](int w, int node) {
    if (node == static_cast<int>(f.mass.size())) {
      f.mass.push_back(0);
      f.count.push_back(0);
      f.best.push_back(0);
    }
    double p = b.worlds[w].second;
    f.mass[node] += p;
    f.count[node] += 1;
    f.best[node] = std::max(f.best[node], p);
  });
  for (const Action& a : plan) {
    std::vector<double> mass, count, best;
    StateLayer next = expandLayer(d, m, f.layer, a, [&](int from, int, const Outcome& o, int to) {
      if (to == static_cast<int>(mass.size())) {
        mass.push_back(0);
        count.push_back(0);
        best.push_back(0);
      }
      mass[to] += f.mass[from] * o.p;
      count[to] += f.count[from];
      best[to] = std::max(best[to], f.best[from] * o.p);
    });
    f.layer = std::move(next);
    f.mass = std::move(mass);
    f.count = std::move(count);
    f.best = std::move(best);
  }
  return f;
}

}  // namespace

PlanEvaluation evaluatePlan(const Domain& d, const FailureModel& m, const Belief& b,
                            const Plan& plan, const std::function<bool(const State&)>& goal,
                            const std::function<double(const State&)>& value) {
  Forward f = forward(d, m, b, plan);
  PlanEvaluation e;
  for (int i = 0; i < f.layer.size(); ++i) {
    const State& s = f.layer.state(i);
    if (goal && goal(s)) e.ep += f.mass[i];
    if (value) e.expected_value += f.mass[i] * value(s);
    e.leaves += f.count[i];
  }
  return e;
}

std::vector<std::pair<State, double>> finalStates(const Domain& d, const FailureModel& m,
                                                  const Belief& b, const Plan& plan) {
  Forward f = forward(d, m, b, plan);
  std::vector<std::pair<State, double>> out;
  for (int i = 0; i < f.layer.size(); ++i) out.emplace_back(f.layer.state(i), f.mass[i]);
  return out;
}

double optimalHistoryAccuracy(const Domain& d, const FailureModel& m, const Belief& b,
                              const Plan& plan) {
  Forward f = forward(d, m, b, plan);
  double sum = 0;
  for (double p : f.best) sum += p;
  return sum;
}

State idealOutcome(const Domain& d, const State& s, const Plan& plan) {
  State out = s;
  for (const Action& a : plan)
    if (poss(d, out, a)) progressInPlace(d, out, a);
  return out;
}

OnAtoms onAtomsOf(const Domain& d, const State& s) {
  OnAtoms atoms;
  for (int x = 0; x < d.numPayloads(); ++x)
    if (s.support(x) != State::kHeld) atoms.emplace_back(x, s.support(x));
  return atoms;
}

std::function<bool(const State&)> onAtomsGoal(OnAtoms atoms) {
  return [atoms = std::move(atoms)](const State& s) {
    for (auto& [x, y] : atoms)
      if (s.support(x) != y) return false;
    return true;
  };
}

std::function<bool(const State&)> idealGoal(const Domain& d, const State& ideal) {
  // Every payload on its ideal support, and Holding as in the ideal outcome
  // (a held payload has no On atom, so Holding pins it).
  return [atoms = onAtomsOf(d, ideal), holding = ideal.holding()](const State& s) {
    if (s.holding() != holding) return false;
    for (auto& [x, y] : atoms)
      if (s.support(x) != y) return false;
    return true;
  };
}

std::string goalText(const Domain& d, const OnAtoms& atoms, int holding) {
  std::string s;
  for (auto& [x, y] : atoms)
    s += (s.empty() ? "" : " & ") + ("on(" + d.name(x) + "," + d.name(y) + ")");
  if (holding != State::kNone) s += (s.empty() ? "" : " & ") + ("holding(" + d.name(holding) + ")");
  return s.empty() ? "true" : s;
}

}  // namespace pegaso
