// The tables the passes keep between calls (scratch.h): a pass after a
// larger one, of another domain, gives what it gives alone; a pass run from
// inside another's goal gets tables of its own.
#include "reasoning/internal/scratch.h"

#include <gtest/gtest.h>

#include "reasoning/diagnosis.h"
#include "reasoning/expected_probability.h"
#include "tests/reasoning/expect_same.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::state;

// Five payloads and a twelve-step plan: some eight thousand leaves.
struct Larger {
  Domain d{{"p1", "p2", "p3", "p4", "p5"}, {"l1", "l2", "l3", "l4"}};
  FailureModel m = fixtures::defaults(d);
  State s0 = state(d, {{{"l1", {"p1", "p2", "p3"}}, {"l2", {"p4", "p5"}}}, {}, "", "l0"});
  Plan plan = parsePlan(d,
                        "goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0); "
                        "goTo(p5); grasp(p5); moveTo(p5,p3); goTo(l0); "
                        "goTo(p2); grasp(p2); moveTo(p2,l4); goTo(l0)");
  Percepts seen() const {
    Percepts ps = perceptsOf(d, idealOutcome(d, s0, plan));
    for (auto& p : ps)
      if (p.kind == PerceptKind::kIsOn) p.value = PerceptValue::kUnknown;
    return ps;
  }
};

class ScratchTest : public fixtures::ThreeByThree {
 protected:
  State s0 = stacked();
  Plan unstack = parsePlan(d, "goTo(p2); grasp(p2); moveTo(p2,l2); goTo(l0)");
  Larger big;
};

TEST_F(ScratchTest, APassAfterALargerOneGivesWhatItGivesAlone) {
  auto goal = idealGoal(d, idealOutcome(d, s0, unstack));
  const PlanEvaluation alone = evaluatePlan(d, m, Belief::known(s0), unstack, goal);
  const Percepts seen = perceptsOf(d, idealOutcome(d, s0, unstack));
  const Diagnosis first =
      diagnoseLumping(d, m, Belief::known(s0), unstack, seen, Preference::kPaper, 3, 0);

  const PlanEvaluation large =
      evaluatePlan(big.d, big.m, Belief::known(big.s0), big.plan,
                   idealGoal(big.d, idealOutcome(big.d, big.s0, big.plan)));
  EXPECT_GT(large.leaves, 100 * alone.leaves);
  const Diagnosis large_dx = diagnoseLumping(big.d, big.m, Belief::known(big.s0), big.plan,
                                             big.seen(), Preference::kPaper, 3, 0);
  EXPECT_TRUE(large_dx.consistent);

  const PlanEvaluation again = evaluatePlan(d, m, Belief::known(s0), unstack, goal);
  EXPECT_EQ(again.ep, alone.ep);
  EXPECT_EQ(again.leaves, alone.leaves);
  expectSame(diagnoseLumping(d, m, Belief::known(s0), unstack, seen, Preference::kPaper, 3, 0),
             first);
  // And the larger pass, after the small one, as before.
  const PlanEvaluation large_again =
      evaluatePlan(big.d, big.m, Belief::known(big.s0), big.plan,
                   idealGoal(big.d, idealOutcome(big.d, big.s0, big.plan)));
  EXPECT_EQ(large_again.ep, large.ep);
  EXPECT_EQ(large_again.leaves, large.leaves);
  expectSame(diagnoseLumping(big.d, big.m, Belief::known(big.s0), big.plan, big.seen(),
                             Preference::kPaper, 3, 0),
             large_dx);
}

TEST_F(ScratchTest, APassInsideAGoalHasTablesOfItsOwn) {
  const auto inner_goal = idealGoal(big.d, idealOutcome(big.d, big.s0, big.plan));
  const double inner = evaluatePlan(big.d, big.m, Belief::known(big.s0), big.plan, inner_goal).ep;
  const auto on_l2 = onAtomsGoal({{p2, l2}});
  const PlanEvaluation plain = evaluatePlan(d, m, Belief::known(s0), unstack, on_l2);
  int nested = 0;
  // The same goal, which runs the larger pass each time it is asked.
  auto asking = [&](const State& s) {
    ++nested;
    EXPECT_EQ(evaluatePlan(big.d, big.m, Belief::known(big.s0), big.plan, inner_goal).ep, inner);
    return on_l2(s);
  };
  const PlanEvaluation e = evaluatePlan(d, m, Belief::known(s0), unstack, asking);
  EXPECT_GT(nested, 0);
  EXPECT_EQ(e.ep, plain.ep);
  EXPECT_EQ(e.leaves, plain.leaves);
}

TEST(Scratch, HeldTablesAreNotShared) {
  struct Tables {
    int value = 0;
    size_t capacityBytes() const { return 0; }
  };
  Scratch<Tables> outer;
  outer->value = 7;
  {
    Scratch<Tables> inner;
    EXPECT_NE(&*inner, &*outer);
    inner->value = 1;
  }
  EXPECT_EQ(outer->value, 7);
}

TEST(Scratch, AReleasedTableIsTheThreadsNextOne) {
  struct Tables {
    int value = 0;
    size_t capacityBytes() const { return 0; }
  };
  Tables* first = nullptr;
  {
    Scratch<Tables> a;
    first = &*a;
    a->value = 3;
  }
  Scratch<Tables> b;
  EXPECT_EQ(&*b, first);
  EXPECT_EQ(b->value, 3);  // kept: each pass resets what it uses
}

TEST(Scratch, TablesOverTheLimitAreLetGo) {
  struct Tables {
    size_t bytes = 0;
    size_t capacityBytes() const { return bytes; }
  };
  {
    Scratch<Tables> a;
    a->bytes = kKeptScratchBytes + 1;
  }
  Scratch<Tables> b;
  EXPECT_EQ(b->bytes, 0u);
}

}  // namespace
}  // namespace pegaso
