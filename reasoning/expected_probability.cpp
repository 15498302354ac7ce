#include "reasoning/expected_probability.h"

#include <algorithm>

#include "reasoning/state_layer.h"

namespace pegaso {

namespace {

// Per distinct state: the mass of the histories reaching it, how many they
// are, and the largest of them.
struct Mass {
  double p = 0, count = 0, best = 0;
};

// The forward pass: every layer but the last is merged over distinct
// states; the branches of the last action are handed to
// onLeaf(mass of the leaf, its count, its best, its state) without merging,
// since only sums over them are asked. A leaf here is a merged history
// class; summing them is exact.
template <class F>
void forward(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
             F&& onLeaf) {
  if (b.worlds.empty()) return;
  StateLayer layer, next;
  std::vector<Mass> mass, next_mass;
  initialLayer(b, &layer, [&](int w, int node) {
    if (node == static_cast<int>(mass.size())) mass.emplace_back();
    const double p = b.worlds[w].second;
    mass[node].p += p;
    mass[node].count += 1;
    mass[node].best = std::max(mass[node].best, p);
  });
  if (plan.empty()) {
    State s = layer.shape();
    for (int i = 0; i < layer.size(); ++i) {
      layer.load(i, &s);
      onLeaf(mass[i], s);
    }
    return;
  }
  for (size_t t = 0; t + 1 < plan.size(); ++t) {
    next_mass.clear();
    expandLayer(d, m, layer, plan[t], &next, [&](int from, int, const Outcome& o, int to) {
      if (to == static_cast<int>(next_mass.size())) next_mass.emplace_back();
      const Mass& f = mass[from];
      Mass& x = next_mass[to];
      x.p += f.p * o.p;
      x.count += f.count;
      x.best = std::max(x.best, f.best * o.p);
    });
    std::swap(layer, next);
    std::swap(mass, next_mass);
  }
  forEachBranch(d, m, layer, plan.back(), [&](int from, int, const Outcome& o, const State& s) {
    const Mass& f = mass[from];
    onLeaf(Mass{f.p * o.p, f.count, f.best * o.p}, s);
  });
}

}  // namespace

PlanEvaluation evaluatePlan(const Domain& d, const FailureModel& m, const Belief& b,
                            const Plan& plan, const std::function<bool(const State&)>& goal,
                            const std::function<double(const State&)>& value) {
  PlanEvaluation e;
  forward(d, m, b, plan, [&](const Mass& x, const State& s) {
    if (goal && goal(s)) e.ep += x.p;
    if (value) e.expected_value += x.p * value(s);
    e.leaves += x.count;
  });
  return e;
}

std::vector<std::pair<State, double>> finalStates(const Domain& d, const FailureModel& m,
                                                  const Belief& b, const Plan& plan) {
  std::vector<std::pair<State, double>> out;
  if (b.worlds.empty()) return out;
  StateLayer last(b.worlds[0].first);
  forward(d, m, b, plan, [&](const Mass& x, const State& s) {
    int i = last.intern(s);
    if (i == static_cast<int>(out.size())) out.emplace_back(s, 0);
    out[i].second += x.p;
  });
  return out;
}

double optimalHistoryAccuracy(const Domain& d, const FailureModel& m, const Belief& b,
                              const Plan& plan) {
  std::vector<double> best;
  if (b.worlds.empty()) return 0;
  StateLayer last(b.worlds[0].first);
  forward(d, m, b, plan, [&](const Mass& x, const State& s) {
    int i = last.intern(s);
    if (i == static_cast<int>(best.size())) best.push_back(0);
    best[i] = std::max(best[i], x.best);
  });
  double sum = 0;
  for (double p : best) sum += p;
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
