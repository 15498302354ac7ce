// A worked example with the paper's numbers, computed by hand.
//
// World: payloads p1, p2; landmarks l1, l2, l3. Initially l1: [p1, p2]
// (p2 on p1), the arm at l0 holding nothing. Model (docs/theory.md's defaults):
//   success  goTo 0.95, grasp 0.90, moveTo 0.90;
//   after a genuine failure of grasp(x):  fall(x) 0.6, shift(x, l) 0.1 split
//     evenly over the clear landmarks (here l2 and l3: 0.05 each), none 0.3;
//   after moveTo(x, y): fall(x) 0.4, slip 0.2, none 0.4;
//   after goTo(y): slip 0.3, none 0.7.
// Plan (the paper's unstack task): goTo(p2); grasp(p2); moveTo(p2,l3); goTo(l0).
//
// The event tree, by hand:
//   goTo(p2) fails (0.05: none 0.035, slip 0.015): grasp(p2) and moveTo are
//     then impossible (forced failures, probability 1, no exogenous action),
//     goTo(l0) has its three outcomes: 2 * 3 = 6 leaves.
//   goTo(p2) succeeds (0.95), then grasp(p2):
//     succeeds (0.9), then moveTo(p2,l3):
//       succeeds (0.9): goTo(l0) three ways                       3 leaves
//       fails, none (0.04) or slip (0.02): p2 still held, goTo(l0)
//         impossible (forced)                                       2 leaves
//       fails, fall(p2) (0.04): p2 on ground, the arm lost (it was at p2),
//         goTo(l0) three ways                                       3 leaves
//     fails (0.1): none 0.03, fall(p2) 0.06, shift(p2,l2) 0.005,
//       shift(p2,l3) 0.005; moveTo is then impossible (forced), goTo(l0)
//       three ways                                          4 * 3 = 12 leaves
//   In all 6 + 8 + 12 = 26 leaves.
//
// EP of the plan's ideal outcome (on(p1,l1) & on(p2,l3), nothing held): the
// leaves where p2 ends on l3 are all-succeed up to moveTo, and the failed
// grasp that shifted p2 onto l3 (goTo(l0) does not matter in either):
//   EP = 0.95 * (0.9 * 0.9 + 0.1 * 0.05) = 0.95 * 0.815 = 0.77425.
// EP of badPosition(p2) (p2 on ground):
//   0.95 * 0.9 * 0.1 * 0.4 + 0.95 * 0.1 * 0.6 = 0.0342 + 0.057 = 0.0912.
#include <gtest/gtest.h>

#include "reasoning/diagnosis.h"
#include "reasoning/expected_probability.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::id;
using fixtures::state;

class WorkedExample : public ::testing::Test {
 protected:
  Domain d{{"p1", "p2"}, {"l1", "l2", "l3"}};
  FailureModel m = fixtures::defaults(d);
  State s0 = state(d, {{{"l1", {"p1", "p2"}}}, {}, "", "l0"});
  Belief b = Belief::known(s0);
  Plan plan = parsePlan(d, "goTo(p2); grasp(p2); moveTo(p2,l3); goTo(l0)");
  PlaceId p2 = id(d, "p2");
};

TEST_F(WorkedExample, ExpectedProbability) {
  PlanEvaluation e = evaluatePlan(d, m, b, plan, idealGoal(d, idealOutcome(d, s0, plan)));
  EXPECT_NEAR(e.ep, 0.77425, 1e-12);
  EXPECT_EQ(e.leaves, 26.0);
  Percepts literals = idealGoalLiterals(d, idealOutcome(d, s0, plan));
  EXPECT_NEAR(literalGoalProbability(d, m, b, plan, literals), 0.77425, 1e-12);
  auto fallen = [&](const State& s) { return s.badPosition(d, p2); };
  EXPECT_NEAR(evaluatePlan(d, m, b, plan, fallen).ep, 0.0912, 1e-12);
}

