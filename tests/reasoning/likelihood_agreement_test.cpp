// Diagnosis under a sensor model against the leaf oracle, weighing every
// leaf by its percepts' likelihood, on thousands of random cases with
// random sensor models; and the exact model against the 0/1 diagnosis.
#include <gtest/gtest.h>

#include <cstdio>

#include "reasoning/diagnosis.h"
#include "tests/reasoning/leaf_oracle.h"
#include "tests/reasoning/random_cases.h"

namespace pegaso {
namespace {

namespace rc = random_cases;

// A rate that is now and then exactly 0 or 1 (hard percepts), else inside.
double rate(rc::Rng& r, bool high) {
  switch (rc::uniform(r, 0, 5)) {
    case 0:
      return high ? 1.0 : 0.0;
    case 1:
      return rc::unit(r);
    default:
      return high ? 0.6 + 0.4 * rc::unit(r) : 0.4 * rc::unit(r);
  }
}

// 1..3 confidence bins, each kind's rates drawn per bin; now and then a
// model whose rates are all 0 or 1.
SensorModel sensorModel(rc::Rng& r) {
  SensorModel m;
  const int bins = rc::uniform(r, 1, 3);
  m.bin_edges.clear();
  for (int i = 1; i <= bins; ++i) m.bin_edges.push_back(static_cast<double>(i) / bins);
  const bool exact = rc::uniform(r, 0, 7) == 0;
  for (auto& kind : m.rates) {
    kind.assign(bins, SensorRates{});
    for (SensorRates& x : kind) {
      x.says_true_if_true = exact ? 1.0 : rate(r, true);
      x.says_true_if_false = exact ? 0.0 : rate(r, false);
    }
  }
  m.validate();
  return m;
}

// A leaf's percepts (or an unrelated state's), partly unknown, with more
// of them flipped than the 0/1 cases have, and random confidences.
Percepts noisyObservation(const rc::Case& cs, rc::Rng& r) {
  const State* leaf = rc::uniform(r, 0, 9) ? cs.randomLeafState(r) : nullptr;
  Percepts ps = rc::observation(cs.d, leaf ? *leaf : rc::state(cs.d, r), r);
  const int flips = rc::uniform(r, 0, 2);
  for (int i = 0; i < flips; ++i) {
    Percept& p = ps[rc::uniform(r, 0, static_cast<int>(ps.size()) - 1)];
    if (p.known())
      p.value = p.value == PerceptValue::kTrue ? PerceptValue::kFalse : PerceptValue::kTrue;
  }
  for (Percept& p : ps) p.confidence = rc::unit(r);
  return ps;
}

struct Tally {
  int explained = 0, unexplained = 0, soft = 0, hard_and_soft = 0;
};

void checkCase(const rc::Case& cs, const Percepts& ps, const SensorModel& sm, Preference pref,
               int k, int lump_from, int c) {
  const Domain& d = cs.d;
  const bool paper = pref == Preference::kPaper;
  const auto ws = oracle::weighed(d, cs.leaves, ps, sm);
  const Diagnosis g = diagnoseLumping(d, cs.m, cs.b, cs.plan, ps, pref, k, lump_from, sm);
  const auto ranked = oracle::bestConsistent(d, paper, ws, {}, 1);
  ASSERT_EQ(g.consistent, !ranked.empty()) << "case " << c;
  if (ranked.empty()) return;
  const oracle::Leaf& w = ranked[0];
  ASSERT_EQ(g.best.world, w.world) << "case " << c;
  ASSERT_EQ(toString(d, g.best.event), toString(d, w.event)) << "case " << c;
  ASSERT_NEAR(g.best.probability, w.p, 1e-12 * w.p) << "case " << c;
  ASSERT_EQ(g.state, w.state) << "case " << c;
  double evidence = 0, same_state = 0;
  for (const auto& l : ws) {
    evidence += l.p;
    if (l.state == w.state) same_state += l.p;
  }
  ASSERT_NEAR(g.evidence, evidence, 1e-12) << "case " << c;
  ASSERT_NEAR(g.best.posterior, w.p / evidence, 1e-12) << "case " << c;
  ASSERT_NEAR(g.state_posterior, same_state / evidence, 1e-12) << "case " << c;
  auto top = oracle::bestConsistent(d, false, ws, {}, static_cast<size_t>(k) + 1);
  std::vector<const oracle::Leaf*> others;
  for (const auto& l : top)
    if (!(l.world == w.world && l.event == w.event)) others.push_back(&l);
  if (static_cast<int>(others.size()) > k) others.resize(k);
  ASSERT_EQ(g.alternatives.size(), others.size()) << "case " << c;
  for (size_t i = 0; i < others.size(); ++i) {
    ASSERT_EQ(toString(d, g.alternatives[i].event), toString(d, others[i]->event))
        << "case " << c << " alt " << i;
    ASSERT_NEAR(g.alternatives[i].posterior, others[i]->p / evidence, 1e-12) << "case " << c;
  }
}

TEST(LikelihoodAgreement, DiagnosisMatchesWeighedLeafEnumeration) {
  rc::Rng r(2024);
  Tally t;
  for (int c = 0; c < 4000; ++c) {
    const rc::Case cs = rc::randomCase(r);
    const SensorModel sm = sensorModel(r);
    const Percepts ps = noisyObservation(cs, r);
    const int k = rc::uniform(r, 0, 3);
    const int lump_from = rc::uniform(r, 0, 2) ? kLumpFromStates : rc::uniform(r, 0, 4);
    for (Preference pref : {Preference::kMap, Preference::kPaper}) {
      checkCase(cs, ps, sm, pref, k, lump_from, c);
      if (HasFatalFailure()) return;
    }
    const SplitPercepts split = splitPercepts(sm, ps);
    t.soft += !split.soft.empty();
    t.hard_and_soft += !split.soft.empty() && !split.hard.empty();
    (oracle::weighed(cs.d, cs.leaves, ps, sm).empty() ? t.unexplained : t.explained)++;
  }
  // The cases weigh leaves, mix hard and soft percepts, and leave some
  // observations unexplained.
  EXPECT_GT(t.soft, 3000);
  EXPECT_GT(t.hard_and_soft, 1000);
  EXPECT_GT(t.explained, 3000);
  EXPECT_GT(t.unexplained, 20);
  std::printf("weighed %d (with hard percepts %d), explained %d, unexplained %d\n", t.soft,
              t.hard_and_soft, t.explained, t.unexplained);
}

void expectIdentical(const Domain& d, const Diagnosis& a, const Diagnosis& b, int c) {
  ASSERT_EQ(a.consistent, b.consistent) << "case " << c;
  ASSERT_EQ(a.perceived, b.perceived) << "case " << c;
  ASSERT_EQ(a.evidence, b.evidence) << "case " << c;
  if (!a.consistent) return;
  ASSERT_EQ(a.best.world, b.best.world) << "case " << c;
  ASSERT_EQ(toString(d, a.best.event), toString(d, b.best.event)) << "case " << c;
  ASSERT_EQ(a.best.probability, b.best.probability) << "case " << c;
  ASSERT_EQ(a.best.posterior, b.best.posterior) << "case " << c;
  ASSERT_EQ(a.state, b.state) << "case " << c;
  ASSERT_EQ(a.state_posterior, b.state_posterior) << "case " << c;
  ASSERT_EQ(a.alternatives.size(), b.alternatives.size()) << "case " << c;
  for (size_t i = 0; i < a.alternatives.size(); ++i) {
    ASSERT_EQ(toString(d, a.alternatives[i].event), toString(d, b.alternatives[i].event));
    ASSERT_EQ(a.alternatives[i].probability, b.alternatives[i].probability) << "case " << c;
  }
}

// Rates of 1 and 0 in any number of bins: the 0/1 diagnosis, bit for bit.
TEST(LikelihoodAgreement, AnExactModelIsTheZeroOneDiagnosis) {
  rc::Rng r(99);
  SensorModel three_bins;
  three_bins.bin_edges = {0.3, 0.7, 1.0};
  for (auto& kind : three_bins.rates) kind.assign(3, SensorRates{1, 0, 10, 10});
  ASSERT_TRUE(three_bins.isExact());
  int consistent = 0;
  for (int c = 0; c < 3000; ++c) {
    const rc::Case cs = rc::randomCase(r);
    Percepts ps = noisyObservation(cs, r);
    const int k = rc::uniform(r, 0, 3);
    for (Preference pref : {Preference::kMap, Preference::kPaper}) {
      const Diagnosis zero_one = diagnose(cs.d, cs.m, cs.b, cs.plan, ps, pref, k);
      for (const SensorModel& sm : {SensorModel::exact(), three_bins}) {
        expectIdentical(cs.d, zero_one, diagnose(cs.d, cs.m, cs.b, cs.plan, ps, sm, pref, k), c);
        if (HasFatalFailure()) return;
      }
      consistent += zero_one.consistent;
    }
  }
  EXPECT_GT(consistent, 2000);
}

}  // namespace
}  // namespace pegaso
