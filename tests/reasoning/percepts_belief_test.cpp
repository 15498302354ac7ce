// What vision alone supports: the branch and bound against every valid state
// listed by brute force (its most likely states, their likelihoods, the
// bound on what it leaves out), the exact model's one fixed state, and
// percepts no valid state agrees with.
#include "reasoning/percepts_belief.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <vector>

#include "tests/reasoning/fixtures.h"
#include "tests/reasoning/random_cases.h"

namespace pegaso {
namespace {

namespace rc = random_cases;

// Whether s is valid as docs/theory.md's "Fluents" reads, checked on its own:
// one held at most, and it is held; two payloads never on one support but
// the ground; nothing on a held payload, on one on the ground or on one
// without a flat top; every tower on a landmark; the end effector off the
// ground.
bool validByHand(const Domain& d, const State& s) {
  const int n = d.numPayloads();
  int held = 0;
  for (int x = 0; x < n; ++x) held += s.support(x) == State::kHeld;
  if (held > 1 || (held == 1) != (s.holding() != State::kNone)) return false;
  if (s.holding() != State::kNone && s.support(s.holding()) != State::kHeld) return false;
  for (int x = 0; x < n; ++x) {
    const PlaceId y = s.support(x);
    if (y == x || y == d.l0() || y == d.lost()) return false;
    for (int z = x + 1; z < n; ++z)
      if (y >= 0 && y != d.ground() && s.support(z) == y) return false;
    if (d.isPayload(y) &&
        (!d.flatTop(y) || s.support(y) == State::kHeld || s.support(y) == d.ground()))
      return false;
    PlaceId at = y;
    for (int hops = 0; d.isPayload(at); ++hops) {
      if (hops > n) return false;
      at = s.support(at);
    }
  }
  return s.ee() != d.ground();
}

// Every valid state of d, by every support of every payload and every place
// of the end effector.
std::vector<State> everyValidState(const Domain& d) {
  std::vector<State> out;
  State s(d);
  std::function<void(int)> fill = [&](int x) {
    if (x == d.numPayloads()) {
      for (PlaceId e = 0; e < d.numPlaces(); ++e) {
        s.setEE(e);
        if (validByHand(d, s)) out.push_back(s);
      }
      return;
    }
    for (PlaceId y = State::kHeld; y < d.numPlaces(); ++y) {
      s.setOn(x, y);
      const int before = s.holding();
      if (y == State::kHeld) {
        if (before != State::kNone) continue;
        s.setHolding(x);
      }
      fill(x + 1);
      s.setHolding(before);
    }
  };
  fill(0);
  return out;
}

SensorModel randomSoftModel(rc::Rng& r) {
  SensorModel m;
  for (auto& kind : m.rates)
    kind = {SensorRates{0.6 + 0.39 * rc::unit(r), 0.01 + 0.3 * rc::unit(r), 1, 1}};
  return m;
}

// The percepts of s with each flipped with probability `flip`, some unknown.
Percepts noisyPercepts(const Domain& d, const State& s, rc::Rng& r, double flip) {
  Percepts out;
  for (Percept p : perceptsOf(d, s)) {
    const double u = rc::unit(r);
    if (u < 0.1)
      p.value = PerceptValue::kUnknown;
    else if (u < 0.1 + flip)
      p.value = p.value == PerceptValue::kTrue ? PerceptValue::kFalse : PerceptValue::kTrue;
    out.push_back(p);
  }
  return out;
}

TEST(PerceptsBelief, FindsTheMostLikelyValidStatesAndBoundsWhatItLeavesOut) {
  rc::Rng r(20261225);
  int cases = 0, with_many = 0;
  for (int c = 0; c < 150; ++c) {
    const Domain d = rc::domain(r);
    const SensorModel m = randomSoftModel(r);
    const Percepts ps = noisyPercepts(d, rc::state(d, r), r, 0.15);
    auto likelihood = [&](const State& s) { return perceptLikelihood(d, m, s, ps); };
    const std::vector<State> all = everyValidState(d);
    std::vector<double> l;
    double total = 0;
    for (const State& s : all) total += l.emplace_back(likelihood(s));
    std::sort(l.begin(), l.end(), std::greater<>());
    const PerceptsBelief b = perceptsBelief(d, m, ps);
    ASSERT_TRUE(b.complete);
    ASSERT_FALSE(b.belief.worlds.empty());
    EXPECT_NEAR(b.likelihood, l[0], 1e-12 * l[0]) << c;
    // The kept states are valid and the most likely: their likelihoods are
    // the largest of the list, in order.
    double kept = 0;
    for (size_t i = 0; i < b.belief.worlds.size(); ++i) {
      const State& s = b.belief.worlds[i].first;
      ASSERT_TRUE(validByHand(d, s)) << s.toString(d);
      const double li = likelihood(s);
      EXPECT_NEAR(li, l[i], 1e-12 * l[0]) << c << " state " << i;
      EXPECT_NEAR(b.belief.worlds[i].second / b.belief.worlds[0].second, li / l[0], 1e-9);
      kept += li;
    }
    // What it says it leaves out is at least what it leaves out.
    EXPECT_GE(b.dropped, 1 - kept / total - 1e-12) << c;
    EXPECT_LE(b.dropped, 1.0);
    ++cases;
    with_many += all.size() > static_cast<size_t>(kMaxBeliefStates);
  }
  EXPECT_EQ(cases, 150);
  EXPECT_GT(with_many, 50);  // most cases have more valid states than a belief keeps
}

class ExactModel : public fixtures::ThreeByThree {};

TEST_F(ExactModel, PerceptsThatFixAStateGiveThatStateAlone) {
  for (const State& s : {stacked(), holdingP2(), stacked("p2")}) {
    const PerceptsBelief b = perceptsBelief(d, SensorModel::exact(), perceptsOf(d, s));
    EXPECT_EQ(b.belief, Belief::known(s));
    EXPECT_EQ(b.likelihood, 1);
    EXPECT_EQ(b.dropped, 0);
  }
}

TEST_F(ExactModel, PerceptsThatFixNoStateGiveTheStatesThatAgreeAlike) {
  // Only p1 on l1 and the end effector at l0 are seen: p2 and p3 may be anywhere valid.
  const Percepts ps = {Percept::isOn(p1, l1, fixtures::kYes),
                       Percept::isEEAt(d.l0(), fixtures::kYes)};
  const PerceptsBelief b = perceptsBelief(d, SensorModel::exact(), ps);
  ASSERT_EQ(b.belief.worlds.size(), static_cast<size_t>(kMaxBeliefStates));
  for (const auto& [s, w] : b.belief.worlds) {
    EXPECT_TRUE(s.on(p1, l1) && s.ee() == d.l0()) << s.toString(d);
    EXPECT_DOUBLE_EQ(w, 1.0 / kMaxBeliefStates);
  }
  int agreeing = 0;
  for (const State& s : everyValidState(d)) agreeing += consistent(d, s, ps);
  ASSERT_GT(agreeing, kMaxBeliefStates);
  // At least the share of the agreeing states left out; the bound counts
  // assignments that are not valid too.
  EXPECT_GE(b.dropped, 1 - static_cast<double>(kMaxBeliefStates) / agreeing - 1e-12);
  EXPECT_LT(b.dropped, 1);
}

TEST_F(ExactModel, ContradictoryPerceptsLeaveItEmpty) {
  Percepts ps = perceptsOf(d, stacked());
  auto on = std::find(ps.begin(), ps.end(), Percept::isOn(p2, p1, fixtures::kYes));
  ASSERT_NE(on, ps.end());
  on->value = fixtures::kNo;  // no valid state agrees with them all
  const PerceptsBelief b = perceptsBelief(d, SensorModel::exact(), ps);
  EXPECT_TRUE(b.belief.worlds.empty());
  EXPECT_EQ(b.likelihood, 0);
  EXPECT_EQ(b.dropped, 1);
}

}  // namespace
}  // namespace pegaso
