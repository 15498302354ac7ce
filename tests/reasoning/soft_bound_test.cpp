// Dropping negligible states under soft percepts (reasoning/internal/soft_bound.h)
// against the full pass, on event trees too large to enumerate: the same
// explanation, alternatives and state, the posteriors within 1e-12.
#include "reasoning/internal/soft_bound.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "reasoning/diagnosis.h"
#include "tests/reasoning/leaf_oracle.h"
#include "tests/reasoning/random_cases.h"

namespace pegaso {
namespace {

namespace rc = random_cases;

// The state after the plan along outcomes drawn by their probabilities.
State sampledLeaf(const Domain& d, const FailureModel& m, State s, const Plan& plan, rc::Rng& r) {
  for (const Action& a : plan) {
    const auto outs = m.outcomes(d, s, a);
    double u = rc::unit(r);
    size_t j = 0;
    while (j + 1 < outs.size() && u >= outs[j].p) u -= outs[j++].p;
    applyOutcome(d, s, a, outs[j]);
  }
  return s;
}

// `tasks` pick-and-places along the ideal progression from s: each of a
// clear payload onto a clear landmark or payload.
Plan pickAndPlaces(const Domain& d, rc::Rng& r, State s, int tasks) {
  Plan plan;
  for (int t = 0; t < tasks; ++t) {
    std::vector<int> movable;
    std::vector<PlaceId> targets;
    for (int x = 0; x < d.numPayloads(); ++x)
      if (s.clear(x) && s.support(x) != State::kHeld) movable.push_back(x), targets.push_back(x);
    for (int j = 0; j < d.numLandmarks(); ++j)
      if (s.clear(d.landmark(j))) targets.push_back(d.landmark(j));
    if (movable.empty() || targets.size() < 2) break;
    const int x = movable[rc::uniform(r, 0, static_cast<int>(movable.size()) - 1)];
    PlaceId y = x;
    while (y == x) y = targets[rc::uniform(r, 0, static_cast<int>(targets.size()) - 1)];
    for (Action a :
         {Action::goTo(x), Action::grasp(x), Action::moveTo(x, y), Action::goTo(d.l0())}) {
      plan.push_back(a);
      if (poss(d, s, a)) progressInPlace(d, s, a);
    }
  }
  return plan;
}

SensorModel noisy(rc::Rng& r) {
  SensorModel m;
  m.bin_edges = {0.5, 1.0};
  for (auto& kind : m.rates)
    kind = {SensorRates{0.7 + 0.3 * rc::unit(r), 0.1 * rc::unit(r)},
            SensorRates{0.95 + 0.05 * rc::unit(r), 0.01 * rc::unit(r)}};
  return m;
}

// The bound of a state at depth t holds every leaf below it: on small
// random trees, each leaf of plan[t..] from each state of depth t.
TEST(SoftBound, NoLeafBelowAStateWeighsMoreThanItsBound) {
  rc::Rng r(8);
  int checked = 0, tight = 0;
  for (int c = 0; c < 1500; ++c) {
    const rc::Case cs = rc::randomCase(r);
    const Domain& d = cs.d;
    Percepts ps = rc::observation(d, rc::state(d, r), r);
    for (Percept& q : ps) q.confidence = rc::unit(r);
    const SensorModel sm = noisy(r);
    const LikelihoodTable table(d, sm, ps);
    const SoftBound bound(d, cs.plan, table);
    const size_t t = rc::uniform(r, 0, static_cast<int>(cs.plan.size()));
    const Plan head(cs.plan.begin(), cs.plan.begin() + t), tail(cs.plan.begin() + t, cs.plan.end());
    for (const auto& mid : oracle::leaves(d, cs.m, cs.b, head)) {
      const double b = bound.bound(mid.state, t);
      double most = 0;
      for (const auto& leaf : oracle::leaves(d, cs.m, Belief::known(mid.state), tail)) {
        const double l = perceptLikelihood(d, sm, leaf.state, ps);
        ASSERT_LE(l, b * (1 + 1e-12)) << "case " << c;
        most = std::max(most, l);
        ++checked;
      }
      tight += most >= 0.5 * b;
    }
  }
  EXPECT_GT(checked, 20000);
  EXPECT_GT(tight, 1000);  // the bound is not trivially loose
}

TEST(SoftBound, DroppingStatesChangesNoDiagnosis) {
  rc::Rng r(31);
  int dropping = 0;
  for (int c = 0; c < 60; ++c) {
    std::vector<std::string> p, l;
    const int np = rc::uniform(r, 6, 8), nl = rc::uniform(r, 3, 5);
    for (int i = 1; i <= np; ++i) p.push_back(rc::named('p', i));
    for (int i = 1; i <= nl; ++i) l.push_back(rc::named('l', i));
    const Domain d(p, l);
    const FailureModel m = FailureModel::fromSpec(d, ModelSpec{});  // the scenarios' model
    State s0 = rc::state(d, r);
    s0.setEE(d.l0());
    if (s0.holding() >= 0) s0.setOn(s0.holding(), d.ground()), s0.setHolding(State::kNone);
    const Plan plan = pickAndPlaces(d, r, s0, rc::uniform(r, 6, 8));
    Percepts ps = rc::observation(d, sampledLeaf(d, m, s0, plan, r), r);
    for (Percept& q : ps) q.confidence = rc::unit(r);
    const SensorModel sm = noisy(r);
    const int k = rc::uniform(r, 0, 3);
    const Belief b = Belief::known(s0);
    const Diagnosis fast =
        diagnoseLumping(d, m, b, plan, ps, Preference::kMap, k, kLumpFromStates, sm, true);
    const Diagnosis full =
        diagnoseLumping(d, m, b, plan, ps, Preference::kMap, k, kLumpFromStates, sm, false);
    ASSERT_EQ(full.dropped, 0) << "case " << c;
    ASSERT_LE(fast.dropped, 1e-13 * full.evidence) << "case " << c;
    dropping += fast.dropped > 0;
    ASSERT_EQ(fast.consistent, full.consistent) << "case " << c;
    if (!full.consistent) continue;
    ASSERT_EQ(toString(d, fast.best.event), toString(d, full.best.event)) << "case " << c;
    ASSERT_EQ(fast.state, full.state) << "case " << c;
    ASSERT_NEAR(fast.best.probability, full.best.probability, 1e-13 * full.best.probability);
    ASSERT_NEAR(fast.best.posterior, full.best.posterior, 1e-12) << "case " << c;
    ASSERT_NEAR(fast.state_posterior, full.state_posterior, 1e-12) << "case " << c;
    ASSERT_NEAR(fast.evidence, full.evidence, 1e-12 * full.evidence) << "case " << c;
    ASSERT_EQ(fast.alternatives.size(), full.alternatives.size()) << "case " << c;
    for (size_t i = 0; i < full.alternatives.size(); ++i)
      ASSERT_EQ(toString(d, fast.alternatives[i].event), toString(d, full.alternatives[i].event))
          << "case " << c << " alt " << i;
  }
  // Most of these trees have states worth dropping.
  EXPECT_GT(dropping, 30);
  std::printf("cases that dropped states: %d of 60\n", dropping);
}

}  // namespace
}  // namespace pegaso
