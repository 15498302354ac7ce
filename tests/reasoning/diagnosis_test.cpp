// Diagnosis: the tie order, unknown percepts, unexplained observations,
// several initial worlds and the alternatives.
#include "reasoning/diagnosis.h"

#include <gtest/gtest.h>

#include "reasoning/error.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::id;
using fixtures::kNo;
using fixtures::kYes;
using fixtures::state;

std::string history(const Domain& d, const Diagnosis& g) { return toString(d, g.best.event); }

TEST(Preference, Names) {
  EXPECT_EQ(parsePreference("map"), Preference::kMap);
  EXPECT_EQ(parsePreference("paper"), Preference::kPaper);
  EXPECT_STREQ(preferenceName(Preference::kPaper), "paper");
  EXPECT_THROW(parsePreference("MAP"), InputError);
}

// One payload and two landmarks under a model of the test's own.
struct OnePayload {
  Domain d{{"p1"}, {"l1", "l2"}};
  Diagnosis run(const ModelSpec& spec, const Towers& start, const char* plan, const Percepts& seen,
                int k = 0) const {
    return diagnose(d, FailureModel::fromSpec(d, spec), Belief::known(state(d, start)),
                    parsePlan(d, plan), seen, Preference::kMap, k);
  }
};

// goTo succeeds with 0.25 and never slips: <1,goTo(l1)>; <0,goTo(l1)> and
// <0,goTo(l1)>; <1,goTo(l1)> both end at l1 with P = 0.25 * 0.75 = 0.1875,
// one failure and no exogenous action each; both successes (0.0625) are
// less probable. The first differing step decides: success first. (p1 lies
// on ground here and in the next test: goTo reaches only clear landmarks.)
TEST(TieOrder, SuccessBeforeFailure) {
  OnePayload w;
  ModelSpec spec;
  spec.goTo.p = 0.25;
  spec.slip_after_goTo = 0;
  Diagnosis g = w.run(spec, {{}, {"p1"}, "", "l0"}, "goTo(l1); goTo(l1)",
                      {Percept::isEEAt(id(w.d, "l1"), kYes)});
  ASSERT_TRUE(g.consistent);
  EXPECT_EQ(history(w.d, g), "<1,goTo(l1)>; <0,goTo(l1)>");
  EXPECT_DOUBLE_EQ(g.best.probability, 0.1875);
  EXPECT_DOUBLE_EQ(g.evidence, 0.1875 * 2 + 0.0625);
}

// goTo always fails and slips with 0.5: <0,goTo(l1)>; slip; <0,goTo(l2)>
// and <0,goTo(l1)>; <0,goTo(l2)>; slip both lose the end effector with
// P = 0.25, one exogenous action and two failures. "none" comes before slip.
TEST(TieOrder, NoneBeforeAnExogenousAction) {
  OnePayload w;
  ModelSpec spec;
  spec.goTo.p = 0;
  spec.slip_after_goTo = 0.5;
  Diagnosis g = w.run(spec, {{}, {"p1"}, "", "l0"}, "goTo(l1); goTo(l2)",
                      {Percept::isEEAt(w.d.lost(), kYes)}, 2);
  const Domain& d = w.d;
  EXPECT_EQ(history(d, g), "<0,goTo(l1)>; <0,goTo(l2)>; slip");
  // Alternatives in the order of map: the other single slip, then the double one.
  ASSERT_EQ(g.alternatives.size(), 2u);
  EXPECT_EQ(toString(d, g.alternatives[0].event), "<0,goTo(l1)>; slip; <0,goTo(l2)>");
  EXPECT_EQ(toString(d, g.alternatives[1].event), "<0,goTo(l1)>; slip; <0,goTo(l2)>; slip");
}

// A failed moveTo that slips or drops its payload with equal mass: seeing
// only that the end effector is lost, slip comes before fall.
TEST(TieOrder, SlipBeforeFall) {
  OnePayload w;
  ModelSpec spec;
  spec.slip_after_moveTo = spec.fall_after_moveTo = 0.3;
  Diagnosis g = w.run(spec, {{{"l1", {}}}, {}, "p1", "p1"}, "moveTo(p1,l2)",
                      {Percept::isEEAt(w.d.lost(), kYes)}, 1);
  const Domain& d = w.d;
  EXPECT_EQ(history(d, g), "<0,moveTo(p1,l2)>; slip");
  ASSERT_EQ(g.alternatives.size(), 1u);
  EXPECT_EQ(toString(d, g.alternatives[0].event), "<0,moveTo(p1,l2)>; fall(p1)");
  EXPECT_DOUBLE_EQ(g.state_posterior, 0.5);
}

// A failed grasp shifts p1 to l2 or l10 with 0.005 each; by name l10 comes
// first although it is declared last.
TEST(TieOrder, ShiftArgumentsByName) {
  Domain d({"p1"}, {"l1", "l2", "l10"});
  FailureModel m = fixtures::defaults(d);
  State s0 = state(d, {{{"l1", {"p1"}}}, {}, "", "p1"});
  PlaceId p1 = id(d, "p1");
  Percepts seen = {Percept::isOn(p1, id(d, "l1"), kNo), Percept::isOn(p1, d.ground(), kNo),
                   Percept::isHolding(p1, kNo)};
  Diagnosis g = diagnose(d, m, Belief::known(s0), parsePlan(d, "grasp(p1)"), seen, {}, 1);
  EXPECT_EQ(history(d, g), "<0,grasp(p1)>; shift(p1,l10)");
  EXPECT_NEAR(g.best.probability, 0.005, 1e-15);
  EXPECT_EQ(toString(d, g.alternatives.at(0).event), "<0,grasp(p1)>; shift(p1,l2)");
  EXPECT_EQ(g.state, state(d, {{{"l10", {"p1"}}}, {}, "", "lost"}));
}

