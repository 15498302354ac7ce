// The dynamic programs against the leaf oracle on thousands of random
// (world, plan, observation) cases: EP within 1e-12, the same counts.
#include <gtest/gtest.h>

#include "reasoning/expected_probability.h"
#include "tests/reasoning/leaf_oracle.h"
#include "tests/reasoning/random_cases.h"

namespace pegaso {
namespace {

namespace rc = random_cases;

TEST(Agreement, ExpectedProbabilityMatchesLeafEnumeration) {
  rc::Rng r(20240611);
  int cases = 0;
  for (int c = 0; c < 3000; ++c) {
    Domain d = rc::domain(r);
    FailureModel m = rc::model(d, r);
    Belief b = rc::belief(d, r);
    Plan plan = rc::plan(d, r, rc::uniform(r, 0, 6));
    auto ls = oracle::leaves(d, m, b, plan);
    // A random goal: the state of a random leaf, else the ideal outcome.
    State target = ls.empty() ? idealOutcome(d, b.worlds[0].first, plan)
                              : ls[rc::uniform(r, 0, static_cast<int>(ls.size()) - 1)].state;
    auto goal = idealGoal(d, target);
    auto value = [](const State& s) { return static_cast<double>(s.ee() + s.holding()); };
    PlanEvaluation e = evaluatePlan(d, m, b, plan, goal, value);
    double total = 0, ev = 0;
    for (auto& l : ls) {
      total += l.p;
      ev += l.p * value(l.state);
    }
    ASSERT_NEAR(total, 1.0, 1e-12) << "case " << c;
    ASSERT_NEAR(e.ep, oracle::expectedProbability(ls, goal), 1e-12) << "case " << c;
    ASSERT_NEAR(e.expected_value, ev, 1e-12 * (1 + std::abs(ev))) << "case " << c;
    ASSERT_EQ(e.leaves, static_cast<double>(ls.size())) << "case " << c;
    cases += ls.size() > 1;
  }
  EXPECT_GT(cases, 2000);  // most cases branch
}

}  // namespace
}  // namespace pegaso
