// The oracle of the reasoning tests: a plain enumerator of the event tree,
// leaf by leaf, with no merging of histories. Exponential in the plan
// length; the dynamic programs of reasoning/ must agree with it.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "reasoning/belief.h"
#include "reasoning/failure_model.h"
#include "reasoning/percept.h"
#include "reasoning/sensor_model.h"

namespace pegaso::oracle {

// A leaf (initial world, event) with P(W) * P(e), and the state of sit(trans(e)).
struct Leaf {
  int world = 0;
  Event event;
  double p = 0;
  State state;
};

inline void expand(const Domain& d, const FailureModel& m, const Plan& plan, size_t i, int world,
                   const State& s, Event& e, double p, std::vector<Leaf>* out) {
  if (i == plan.size()) {
    out->push_back({world, e, p, s});
    return;
  }
  for (const Outcome& o : m.outcomes(d, s, plan[i])) {
    State next = s;
    applyOutcome(d, next, plan[i], o);
    e.push_back(o.success ? Step::ok(plan[i]) : Step::failed(plan[i]));
    if (o.exogenous.type != ExogenousType::kNone) e.push_back(Step::nature(o.exogenous));
    expand(d, m, plan, i + 1, world, next, e, p * o.p, out);
    e.resize(e.size() - (o.exogenous.type != ExogenousType::kNone ? 2 : 1));
  }
}

// Every leaf of the plan from every world with P(W) > 0, in tree order.
inline std::vector<Leaf> leaves(const Domain& d, const FailureModel& m, const Belief& b,
                                const Plan& plan) {
  std::vector<Leaf> out;
  for (int w = 0; w < static_cast<int>(b.worlds.size()); ++w) {
    if (b.worlds[w].second <= 0) continue;
    Event e;
    expand(d, m, plan, 0, w, b.worlds[w].first, e, b.worlds[w].second, &out);
  }
  return out;
}

// EP(goal | plan): the sum over the leaves where the goal holds.
inline double expectedProbability(const std::vector<Leaf>& ls,
                                  const std::function<bool(const State&)>& goal) {
  double ep = 0;
  for (auto& l : ls)
    if (goal(l.state)) ep += l.p;
  return ep;
}

inline bool sameProbability(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

// docs/theory.md's preference, written from its text: `map` compares P first,
// then fewer exogenous, then fewer failed actions; `paper` compares the
// counts first, then P. Remaining ties: the earlier world, then the event
// whose first differing step comes first.
inline bool preferred(const Domain& d, bool paper, const Leaf& a, const Leaf& b) {
  const int xa = exogenousCount(a.event), xb = exogenousCount(b.event);
  const int fa = failureCount(a.event), fb = failureCount(b.event);
  const bool same_p = sameProbability(a.p, b.p);
  if (!paper && !same_p) return a.p > b.p;
  if (xa != xb) return xa < xb;
  if (fa != fb) return fa < fb;
  if (paper && !same_p) return a.p > b.p;
  if (a.world != b.world) return a.world < b.world;
  return compareTieOrder(d, a.event, b.event) < 0;
}

// The `count` best consistent leaves under the preference, best first, by
// repeated linear scans (no sort: the preference compares P with a tolerance).
inline std::vector<Leaf> bestConsistent(const Domain& d, bool paper, const std::vector<Leaf>& ls,
                                        const Percepts& ps, size_t count) {
  std::vector<const Leaf*> pool;
  for (auto& l : ls)
    if (consistent(d, l.state, ps)) pool.push_back(&l);
  std::vector<Leaf> out;
  while (out.size() < count && !pool.empty()) {
    size_t best = 0;
    for (size_t i = 1; i < pool.size(); ++i)
      if (preferred(d, paper, *pool[i], *pool[best])) best = i;
    out.push_back(*pool[best]);
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return out;
}

// The leaves weighed by P(percepts | state) under a sensor model, written
// from docs/theory.md: each known percept's likelihood multiplied in, in
// order; the leaves of likelihood 0 dropped.
inline std::vector<Leaf> weighed(const Domain& d, const std::vector<Leaf>& ls, const Percepts& ps,
                                 const SensorModel& m) {
  std::vector<Leaf> out;
  for (const Leaf& l : ls) {
    double likelihood = 1;
    for (const Percept& p : ps)
      if (p.known()) likelihood *= m.likelihood(p, atomHolds(d, l.state, p));
    if (likelihood > 0) out.push_back(l), out.back().p = l.p * likelihood;
  }
  return out;
}

}  // namespace pegaso::oracle
