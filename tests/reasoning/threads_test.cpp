// The forward passes from several threads at once (as a Monte Carlo runs
// them): each thread's tables are its own (scratch.h), so every thread gets
// what one thread alone gets, pass after pass.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "reasoning/diagnosis.h"
#include "reasoning/expected_probability.h"
#include "tests/reasoning/expect_same.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::state;

// What one thread computes: EP, its leaves, the literal goal's EP and two
// diagnoses (with and without lumping), of a world given by its towers.
struct Answers {
  double ep = 0, leaves = 0, literal_ep = 0;
  Diagnosis plain, lumped;
};

struct Case {
  Domain d;
  State s0;
  Plan plan;
  Case(Domain domain, const Towers& start, const std::string& steps)
      : d(std::move(domain)), s0(state(d, start)), plan(parsePlan(d, steps)) {}

  Answers run() const {
    const FailureModel m = fixtures::defaults(d);
    const Belief b = Belief::known(s0);
    const State ideal = idealOutcome(d, s0, plan);
    Answers a;
    const PlanEvaluation e = evaluatePlan(d, m, b, plan, idealGoal(d, ideal));
    a.ep = e.ep;
    a.leaves = e.leaves;
    a.literal_ep = literalGoalProbability(d, m, b, plan, idealGoalLiterals(d, ideal));
    Percepts seen = perceptsOf(d, ideal);
    // The On percepts unknown: many leaves agree with the others.
    for (auto& p : seen)
      if (p.kind == PerceptKind::kIsOn) p.value = PerceptValue::kUnknown;
    a.plain = diagnose(d, m, b, plan, seen, Preference::kMap, 3);
    a.lumped = diagnoseLumping(d, m, b, plan, seen, Preference::kPaper, 3, 0);
    return a;
  }
};

void expectSame(const Answers& a, const Answers& b) {
  EXPECT_EQ(a.ep, b.ep);
  EXPECT_EQ(a.leaves, b.leaves);
  EXPECT_EQ(a.literal_ep, b.literal_ep);
  expectSame(a.plain, b.plain);
  expectSame(a.lumped, b.lumped);
}

TEST(Threads, EachThreadGetsWhatOneThreadAloneGets) {
  // A small world and a larger one (some eight thousand leaves): threads
  // alternate between them, so tables grow and are reused in every thread.
  const std::vector<Case> cases = {
      Case(fixtures::threeByThree(), {{{"l1", {"p1", "p2"}}}, {"p3"}, "", "l0"},
           "goTo(p2); grasp(p2); moveTo(p2,l2); goTo(l0)"),
      Case(Domain({"p1", "p2", "p3", "p4", "p5"}, {"l1", "l2", "l3", "l4"}),
           {{{"l1", {"p1", "p2", "p3"}}, {"l2", {"p4", "p5"}}}, {}, "", "l0"},
           "goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0); goTo(p5); grasp(p5); "
           "moveTo(p5,p3); goTo(l0); goTo(p2); grasp(p2); moveTo(p2,l4); goTo(l0)"),
  };
  std::vector<Answers> alone;
  for (const Case& c : cases) alone.push_back(c.run());
  ASSERT_GT(alone[1].leaves, 100 * alone[0].leaves);
  ASSERT_TRUE(alone[1].lumped.consistent);

  constexpr int kThreads = 4, kRounds = 3;
  // Each thread's answers, case by case, round by round.
  std::vector<std::vector<Answers>> got(kThreads);
  {
    std::vector<std::jthread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&cases, &got, t] {
        for (int r = 0; r < kRounds; ++r)
          for (size_t i = 0; i < cases.size(); ++i)
            got[t].push_back(cases[(i + t) % cases.size()].run());
      });
  }
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(got[t].size(), kRounds * cases.size());
    for (size_t k = 0; k < got[t].size(); ++k) {
      SCOPED_TRACE("thread " + std::to_string(t) + ", pass " + std::to_string(k));
      expectSame(got[t][k], alone[(k + t) % cases.size()]);
    }
  }
}

}  // namespace
}  // namespace pegaso
