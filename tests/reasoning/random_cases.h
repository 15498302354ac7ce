// Random worlds, models, plans and observations for the agreement tests of
// the dynamic programs against the leaf oracle. Seeded explicitly.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "reasoning/belief.h"
#include "reasoning/failure_model.h"
#include "reasoning/percept.h"
#include "tests/reasoning/leaf_oracle.h"

namespace pegaso::random_cases {

using Rng = std::mt19937_64;

inline int uniform(Rng& r, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(r); }
inline double unit(Rng& r) { return std::uniform_real_distribution<double>(0, 1)(r); }

// "p3": built with append (GCC 12 warns falsely on "p" + std::to_string).
inline std::string named(char prefix, int i) {
  std::string s(1, prefix);
  s.append(std::to_string(i));
  return s;
}

// 1..4 payloads, 1..4 landmarks; colours unused.
inline Domain domain(Rng& r) {
  std::vector<std::string> p, l;
  int np = uniform(r, 1, 4), nl = uniform(r, 1, 4);
  for (int i = 1; i <= np; ++i) p.push_back(named('p', i));
  for (int i = 1; i <= nl; ++i) l.push_back(named('l', i));
  return Domain(p, l);
}

// A random state: payloads stacked on random landmarks or lying on ground,
// maybe one held, the end effector anywhere it may be.
inline State state(const Domain& d, Rng& r) {
  State s(d);
  std::vector<PlaceId> top(d.numLandmarks());
  for (int j = 0; j < d.numLandmarks(); ++j) top[j] = d.landmark(j);
  int held = uniform(r, 0, 3) == 0 ? uniform(r, 0, d.numPayloads() - 1) : -1;
  for (int x = 0; x < d.numPayloads(); ++x) {
    if (x == held) {
      s.setOn(x, State::kHeld);
      s.setHolding(x);
      continue;
    }
    int j = uniform(r, -1, d.numLandmarks() - 1);
    if (j < 0) continue;  // ground
    s.setOn(x, top[j]);
    top[j] = x;
  }
  int e = uniform(r, 0, d.numPlaces() - 1);
  if (e == d.ground()) e = d.lost();
  if (held >= 0) e = uniform(r, 0, 1) ? held : d.lost();
  s.setEE(e);
  return s;
}

// A probability that is often exactly 0 or 1.
inline double probability(Rng& r) {
  switch (uniform(r, 0, 5)) {
    case 0:
      return 0;
    case 1:
      return 1;
    case 2:
      return 0.5;
    default:
      return unit(r);
  }
}

// A random model whose exogenous rows sum to at most 1 (sometimes exactly).
inline FailureModel model(const Domain& d, Rng& r) {
  ModelSpec m;
  for (SuccessSpec* s : {&m.goTo, &m.grasp, &m.moveTo}) {
    s->p = uniform(r, 0, 2) ? 0.5 + 0.5 * unit(r) : probability(r);
    if (uniform(r, 0, 3) == 0) s->per_object[d.name(uniform(r, 0, d.numPayloads() - 1))] = unit(r);
  }
  auto split = [&](double* a, double* b) {
    *a = probability(r);
    *b = uniform(r, 0, 3) == 0 ? 1 - *a : (1 - *a) * unit(r);
  };
  split(&m.fall_after_grasp, &m.shift_after_grasp);
  split(&m.fall_after_moveTo, &m.slip_after_moveTo);
  m.slip_after_goTo = probability(r);
  return FailureModel::fromSpec(d, m);
}

// A plan of `n` actions: mostly goTo/grasp/moveTo/goTo(l0) patterns, some
// actions drawn at random (often impossible: forced failures).
inline Plan plan(const Domain& d, Rng& r, int n) {
  Plan p;
  auto place = [&] {
    int y = uniform(r, 0, d.l0());
    return y;
  };
  auto support = [&] { return uniform(r, 0, d.l0() - 1); };  // payload or landmark
  while (static_cast<int>(p.size()) < n) {
    int x = uniform(r, 0, d.numPayloads() - 1);
    switch (uniform(r, 0, 3)) {
      case 0:
        p.push_back(Action::goTo(place()));
        break;
      case 1:
        p.push_back(Action::grasp(x));
        break;
      case 2:
        p.push_back(Action::moveTo(x, support()));
        break;
      default:
        for (Action a : {Action::goTo(x), Action::grasp(x), Action::moveTo(x, support()),
                         Action::goTo(d.l0())})
          p.push_back(a);
    }
  }
  p.resize(n);
  return p;
}

// One or two weighted worlds.
inline Belief belief(const Domain& d, Rng& r) {
  if (uniform(r, 0, 3)) return Belief::known(state(d, r));
  std::vector<std::pair<State, double>> w;
  int k = uniform(r, 2, 3);
  for (int i = 0; i < k; ++i) w.emplace_back(state(d, r), uniform(r, 0, 4) ? 0.1 + unit(r) : 1.0);
  if (uniform(r, 0, 2) == 0) w[1].first = w[0].first;  // the same state twice
  return Belief::weighted(std::move(w));
}

// Percepts of `truth` with some made unknown, now and then one flipped.
inline Percepts observation(const Domain& d, const State& truth, Rng& r) {
  Percepts ps = perceptsOf(d, truth);
  double unknown = uniform(r, 0, 2) == 0 ? 0.0 : 0.8 * unit(r);
  for (auto& p : ps)
    if (unit(r) < unknown) p.value = PerceptValue::kUnknown;
  if (uniform(r, 0, 9) == 0) {
    auto& p = ps[uniform(r, 0, static_cast<int>(ps.size()) - 1)];
    if (p.known())
      p.value = p.value == PerceptValue::kTrue ? PerceptValue::kFalse : PerceptValue::kTrue;
  }
  return ps;
}

// One random case: a world, a model, a belief, a plan of 0..8 actions and
// the leaves of its event tree.
struct Case {
  Domain d;
  FailureModel m;
  Belief b;
  Plan plan;
  std::vector<oracle::Leaf> leaves;
  // A random leaf's state, if any.
  const State* randomLeafState(Rng& r) const {
    if (leaves.empty()) return nullptr;
    return &leaves[uniform(r, 0, static_cast<int>(leaves.size()) - 1)].state;
  }
};

inline Case randomCase(Rng& r) {
  Case c;
  c.d = domain(r);
  c.m = model(c.d, r);
  c.b = belief(c.d, r);
  c.plan = plan(c.d, r, uniform(r, 0, 8));
  c.leaves = oracle::leaves(c.d, c.m, c.b, c.plan);
  return c;
}

}  // namespace pegaso::random_cases