class DiagnosisTest : public fixtures::ThreeByThree {
 protected:
  State s0 = stacked();
  Plan plan = parsePlan(d, "goTo(p2); grasp(p2); moveTo(p2,l2); goTo(l0)");
};

TEST_F(DiagnosisTest, UnknownPerceptsAreIgnored) {
  Percepts unknown = perceptsOf(d, s0);
  for (auto& p : unknown) p.value = PerceptValue::kUnknown;
  Diagnosis g = diagnose(d, m, Belief::known(s0), plan, unknown);
  ASSERT_TRUE(g.consistent);
  EXPECT_EQ(history(d, g), "<1,goTo(p2)>; <1,grasp(p2)>; <1,moveTo(p2,l2)>; <1,goTo(l0)>");
  EXPECT_NEAR(g.evidence, 1.0, 1e-12);
  EXPECT_NEAR(g.best.posterior, 0.95 * 0.9 * 0.9 * 0.95, 1e-12);
}

TEST_F(DiagnosisTest, AnObservationNoLeafExplainsIsUnexplained) {
  // p1 never moves in this plan; seeing it on l3 breaks the completeness assumption.
  State seen = state(d, {{{"l3", {"p1"}}, {"l2", {"p2"}}}, {"p3"}, "", "l0"});
  Diagnosis g = diagnose(d, m, Belief::known(s0), plan, perceptsOf(d, seen));
  EXPECT_FALSE(g.consistent);
  EXPECT_TRUE(g.best.event.empty());
  EXPECT_EQ(g.evidence, 0.0);
  ASSERT_TRUE(g.perceived.has_value());
  EXPECT_EQ(*g.perceived, seen);
  // Contradictory percepts describe no state at all.
  Diagnosis h = diagnose(d, m, Belief::known(s0), plan,
                         {Percept::isOn(p1, l2, kYes), Percept::isClear(l2, kYes)});
  EXPECT_FALSE(h.consistent);
  EXPECT_FALSE(h.perceived.has_value());
}

TEST_F(DiagnosisTest, SeveralInitialWorlds) {
  // Is p1 under p2 on l1, or alone on l2 (p2 on l1)? Nothing in the plan moves p1.
  State other = state(d, {{{"l1", {"p2"}}, {"l2", {"p1"}}}, {"p3"}, "", "l0"});
  Belief b = Belief::weighted({{s0, 0.8}, {other, 0.2}});
  Plan look = parsePlan(d, "goTo(p2)");
  Percepts seen = {Percept::isOn(p1, l2, kYes), Percept::isEEAt(p2, kYes)};
  Diagnosis g = diagnose(d, m, b, look, seen);
  ASSERT_TRUE(g.consistent);
  EXPECT_EQ(g.best.world, 1);
  EXPECT_EQ(g.explained.initial, other);
  EXPECT_NEAR(g.best.probability, 0.2 * 0.95, 1e-15);
  EXPECT_NEAR(g.best.posterior, 1.0, 1e-15);
  EXPECT_EQ(g.state, progress(d, other, Action::goTo(p2)));
}

TEST_F(DiagnosisTest, AlternativesAreTheNextMostProbableLeaves) {
  Diagnosis g = diagnose(d, m, Belief::known(s0), plan, {Percept::isOn(p2, l2, kYes)}, {}, 10);
  ASSERT_TRUE(g.consistent);
  // p2 on l2: all succeed up to the moveTo (0.7695) then goTo(l0) any way, or a
  // failed grasp shifted it there (0.00475), then goTo(l0) any way: six leaves.
  ASSERT_EQ(g.alternatives.size(), 5u);
  for (size_t i = 1; i < g.alternatives.size(); ++i)
    EXPECT_GE(g.alternatives[i - 1].probability, g.alternatives[i].probability);
  EXPECT_GE(g.best.probability, g.alternatives[0].probability);
  double total = g.best.probability;
  for (auto& a : g.alternatives) total += a.probability;
  EXPECT_NEAR(total, g.evidence, 1e-15);
}

TEST_F(DiagnosisTest, AlternativesAreCapped) {
  // Nothing seen: all 26 leaves of the plan twice over (676) are consistent.
  Plan twice = plan;
  twice.insert(twice.end(), plan.begin(), plan.end());
  Diagnosis g = diagnose(d, m, Belief::known(s0), twice, {}, Preference::kMap, 1000);
  EXPECT_EQ(g.alternatives.size(), static_cast<size_t>(kMaxAlternatives));
  EXPECT_TRUE(
      diagnose(d, m, Belief::known(s0), twice, {}, Preference::kMap, -5).alternatives.empty());
}

}  // namespace
}  // namespace pegaso