// Seen after the plan: p2 on ground, p1 on l1, nothing held, the arm at l0.
// The arm is at l0 only if goTo(l0) succeeded (0.95) after p2 fell (a fall
// loses the arm, which was at p2). Two leaves explain it:
//   A = <1,goTo(p2)> <0,grasp(p2)> fall(p2) <0,moveTo(p2,l3)> <1,goTo(l0)>
//       P = 0.95 * (0.1 * 0.6) * 1 * 0.95 = 0.05415
//       (the moveTo is a forced failure: nothing is held);
//   B = <1,goTo(p2)> <1,grasp(p2)> <0,moveTo(p2,l3)> fall(p2) <1,goTo(l0)>
//       P = 0.95 * 0.9 * (0.1 * 0.4) * 0.95 = 0.03249.
// P(percepts) = 0.08664. map takes A (posterior 0.05415 / 0.08664 = 0.625);
// paper takes B: both have one exogenous action, but A has two failed
// actions and B one. Both reach the seen state: its posterior is 1.
TEST_F(WorkedExample, MapAndPaperChooseDifferently) {
  State seen = state(d, {{{"l1", {"p1"}}}, {"p2"}, "", "l0"});
  Percepts ps = perceptsOf(d, seen);
  const std::string a = "<1,goTo(p2)>; <0,grasp(p2)>; fall(p2); <0,moveTo(p2,l3)>; <1,goTo(l0)>";
  const std::string bb = "<1,goTo(p2)>; <1,grasp(p2)>; <0,moveTo(p2,l3)>; fall(p2); <1,goTo(l0)>";

  Diagnosis map = diagnose(d, m, b, plan, ps, Preference::kMap, 3);
  ASSERT_TRUE(map.consistent);
  EXPECT_EQ(toString(d, map.best.event), a);
  EXPECT_NEAR(map.best.probability, 0.05415, 1e-12);
  EXPECT_NEAR(map.evidence, 0.08664, 1e-12);
  EXPECT_NEAR(map.best.posterior, 0.625, 1e-12);
  EXPECT_NEAR(map.state_posterior, 1.0, 1e-12);
  EXPECT_EQ(map.state, seen);
  EXPECT_EQ(toString(d, map.explained.history), "<1,goTo(p2)>; fall(p2); <1,goTo(l0)>");
  ASSERT_EQ(map.alternatives.size(), 1u);
  EXPECT_EQ(toString(d, map.alternatives[0].event), bb);
  EXPECT_NEAR(map.alternatives[0].probability, 0.03249, 1e-12);

  Diagnosis paper = diagnose(d, m, b, plan, ps, Preference::kPaper, 3);
  ASSERT_TRUE(paper.consistent);
  EXPECT_EQ(toString(d, paper.best.event), bb);
  EXPECT_NEAR(paper.best.posterior, 0.375, 1e-12);
  ASSERT_EQ(paper.alternatives.size(), 1u);
  EXPECT_EQ(toString(d, paper.alternatives[0].event), a);
}

// Seen: the ideal outcome. All succeed: 0.95 * 0.9 * 0.9 * 0.95 = 0.731025;
// or the grasp failed and p2 was shifted onto l3:
// 0.95 * (0.1 * 0.05) * 1 * 0.95 = 0.0045125. Both preferences take the
// first (no exogenous action, no failure, most probable); its posterior is
// 0.731025 / 0.7355375.
TEST_F(WorkedExample, TheIdealOutcomeIsExplainedBySuccess) {
  Percepts ps = perceptsOf(d, idealOutcome(d, s0, plan));
  for (Preference pref : {Preference::kMap, Preference::kPaper}) {
    Diagnosis g = diagnose(d, m, b, plan, ps, pref, 1);
    ASSERT_TRUE(g.consistent);
    EXPECT_EQ(toString(d, g.best.event),
              "<1,goTo(p2)>; <1,grasp(p2)>; <1,moveTo(p2,l3)>; <1,goTo(l0)>");
    EXPECT_NEAR(g.best.probability, 0.731025, 1e-12);
    EXPECT_NEAR(g.best.posterior, 0.731025 / 0.7355375, 1e-12);
    EXPECT_EQ(toString(d, g.alternatives.at(0).event),
              "<1,goTo(p2)>; <0,grasp(p2)>; shift(p2,l3); <0,moveTo(p2,l3)>; <1,goTo(l0)>");
  }
}

// Seen only that p2 is on l3: the consistent mass is the EP above, 0.77425.
// The explained state (arm at l0) gathers the goTo(l0) successes of both
// ways: 0.95 * 0.77425, a posterior of exactly 0.95.
TEST_F(WorkedExample, APartialObservation) {
  Percepts ps = {Percept::isOn(p2, id(d, "l3"), PerceptValue::kTrue)};
  Diagnosis g = diagnose(d, m, b, plan, ps);
  ASSERT_TRUE(g.consistent);
  EXPECT_NEAR(g.evidence, 0.77425, 1e-12);
  EXPECT_NEAR(g.state_posterior, 0.95, 1e-12);
  EXPECT_EQ(g.state, idealOutcome(d, s0, plan));
}

}  // namespace
}  // namespace pegaso
