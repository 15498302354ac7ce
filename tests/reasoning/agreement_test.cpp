// The dynamic programs against the leaf oracle on thousands of random
// (world, plan, observation) cases: EP within 1e-12, the same counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "reasoning/diagnosis.h"
#include "reasoning/expected_probability.h"
#include "reasoning/internal/lumping.h"
#include "tests/reasoning/leaf_oracle.h"
#include "tests/reasoning/random_cases.h"

namespace pegaso {
namespace {

namespace rc = random_cases;

TEST(Agreement, ExpectedProbabilityMatchesLeafEnumeration) {
  rc::Rng r(20240611);
  int cases = 0, merged = 0;
  size_t biggest = 0;
  for (int c = 0; c < 5000; ++c) {
    const rc::Case k = rc::randomCase(r);
    const Domain& d = k.d;
    const auto& ls = k.leaves;
    // A random goal: the state of a random leaf, else the ideal outcome.
    const State* leaf = k.randomLeafState(r);
    const State target = leaf ? *leaf : idealOutcome(d, k.b.worlds[0].first, k.plan);
    auto goal = idealGoal(d, target);
    auto value = [](const State& s) { return static_cast<double>(s.ee() + s.holding()); };
    PlanEvaluation e = evaluatePlan(d, k.m, k.b, k.plan, goal, value);
    double total = 0, ev = 0;
    for (auto& l : ls) {
      total += l.p;
      ev += l.p * value(l.state);
    }
    ASSERT_NEAR(total, 1.0, 1e-12) << "case " << c;
    ASSERT_NEAR(e.ep, oracle::expectedProbability(ls, goal), 1e-12) << "case " << c;
    ASSERT_NEAR(e.expected_value, ev, 1e-12 * (1 + std::abs(ev))) << "case " << c;
    ASSERT_EQ(e.leaves, static_cast<double>(ls.size())) << "case " << c;
    // The goal-directed pass: the ideal goal as literals, and a random
    // conjunction of literals.
    ASSERT_NEAR(literalGoalProbability(d, k.m, k.b, k.plan, idealGoalLiterals(d, target)), e.ep,
                1e-12)
        << "case " << c;
    Percepts literals = rc::observation(d, target, r);
    auto agrees = [&](const State& s) { return consistent(d, s, literals); };
    ASSERT_NEAR(literalGoalProbability(d, k.m, k.b, k.plan, literals),
                oracle::expectedProbability(ls, agrees), 1e-12)
        << "case " << c;
    cases += ls.size() > 1;
    // The distribution of final states, and the best leaf reaching each.
    auto finals = finalStates(d, k.m, k.b, k.plan);
    double accuracy = 0;
    for (auto& [s, p] : finals) {
      double mass = 0, best = 0;
      for (auto& l : ls)
        if (l.state == s) {
          mass += l.p;
          best = std::max(best, l.p);
        }
      ASSERT_NEAR(p, mass, 1e-12) << "case " << c;
      accuracy += best;
    }
    ASSERT_NEAR(optimalHistoryAccuracy(d, k.m, k.b, k.plan), accuracy, 1e-12) << "case " << c;
    merged += finals.size() < ls.size();
    biggest = std::max(biggest, ls.size());
  }
  // Most cases branch, many merge histories, some trees are large.
  EXPECT_GT(cases, 3000);
  EXPECT_GT(merged, 1500);
  EXPECT_GT(biggest, 1000u);
  std::printf("cases that branch %d, that merge %d, largest tree %zu leaves\n", cases, merged,
              biggest);
}

// One (world, plan, observation) case: the DP's diagnosis against the
// oracle's ranking of the consistent leaves; lumping dead payloads from the
// first layer of lump_from states when lump_from >= 0.
void checkDiagnosis(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                    const std::vector<oracle::Leaf>& ls, const Percepts& ps, Preference pref, int k,
                    int c, int lump_from = -1) {
  const bool paper = pref == Preference::kPaper;
  auto ranked = oracle::bestConsistent(d, paper, ls, ps, 1);
  Diagnosis g = lump_from < 0 ? diagnose(d, m, b, plan, ps, pref, k)
                              : diagnoseLumping(d, m, b, plan, ps, pref, k, lump_from);
  ASSERT_EQ(g.consistent, !ranked.empty()) << "case " << c;
  if (ranked.empty()) return;
  const oracle::Leaf& w = ranked[0];
  ASSERT_EQ(g.best.world, w.world) << "case " << c;
  ASSERT_EQ(toString(d, g.best.event), toString(d, w.event)) << "case " << c;
  ASSERT_EQ(g.best.probability, w.p) << "case " << c;  // the same products, in the same order
  ASSERT_EQ(g.state, w.state) << "case " << c;
  ASSERT_EQ(g.explained.state(d), w.state) << "case " << c;
  double evidence = 0, same_state = 0;
  for (auto& l : ls)
    if (consistent(d, l.state, ps)) {
      evidence += l.p;
      if (l.state == w.state) same_state += l.p;
    }
  ASSERT_NEAR(g.evidence, evidence, 1e-12) << "case " << c;
  ASSERT_NEAR(g.state_posterior, same_state / evidence, 1e-9) << "case " << c;
  // Alternatives: the most probable other consistent leaves, in map order.
  auto top = oracle::bestConsistent(d, false, ls, ps, static_cast<size_t>(k) + 1);
  std::vector<const oracle::Leaf*> others;
  for (auto& l : top)
    if (!(l.world == w.world && l.event == w.event)) others.push_back(&l);
  if (static_cast<int>(others.size()) > k) others.resize(k);
  ASSERT_EQ(g.alternatives.size(), others.size()) << "case " << c;
  for (size_t i = 0; i < others.size(); ++i) {
    ASSERT_EQ(g.alternatives[i].world, others[i]->world) << "case " << c << " alt " << i;
    ASSERT_EQ(toString(d, g.alternatives[i].event), toString(d, others[i]->event))
        << "case " << c << " alt " << i;
    ASSERT_EQ(g.alternatives[i].probability, others[i]->p) << "case " << c;
  }
}

TEST(Agreement, DiagnosisMatchesLeafEnumeration) {
  rc::Rng r(77);
  int explained = 0, unexplained = 0, ties = 0;
  for (int c = 0; c < 5000; ++c) {
    const rc::Case cs = rc::randomCase(r);
    const Domain& d = cs.d;
    const auto& ls = cs.leaves;
    // Mostly the percepts of a leaf's state, partly unknown; now and then
    // those of an unrelated state.
    const State* leaf = rc::uniform(r, 0, 9) ? cs.randomLeafState(r) : nullptr;
    Percepts ps = rc::observation(d, leaf ? *leaf : rc::state(d, r), r);
    // The compiled percepts agree with the plain check on every leaf.
    PerceptMatcher matcher(d, ps);
    for (auto& l : ls) ASSERT_EQ(matcher.matches(l.state), consistent(d, l.state, ps));
    const int k = rc::uniform(r, 0, 3);
    for (Preference pref : {Preference::kMap, Preference::kPaper}) {
      checkDiagnosis(d, cs.m, cs.b, cs.plan, ls, ps, pref, k, c);
      if (HasFatalFailure()) return;
    }
    auto top = oracle::bestConsistent(d, false, ls, ps, 2);
    (top.empty() ? unexplained : explained)++;
    ties += top.size() == 2 && oracle::sameProbability(top[0].p, top[1].p);
  }
  // The cases cover explained and unexplained observations, and ties.
  EXPECT_GT(explained, 2000);
  EXPECT_GT(unexplained, 50);
  EXPECT_GT(ties, 100);
  std::printf("explained %d, unexplained %d, tied at the top %d\n", explained, unexplained, ties);
}

// Now and then a tower on ground in `b`: a clear payload there onto another.
void stackOnGround(const Domain& d, Belief& b, rc::Rng& r) {
  const int np = d.numPayloads();
  for (auto& w : b.worlds) {
    State& s = w.first;
    const int x = rc::uniform(r, 0, np - 1), y = rc::uniform(r, 0, np - 1);
    if (x != y && s.support(x) == d.ground() && s.clear(x) && s.clear(y) &&
        s.support(y) != State::kHeld && s.bottom(d, y) == d.ground() && s.ee() != x)
      s.setOn(x, y);
  }
}

// Tasks on the first few payloads, one after the other, and some loose
// actions.
Plan taskPlan(const Domain& d, rc::Rng& r) {
  const int np = d.numPayloads(), nl = d.numLandmarks();
  const int named = rc::uniform(r, 1, np);
  int task = 0;
  Plan plan;
  const int length = rc::uniform(r, 0, 10);
  while (static_cast<int>(plan.size()) < length) {
    const int x = rc::uniform(r, 0, 1) ? task++ % named : rc::uniform(r, 0, named - 1);
    const PlaceId y =
        rc::uniform(r, 0, 2) ? d.landmark(rc::uniform(r, 0, nl - 1)) : rc::uniform(r, 0, np - 1);
    switch (rc::uniform(r, 0, 6)) {
      case 0:
        plan.push_back(Action::goTo(rc::uniform(r, 0, 2) ? x : d.l0()));
        break;
      case 1:
        plan.push_back(Action::grasp(x));
        break;
      case 2:
        plan.push_back(Action::moveTo(x, y));
        break;
      default:
        for (Action a :
             {Action::goTo(x), Action::grasp(x), Action::moveTo(x, y), Action::goTo(d.l0())})
          plan.push_back(a);
    }
  }
  plan.resize(length);
  return plan;
}

// A leaf's percepts, with the positions of all payloads, or of most,
// unknown; now and then an unrelated state's.
Percepts partialObservation(const Domain& d, const std::vector<oracle::Leaf>& ls, rc::Rng& r) {
  const State* leaf = rc::uniform(r, 0, 9) && !ls.empty()
                          ? &ls[rc::uniform(r, 0, static_cast<int>(ls.size()) - 1)].state
                          : nullptr;
  Percepts ps = rc::observation(d, leaf ? *leaf : rc::state(d, r), r);
  const bool all = rc::uniform(r, 0, 1);
  for (auto& q : ps)
    if ((q.kind == PerceptKind::kIsOn || q.kind == PerceptKind::kIsClear) &&
        (all || rc::uniform(r, 0, 3)))
      q.value = PerceptValue::kUnknown;
  return ps;
}

// Whether lumping relabels consistent final states of `ls`, and whether it
// merges distinct ones.
std::pair<bool, bool> lumpingEffect(const Domain& d, const Belief& b, const Plan& plan,
                                    const Percepts& ps, const std::vector<oracle::Leaf>& ls) {
  const DeadPayloads dead(d, b, plan, ps);
  std::set<std::vector<int8_t>> states, forms;
  bool relabeled = false;
  for (auto& x : ls) {
    if (!consistent(d, x.state, ps)) continue;
    std::vector<uint64_t> words((x.state.packedSize() + 7) / 8, 0);
    PackedState packed{reinterpret_cast<int8_t*>(words.data()), x.state.numPayloads()};
    x.state.pack(packed.bytes);
    states.emplace(packed.bytes, packed.bytes + x.state.packedSize());
    relabeled = dead.canonicalise(packed, plan.size()) || relabeled;
    forms.emplace(packed.bytes, packed.bytes + x.state.packedSize());
  }
  return {relabeled, forms.size() < states.size()};
}

// Partial observations of worlds of up to six payloads where plans name a
// few of them: the payloads they are done with become dead and their
// permutations are lumped, from the initial worlds on or from a layer on.
TEST(Agreement, LumpedDiagnosisMatchesLeafEnumeration) {
  rc::Rng r(4242);
  int relabeling = 0, merging = 0;
  for (int c = 0; c < 3000; ++c) {
    std::vector<std::string> p, l;
    const int np = rc::uniform(r, 2, 6), nl = rc::uniform(r, 1, 4);
    for (int i = 1; i <= np; ++i) p.push_back(rc::named('p', i));
    for (int i = 1; i <= nl; ++i) l.push_back(rc::named('l', i));
    const Domain d(p, l);
    const FailureModel m = rc::model(d, r);
    Belief b = rc::belief(d, r);
    stackOnGround(d, b, r);
    const Plan plan = taskPlan(d, r);
    const auto ls = oracle::leaves(d, m, b, plan);
    const Percepts ps = partialObservation(d, ls, r);
    const int k = rc::uniform(r, 0, 4);
    const int lump_from = rc::uniform(r, 0, 2) ? 0 : rc::uniform(r, 1, 8);
    for (Preference pref : {Preference::kMap, Preference::kPaper}) {
      checkDiagnosis(d, m, b, plan, ls, ps, pref, k, c, lump_from);
      if (HasFatalFailure()) return;
    }
    const auto [relabeled, merged] = lumpingEffect(d, b, plan, ps, ls);
    relabeling += relabeled;
    merging += merged;
  }
  EXPECT_GT(relabeling, 250);
  EXPECT_GT(merging, 25);
  std::printf("cases whose final states lumping relabels %d, merges %d\n", relabeling, merging);
}

}  // namespace
}  // namespace pegaso
