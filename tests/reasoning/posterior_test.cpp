// The posterior over the states after a plan that diagnosis carries as the
// next belief (docs/theory.md, "The belief"): against the leaf oracle on
// random cases, lumped or not, and the pruning of pruneBelief.
#include <gtest/gtest.h>

#include <map>

#include "reasoning/diagnosis.h"
#include "tests/reasoning/fixtures.h"
#include "tests/reasoning/leaf_oracle.h"
#include "tests/reasoning/random_cases.h"

namespace pegaso {
namespace {

namespace rc = random_cases;

// Each state's share of the weighed leaves reaching it.
std::map<State, double> oraclePosterior(const Domain& d, const rc::Case& cs, const Percepts& ps,
                                        const SensorModel& sm) {
  std::map<State, double> out;
  double total = 0;
  for (const oracle::Leaf& l : oracle::weighed(d, cs.leaves, ps, sm)) {
    out[l.state] += l.p;
    total += l.p;
  }
  for (auto& [s, p] : out) p /= total;
  return out;
}

// Rates inside (0, 1): every percept soft.
SensorModel softModel(rc::Rng& r) {
  SensorModel m;
  for (auto& kind : m.rates)
    kind = {SensorRates{0.6 + 0.39 * rc::unit(r), 0.01 + 0.39 * rc::unit(r)}};
  return m;
}

TEST(Posterior, MatchesTheLeafOracleAndPrunesOnlyWhatItRecords) {
  rc::Rng r(77);
  int several = 0, pruned = 0;
  for (int c = 0; c < 1500; ++c) {
    const rc::Case cs = rc::randomCase(r);
    const SensorModel sm = rc::uniform(r, 0, 1) ? softModel(r) : SensorModel::exact();
    const State* leaf = cs.randomLeafState(r);
    const Percepts ps = rc::observation(cs.d, leaf ? *leaf : rc::state(cs.d, r), r);
    const int lump_from = rc::uniform(r, 0, 1) ? kLumpFromStates : 0;
    const Diagnosis g = diagnoseLumping(cs.d, cs.m, cs.b, cs.plan, ps, Preference::kMap, 0,
                                        lump_from, sm, true, true);
    const std::map<State, double> want = oraclePosterior(cs.d, cs, ps, sm);
    ASSERT_EQ(g.consistent, !want.empty()) << "case " << c;
    if (!g.consistent) continue;
    const auto& worlds = g.posterior.worlds;
    ASSERT_FALSE(worlds.empty());
    ASSERT_LE(worlds.size(), static_cast<size_t>(kMaxBeliefStates));
    double kept = 0, sum = 0;
    for (const auto& [s, p] : worlds) {
      ASSERT_EQ(want.count(s), 1u) << "case " << c << ": a state no weighed leaf reaches";
      kept += want.at(s);
      sum += p;
    }
    ASSERT_NEAR(sum, 1, 1e-12) << "case " << c;
    // What is kept is each state's posterior rescaled, most probable first.
    for (size_t i = 0; i < worlds.size(); ++i) {
      ASSERT_NEAR(worlds[i].second, want.at(worlds[i].first) / kept, 1e-9) << "case " << c;
      if (i > 1) {
        ASSERT_GE(worlds[i - 1].second, worlds[i].second) << "case " << c;
      }
    }
    // The most probable state leads, the explained one when it ties.
    double top = 0;
    for (const auto& [s, p] : want) top = std::max(top, p);
    ASSERT_GE(want.at(worlds.front().first), top * (1 - 1e-9)) << "case " << c;
    if (want.at(g.state) >= top * (1 - 1e-9)) {
      ASSERT_EQ(worlds.front().first, g.state);
    }
    ASSERT_NEAR(g.posterior_dropped, 1 - kept, 1e-9) << "case " << c;
    const bool capped = want.size() > static_cast<size_t>(kMaxBeliefStates);
    if (!capped) {
      ASSERT_LE(g.posterior_dropped, kBeliefNegligible + 1e-12) << "case " << c;
    }
    several += worlds.size() > 1;
    pruned += worlds.size() < want.size();
  }
  // The cases carry beliefs of several states, and some lose states to pruning.
  EXPECT_GT(several, 300);
  EXPECT_GT(pruned, 20);
}

TEST(PruneBelief, DropsANegligibleTailThenKeepsTheMostProbable) {
  const Domain d = fixtures::threeByThree();
  rc::Rng r(5);
  std::vector<std::pair<State, double>> states;
  std::map<State, double> seen;
  while (states.size() < 20) {
    const State s = rc::state(d, r);
    if (seen.count(s)) continue;
    const double w = states.size() < 18 ? 1.0 + static_cast<double>(states.size()) : 1e-12;
    seen[s] = w;
    states.emplace_back(s, w);
  }
  double total = 0;
  for (const auto& [s, w] : states) total += w;
  const PrunedBelief p = pruneBelief(states);
  ASSERT_EQ(p.belief.worlds.size(), static_cast<size_t>(kMaxBeliefStates));
  // The two of weight 1e-12 went as negligible, then the two lightest others.
  EXPECT_NEAR(p.dropped, (1.0 + 2.0 + 2e-12) / total, 1e-15);
  EXPECT_EQ(p.belief.worlds.front().first, states[17].first);
  EXPECT_NEAR(p.belief.worlds.front().second, 18.0 / (total - 3.0 - 2e-12), 1e-12);
  // A state tied with the most probable leads when named.
  std::vector<std::pair<State, double>> tied{states[0], states[1]};
  tied[0].second = tied[1].second = 0.5;
  EXPECT_EQ(pruneBelief(tied, &tied[1].first).belief.worlds.front().first, tied[1].first);
  EXPECT_EQ(pruneBelief(tied).belief.worlds.front().first, tied[0].first);
  // Nothing negligible, nothing past the cap: nothing dropped.
  EXPECT_EQ(pruneBelief(tied).dropped, 0);
  EXPECT_THROW(pruneBelief({{states[0].first, 0.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace pegaso
