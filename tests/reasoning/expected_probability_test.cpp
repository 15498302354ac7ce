// Expected probability: ideal outcomes, default goals, priors over worlds,
// expected values and the safety order.
#include "reasoning/expected_probability.h"

#include <gtest/gtest.h>

#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::state;

class ExpectedProbabilityTest : public fixtures::ThreeByThree {
 protected:
  State s0 = stacked();
  Plan unstack = parsePlan(d, "goTo(p2); grasp(p2); moveTo(p2,l2); goTo(l0)");
};

TEST_F(ExpectedProbabilityTest, TheIdealOutcomeSkipsImpossibleSteps) {
  EXPECT_EQ(idealOutcome(d, s0, unstack),
            state(d, {{{"l1", {"p1"}}, {"l2", {"p2"}}}, {"p3"}, "", "l0"}));
  // goTo(p1) is impossible (p2 is on it): no effect, and grasp and moveTo then neither.
  Plan blocked = parsePlan(d, "goTo(p1); grasp(p1); moveTo(p1,l2)");
  EXPECT_EQ(idealOutcome(d, s0, blocked), s0);
  // grasp(p3) after goTo(p2) is impossible (the end effector is at p2).
  Plan elsewhere = parsePlan(d, "goTo(p2); grasp(p3); moveTo(p3,l2)");
  EXPECT_EQ(idealOutcome(d, s0, elsewhere), state(d, {{{"l1", {"p1", "p2"}}}, {"p3"}, "", "p2"}));
}

TEST_F(ExpectedProbabilityTest, TheDefaultGoalIsOnAndHoldingNotTheEndEffector) {
  State ideal = idealOutcome(d, s0, unstack);
  auto goal = idealGoal(d, ideal);
  State lost = ideal;
  lost.setEE(d.lost());
  EXPECT_TRUE(goal(ideal));
  EXPECT_TRUE(goal(lost));
  EXPECT_FALSE(goal(s0));
  State held = holdingP2();
  EXPECT_TRUE(idealGoal(d, held)(held));
  State dropped = held;
  dropped.setOn(p2, d.ground());
  dropped.setHolding(State::kNone);
  EXPECT_FALSE(idealGoal(d, held)(dropped));
  EXPECT_EQ(goalText(d, onAtomsOf(d, ideal)), "on(p1,l1) & on(p2,l2) & on(p3,ground)");
  EXPECT_EQ(goalText(d, onAtomsOf(d, held), held.holding()),
            "on(p1,l1) & on(p3,ground) & holding(p2)");
  EXPECT_EQ(goalText(d, {}), "true");
  EXPECT_TRUE(onAtomsGoal({{p2, l2}})(ideal));
  EXPECT_FALSE(onAtomsGoal({{p2, l2}, {p1, p2}})(ideal));
}

TEST_F(ExpectedProbabilityTest, AnEmptyPlanHasOneLeaf) {
  PlanEvaluation e = evaluatePlan(d, m, Belief::known(s0), {}, idealGoal(d, s0));
  EXPECT_EQ(e.ep, 1.0);
  EXPECT_EQ(e.leaves, 1.0);
  EXPECT_EQ(evaluatePlan(d, m, Belief::known(s0), {}, onAtomsGoal({{p2, l2}})).ep, 0.0);
}

TEST_F(ExpectedProbabilityTest, APriorOverWorldsWeighsTheirEP) {
  // In the second world p2 already lies on l2: the plan grasps it there and
  // puts it back.
  State other = state(d, {{{"l1", {"p1"}}, {"l2", {"p2"}}}, {"p3"}, "", "l0"});
  auto goal = onAtomsGoal({{p2, l2}});
  double a = evaluatePlan(d, m, Belief::known(s0), unstack, goal).ep;
  double b = evaluatePlan(d, m, Belief::known(other), unstack, goal).ep;
  Belief both = Belief::weighted({{s0, 3}, {other, 1}});
  EXPECT_DOUBLE_EQ(both.worlds[0].second, 0.75);
  PlanEvaluation e = evaluatePlan(d, m, both, unstack, goal);
  EXPECT_NEAR(e.ep, 0.75 * a + 0.25 * b, 1e-15);
  EXPECT_GT(e.leaves, evaluatePlan(d, m, Belief::known(s0), unstack, goal).leaves);
}

TEST_F(ExpectedProbabilityTest, ExpectedValueAndSafety) {
  // The expected number of payloads on l2 is the probability that p2 ends there.
  auto onL2 = [&](const State& s) {
    double n = 0;
    for (int x = 0; x < d.numPayloads(); ++x) n += s.support(x) == l2;
    return n;
  };
  PlanEvaluation e = evaluatePlan(d, m, Belief::known(s0), unstack, onAtomsGoal({{p2, l2}}), onL2);
  EXPECT_NEAR(e.expected_value, e.ep, 1e-15);
  // Stopping after the grasp is less safe for the same goal.
  Plan shorter(unstack.begin(), unstack.begin() + 2);
  PlanEvaluation f = evaluatePlan(d, m, Belief::known(s0), shorter, onAtomsGoal({{p2, l2}}));
  EXPECT_TRUE(saferThan(e, f));
  EXPECT_FALSE(saferThan(f, e));
  EXPECT_GT(f.ep, 0);  // a failed grasp may shift p2 onto l2
}

TEST_F(ExpectedProbabilityTest, OptimalHistoryAccuracyOfACertainPlanIsOne) {
  ModelSpec sure;
  sure.goTo.p = sure.grasp.p = sure.moveTo.p = 1.0;
  FailureModel certain = FailureModel::fromSpec(d, sure);
  EXPECT_EQ(optimalHistoryAccuracy(d, certain, Belief::known(s0), unstack), 1.0);
  double a = optimalHistoryAccuracy(d, m, Belief::known(s0), unstack);
  EXPECT_GT(a, 0.77);
  EXPECT_LT(a, 1.0);
}

}  // namespace
}  // namespace pegaso
