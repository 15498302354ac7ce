#include "reasoning/expected_probability.h"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "reasoning/internal/scratch.h"
#include "reasoning/internal/state_layer.h"

namespace pegaso {

namespace {

// Per distinct state: the mass of the histories reaching it, how many they
// are, and the largest of them.
struct Mass {
  double p = 0, count = 0, best = 0;
};

// The tables of the forward pass (scratch.h): two layers and their masses.
struct ForwardTables {
  StateLayer layer, next;
  std::vector<Mass> mass, next_mass;
  size_t capacityBytes() const {
    return layer.capacityBytes() + next.capacityBytes() +
           (mass.capacity() + next_mass.capacity()) * sizeof(Mass);
  }
};

// put_down[t][x]: some moveTo(x, y) among plan[t..].
std::vector<std::vector<char>> putDowns(const Domain& d, const Plan& plan) {
  const size_t n = plan.size();
  std::vector<std::vector<char>> put_down(n + 1, std::vector<char>(d.numPayloads(), 0));
  for (size_t t = n; t-- > 0;) {
    put_down[t] = put_down[t + 1];
    if (plan[t].type == ActionType::kMoveTo && d.isPayload(plan[t].x)) put_down[t][plan[t].x] = 1;
  }
  return put_down;
}

// The forward pass of forward() below over a belief with at least one world.
template <class V, class F>
class ForwardPass {
 public:
  ForwardPass(const Domain& d, const FailureModel& m, const Plan& plan, V& viable, F& onLeaf,
              size_t budget_bytes)
      : d_(d),
        m_(m),
        plan_(plan),
        viable_(viable),
        onLeaf_(onLeaf),
        budget_bytes_(budget_bytes),
        put_down_(putDowns(d, plan)) {}

  bool run(const Belief& b) {
    seed(b);
    if (plan_.empty()) {
      reportLayer();
      return true;
    }
    leaf_ = tables_->layer.shape();
    // The tables grow only when a new state is interned: checked then.
    over_ = tables_->capacityBytes() > budget_bytes_;
    for (size_t t = 0; t + 1 < plan_.size() && !over_; ++t) expand(t);
    if (over_) return false;
    reportLastStep();
    return true;
  }

 private:
  // Whether s at `depth` holds a payload that no later moveTo puts down.
  template <class S>
  bool stuck(const S& s, size_t depth) const {
    return depth < plan_.size() && s.holding() != State::kNone && !put_down_[depth][s.holding()];
  }

  // The belief's worlds as the layer of depth 0.
  void seed(const Belief& b) {
    StateLayer& layer = tables_->layer;
    std::vector<Mass>& mass = tables_->mass;
    layer.reset(b.worlds[0].first, static_cast<int>(b.worlds.size()));
    mass.clear();
    for (auto& [s, p] : b.worlds) {
      if (!(p > 0) || !viable_(s, 0)) continue;
      if (stuck(s, 0)) {
        onLeaf_(Mass{p, 1, p}, s);
        continue;
      }
      const int node = layer.intern(s);
      if (node == static_cast<int>(mass.size())) mass.emplace_back();
      mass[node].p += p;
      mass[node].count += 1;
      mass[node].best = std::max(mass[node].best, p);
    }
  }

  // Every state of the layer as a leaf (an empty plan).
  void reportLayer() {
    const StateLayer& layer = tables_->layer;
    State s = layer.shape();
    for (int i = 0; i < layer.size(); ++i) {
      layer.load(i, &s);
      onLeaf_(tables_->mass[i], s);
    }
  }

  // The layer of depth t + 1 from that of depth t by plan[t], reporting the
  // stuck successors as leaves.
  void expand(size_t t) {
    std::vector<Mass>&mass = tables_->mass, &next_mass = tables_->next_mass;
    next_mass.clear();
    auto keep = [&](const PackedState& s, int from, const Outcome& o) {
      if (over_ || !viable_(s, t + 1)) return false;
      if (!stuck(s, t + 1)) return true;
      const Mass& f = mass[from];
      leaf_.unpack(s.bytes);
      onLeaf_(Mass{f.p * o.p, f.count, f.best * o.p}, leaf_);
      return false;
    };
    expandLayer(d_, m_, tables_->layer, plan_[t], &tables_->next, keep,
                [&](int from, int, const Outcome& o, int to) {
                  if (to == static_cast<int>(next_mass.size())) {
                    next_mass.emplace_back();
                    over_ = tables_->capacityBytes() > budget_bytes_;
                  }
                  const Mass& f = mass[from];
                  Mass& x = next_mass[to];
                  x.p += f.p * o.p;
                  x.count += f.count;
                  x.best = std::max(x.best, f.best * o.p);
                });
    std::swap(tables_->layer, tables_->next);
    std::swap(mass, next_mass);
  }

