// goTo(y) needs y clear (docs/theory.md, "Control actions"): a payload under
// another, or a landmark with a tower on it, is a forced failure, and the
// event tree, EP, the final states and diagnosis all see it so.
//
// World: p1, p2, p3 and l1, l2, l3, the default model. From l1: [p1, p2, p3]
// (the arm at l0), the plan goTo(p3); grasp(p3); goTo(p2) has, by hand:
//   <0,goTo(p3)> none 0.035, slip 0.015: grasp(p3) forced, goTo(p2) forced
//     (p3 is on p2)                                              2 leaves
//   <1,goTo(p3)> 0.95, then grasp(p3):
//     succeeds 0.9: p3 held, goTo(p2) forced                     1 leaf
//     fails, none 0.03: p3 still on p2, goTo(p2) forced          1 leaf
//     fails, fall(p3) 0.06, shift(p3,l2), shift(p3,l3) 0.005 each: p2 is
//       clear, goTo(p2) three ways                       3 * 3 = 9 leaves
//   In all 13 leaves. EEAt(p2) at the end: 0.95 * 0.07 * 0.95 = 0.063175.
#include <gtest/gtest.h>

#include "reasoning/diagnosis.h"
#include "reasoning/expected_probability.h"
#include "tests/reasoning/fixtures.h"
#include "tests/reasoning/leaf_oracle.h"

namespace pegaso {
namespace {

using fixtures::kYes;
using fixtures::state;

class UnreachableGoTo : public fixtures::ThreeByThree {
 protected:
  State tower = state(d, {{{"l1", {"p1", "p2", "p3"}}}, {}, "", "l0"});
  Plan after_grasp = parsePlan(d, "goTo(p3); grasp(p3); goTo(p2)");
};

TEST_F(UnreachableGoTo, IsAForcedFailureWithNoExogenousAction) {
  for (PlaceId y : {p1, p2, l1}) {
    const auto os = m.outcomes(d, tower, Action::goTo(y));
    ASSERT_EQ(os.size(), 1u) << d.name(y);
    EXPECT_FALSE(os[0].success);
    EXPECT_TRUE(os[0].forced);
    EXPECT_EQ(os[0].exogenous.type, ExogenousType::kNone);
    EXPECT_EQ(os[0].p, 1.0);
    EXPECT_EQ(m.successProbability(d, tower, Action::goTo(y)), 0.0);
  }
  EXPECT_EQ(m.outcomes(d, tower, Action::goTo(p3)).size(), 3u);  // the top
  EXPECT_EQ(m.outcomes(d, tower, Action::goTo(l2)).size(), 3u);  // a clear landmark
}

TEST_F(UnreachableGoTo, ACoveredPayloadIsOneLeafOfProbabilityOne) {
  const State s0 = stacked();  // p2 on p1
  const Plan plan = parsePlan(d, "goTo(p1)");
  const auto leaves = oracle::leaves(d, m, Belief::known(s0), plan);
  ASSERT_EQ(leaves.size(), 1u);
  EXPECT_EQ(toString(d, leaves[0].event), "<0,goTo(p1)>");
  EXPECT_EQ(leaves[0].p, 1.0);
  EXPECT_EQ(leaves[0].state, s0);
  EXPECT_EQ(idealOutcome(d, s0, plan), s0);
  auto atP1 = [&](const State& s) { return s.ee() == p1; };
  PlanEvaluation e = evaluatePlan(d, m, Belief::known(s0), plan, atP1);
  EXPECT_EQ(e.leaves, 1.0);
  EXPECT_EQ(e.ep, 0.0);
  const auto finals = finalStates(d, m, Belief::known(s0), plan);
  ASSERT_EQ(finals.size(), 1u);
  EXPECT_EQ(finals[0], std::make_pair(s0, 1.0));
  EXPECT_EQ(optimalHistoryAccuracy(d, m, Belief::known(s0), plan), 1.0);
}

TEST_F(UnreachableGoTo, AfterAFailedGraspThePayloadUnderIsForced) {
  const Belief b = Belief::known(tower);
  const auto leaves = oracle::leaves(d, m, b, after_grasp);
  EXPECT_EQ(leaves.size(), 13u);
  for (const auto& leaf : leaves) {
    if (leaf.state.support(p3) != p2) continue;  // p3 still on p2: goTo(p2) was forced
    EXPECT_EQ(leaf.event.back(), Step::failed(Action::goTo(p2))) << toString(d, leaf.event);
  }
  auto atP2 = [&](const State& s) { return s.ee() == p2; };
  PlanEvaluation e = evaluatePlan(d, m, b, after_grasp, atP2);
  EXPECT_EQ(e.leaves, 13.0);
  EXPECT_NEAR(e.ep, 0.95 * 0.07 * 0.95, 1e-15);
  EXPECT_NEAR(e.ep, oracle::expectedProbability(leaves, atP2), 1e-15);
  EXPECT_NEAR(literalGoalProbability(d, m, b, after_grasp, {Percept::isEEAt(p2, kYes)}), e.ep,
              1e-15);
}

TEST_F(UnreachableGoTo, DiagnosisExplainsTheEndEffectorStillAtTheTop) {
  // Seen: nothing moved, the end effector at p3. Only the failed grasp with
  // no exogenous action, then the forced goTo(p2), explains it.
  State seen = tower;
  seen.setEE(p3);
  const Belief b = Belief::known(tower);
  for (int lump_from : {kLumpFromStates, 0}) {
    Diagnosis g =
        diagnoseLumping(d, m, b, after_grasp, perceptsOf(d, seen), Preference::kMap, 4, lump_from);
    ASSERT_TRUE(g.consistent);
    EXPECT_EQ(toString(d, g.best.event), "<1,goTo(p3)>; <0,grasp(p3)>; <0,goTo(p2)>");
    EXPECT_NEAR(g.best.probability, 0.95 * 0.03, 1e-15);
    EXPECT_NEAR(g.best.posterior, 1.0, 1e-12);
    EXPECT_TRUE(g.alternatives.empty());
    EXPECT_EQ(g.state, seen);
  }
  // The end effector at p2 with p3 on it is no leaf at all.
  State under = tower;
  under.setEE(p2);
  EXPECT_FALSE(diagnose(d, m, b, after_grasp, perceptsOf(d, under)).consistent);
}

}  // namespace
}  // namespace pegaso