  // The branches of the last action, as leaves without merging.
  void reportLastStep() {
    const std::vector<Mass>& mass = tables_->mass;
    forEachBranch(d_, m_, tables_->layer, plan_.back(),
                  [&](int from, int, const Outcome& o, const State& s) {
                    const Mass& f = mass[from];
                    onLeaf_(Mass{f.p * o.p, f.count, f.best * o.p}, s);
                  });
  }

  const Domain& d_;
  const FailureModel& m_;
  const Plan& plan_;
  V& viable_;
  F& onLeaf_;
  const size_t budget_bytes_;
  const std::vector<std::vector<char>> put_down_;
  Scratch<ForwardTables> tables_;
  State leaf_;         // a stuck successor, unpacked
  bool over_ = false;  // whether the tables hold more than budget_bytes_
};

// The forward pass over the event tree, merged over the distinct states of
// each depth. Its leaves go to onLeaf(mass, state): the probability of the
// histories that reach the state, their number and the largest of them. A
// state may be reported several times; only sums and maxima are asked of
// them, so that is exact:
// - the branches of the last action are reported without merging;
// - a state holding a payload that no later moveTo puts down can do nothing
//   more (every later action is a forced failure of probability 1, with no
//   exogenous action): it is reported at once;
// - a state for which viable(state, depth) fails is dropped with its subtree.
// It stops, returning false, as soon as its tables hold more than
// `budget_bytes`; the leaves reported until then are then a part only.
template <class V, class F>
bool forward(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan, V&& viable,
             F&& onLeaf, size_t budget_bytes = std::numeric_limits<size_t>::max()) {
  if (b.worlds.empty()) return true;
  return ForwardPass(d, m, plan, viable, onLeaf, budget_bytes).run(b);
}

// Every state is carried on.
template <class F>
bool forward(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan, F&& onLeaf,
             size_t budget_bytes = std::numeric_limits<size_t>::max()) {
  return forward(
      d, m, b, plan, [](const auto&, size_t) { return true; }, onLeaf, budget_bytes);
}

}  // namespace

PlanEvaluation evaluatePlan(const Domain& d, const FailureModel& m, const Belief& b,
                            const Plan& plan, const std::function<bool(const State&)>& goal,
                            const std::function<double(const State&)>& value) {
  return *evaluatePlanWithin(d, m, b, plan, goal, value, std::numeric_limits<size_t>::max());
}

std::optional<PlanEvaluation> evaluatePlanWithin(const Domain& d, const FailureModel& m,
                                                 const Belief& b, const Plan& plan,
                                                 const std::function<bool(const State&)>& goal,
                                                 const std::function<double(const State&)>& value,
                                                 size_t budget_bytes) {
  PlanEvaluation e;
  const bool whole = forward(
      d, m, b, plan,
      [&](const Mass& x, const State& s) {
        if (goal && goal(s)) e.ep += x.p;
        if (value) e.expected_value += x.p * value(s);
        e.leaves += x.count;
      },
      budget_bytes);
  if (!whole) return std::nullopt;
  return e;
}

double literalGoalProbability(const Domain& d, const FailureModel& m, const Belief& b,
                              const Plan& plan, const Percepts& goal) {
  return *literalGoalProbabilityWithin(d, m, b, plan, goal, std::numeric_limits<size_t>::max());
}

std::optional<double> literalGoalProbabilityWithin(const Domain& d, const FailureModel& m,
                                                   const Belief& b, const Plan& plan,
                                                   const Percepts& goal, size_t budget_bytes) {
  const PerceptMatcher literals(d, goal);
  const SettledFilter settled(d, plan, literals);
  double ep = 0;
  const bool whole = forward(
      d, m, b, plan, [&](const auto& s, size_t depth) { return settled.viable(s, depth); },
      [&](const Mass& x, const State& s) {
        if (literals.matches(s)) ep += x.p;
      },
      budget_bytes);
  if (!whole) return std::nullopt;
  return ep;
}

Percepts idealGoalLiterals(const Domain& d, const State& ideal) {
  Percepts goal;
  for (auto& [x, y] : onAtomsOf(d, ideal)) goal.push_back(Percept::isOn(x, y, PerceptValue::kTrue));
  for (int x = 0; x < d.numPayloads(); ++x)
    goal.push_back(
        Percept::isHolding(x, ideal.holding() == x ? PerceptValue::kTrue : PerceptValue::kFalse));
  return goal;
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
