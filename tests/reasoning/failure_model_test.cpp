// The failure model: success per action and object, every exogenous row of
// docs/theory.md, the forced-failure rule, the probability axioms and Could.
#include "reasoning/failure_model.h"

#include <gtest/gtest.h>

#include <numeric>

#include "reasoning/error.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::id;
using fixtures::state;

class FailureModelTest : public fixtures::ThreeByThree {
 protected:
  State at_p2 = stacked("p2");

  // The outcomes as "v/exogenous=p" strings, in their order.
  std::vector<std::string> describe(const State& s, const Action& a) {
    std::vector<std::string> out;
    for (auto& o : m.outcomes(d, s, a))
      out.push_back(std::string(o.success ? "1" : "0") + (o.forced ? "!" : "") + "/" +
                    toString(d, o.exogenous) + "=" + std::to_string(o.p));
    return out;
  }
  static double total(const std::vector<Outcome>& os) {
    return std::accumulate(os.begin(), os.end(), 0.0,
                           [](double s, const Outcome& o) { return s + o.p; });
  }
};

TEST_F(FailureModelTest, SuccessPerActionTypeAndObject) {
  ModelSpec spec;
  spec.grasp.per_object["p2"] = 0.7;
  spec.goTo.per_object["l0"] = 0.99;
  FailureModel custom = FailureModel::fromSpec(d, spec);
  EXPECT_DOUBLE_EQ(custom.successProbability(Action::grasp(p1)), 0.90);
  EXPECT_DOUBLE_EQ(custom.successProbability(Action::grasp(p2)), 0.7);
  EXPECT_DOUBLE_EQ(custom.successProbability(Action::goTo(d.l0())), 0.99);
  EXPECT_DOUBLE_EQ(custom.successProbability(Action::goTo(l1)), 0.95);
  EXPECT_DOUBLE_EQ(custom.successProbability(Action::moveTo(p2, l2)), 0.90);
  // P(<1,a> | e) is 0 where Poss does not hold.
  EXPECT_DOUBLE_EQ(custom.successProbability(d, at_p2, Action::grasp(p2)), 0.7);
  EXPECT_DOUBLE_EQ(custom.successProbability(d, at_p2, Action::grasp(p1)), 0.0);
}

TEST_F(FailureModelTest, FailedGoToMaySlip) {
  State s = stacked();
  EXPECT_EQ(describe(s, Action::goTo(p2)),
            (std::vector<std::string>{"1/none=0.950000", "0/none=0.035000", "0/slip=0.015000"}));
}

TEST_F(FailureModelTest, FailedGraspMayDropOrShiftThePayload) {
  // p2 sits on p1: fall 0.6; shift 0.1 split over the clear landmarks l2, l3.
  EXPECT_EQ(describe(at_p2, Action::grasp(p2)),
            (std::vector<std::string>{"1/none=0.900000", "0/none=0.030000", "0/fall(p2)=0.060000",
                                      "0/shift(p2,l2)=0.005000", "0/shift(p2,l3)=0.005000"}));
}

TEST_F(FailureModelTest, NoFallOrShiftForAPayloadOnGround) {
  State at_p3 = stacked("p3");
  EXPECT_EQ(describe(at_p3, Action::grasp(p3)),
            (std::vector<std::string>{"1/none=0.900000", "0/none=0.100000"}));
}

TEST_F(FailureModelTest, ShiftMassGoesToNoneWithoutAClearLandmark) {
  Domain one({"p1", "p2"}, {"l1"});
  FailureModel m1 = fixtures::defaults(one);
  State s = state(one, {{{"l1", {"p1", "p2"}}}, {}, "", "p2"});
  auto os = m1.outcomes(one, s, Action::grasp(id(one, "p2")));
  ASSERT_EQ(os.size(), 3u);
  EXPECT_EQ(os[1].exogenous.type, ExogenousType::kNone);
  EXPECT_DOUBLE_EQ(os[1].p, 0.1 * 0.4);
  EXPECT_EQ(os[2].exogenous, Exogenous::fall(id(one, "p2")));
}

TEST_F(FailureModelTest, FailedMoveToMaySlipOrDrop) {
  State held = holdingP2();
  EXPECT_EQ(describe(held, Action::moveTo(p2, l3)),
            (std::vector<std::string>{"1/none=0.900000", "0/none=0.040000", "0/slip=0.020000",
                                      "0/fall(p2)=0.040000"}));
}

TEST_F(FailureModelTest, AnImpossibleActionIsAForcedFailureWithNoExogenousAction) {
  State s = stacked();
  EXPECT_EQ(describe(s, Action::grasp(p2)), (std::vector<std::string>{"0!/none=1.000000"}));
  EXPECT_EQ(describe(s, Action::moveTo(p2, l2)), (std::vector<std::string>{"0!/none=1.000000"}));
}

TEST_F(FailureModelTest, ProbabilityAxioms) {
  State held = holdingP2();
  for (auto& [s, a] : std::vector<std::pair<State, Action>>{{at_p2, Action::grasp(p2)},
                                                            {at_p2, Action::goTo(l3)},
                                                            {held, Action::moveTo(p2, p1)},
                                                            {held, Action::goTo(l3)}}) {
    auto os = m.outcomes(d, s, a);
    EXPECT_NEAR(total(os), 1.0, 1e-15);
    double failure = 0;
    for (auto& o : os) failure += o.success ? 0 : o.p;
    // P(<0,a>) = 1 - P(<1,a>).
    EXPECT_NEAR(failure, 1 - m.successProbability(d, s, a), 1e-15);
    for (auto& o : os) EXPECT_GT(o.p, 0);
  }
}

TEST_F(FailureModelTest, CertainAndHopelessActionsHaveOneSide) {
  ModelSpec spec;
  spec.grasp.p = 1.0;
  spec.goTo.p = 0.0;
  FailureModel edge = FailureModel::fromSpec(d, spec);
  auto sure = edge.outcomes(d, at_p2, Action::grasp(p2));
  ASSERT_EQ(sure.size(), 1u);
  EXPECT_TRUE(sure[0].success);
  auto never = edge.outcomes(d, at_p2, Action::goTo(l2));
  ASSERT_EQ(never.size(), 2u);
  EXPECT_FALSE(never[0].success || never[1].success);
  EXPECT_FALSE(never[0].forced);
  EXPECT_NEAR(total(never), 1.0, 1e-15);
}

TEST_F(FailureModelTest, BadModelsAreInputErrors) {
  ModelSpec unknown;
  unknown.grasp.per_object["p9"] = 0.5;
  EXPECT_THROW(FailureModel::fromSpec(d, unknown), InputError);
  ModelSpec above;
  above.moveTo.p = 1.5;
  EXPECT_THROW(FailureModel::fromSpec(d, above), InputError);
  ModelSpec rows;
  rows.fall_after_grasp = 0.95;
  rows.shift_after_grasp = 0.1;
  EXPECT_THROW(FailureModel::fromSpec(d, rows), InputError);
}

TEST_F(FailureModelTest, CouldFollowsPossAndTheRows) {
  const Step grasp_failed = Step::failed(Action::grasp(p2));
  EXPECT_TRUE(could(d, at_p2, Step::ok(Action::grasp(p2))));
  EXPECT_FALSE(could(d, at_p2, Step::ok(Action::grasp(p1))));
  EXPECT_TRUE(could(d, at_p2, Step::failed(Action::grasp(p1))));
  EXPECT_TRUE(could(d, at_p2, Step::nature(Exogenous::fall(p2)), &grasp_failed));
  EXPECT_TRUE(could(d, at_p2, Step::nature(Exogenous::shift(p2, l3)), &grasp_failed));
  EXPECT_FALSE(could(d, at_p2, Step::nature(Exogenous::shift(p2, l1)), &grasp_failed));
  EXPECT_FALSE(could(d, at_p2, Step::nature(Exogenous::slip()), &grasp_failed));
  EXPECT_FALSE(could(d, at_p2, Step::nature(Exogenous::fall(p1)), &grasp_failed));
  // Only a genuine failure can be followed by an exogenous action.
  const Step grasp_ok = Step::ok(Action::grasp(p2));
  const Step forced = Step::failed(Action::grasp(p1));
  EXPECT_FALSE(could(d, at_p2, Step::nature(Exogenous::fall(p2)), &grasp_ok));
  EXPECT_FALSE(could(d, at_p2, Step::nature(Exogenous::fall(p1)), &forced));
  EXPECT_FALSE(could(d, at_p2, Step::nature(Exogenous::slip())));
}

TEST_F(FailureModelTest, StepProbabilityGivenTheEventSoFar) {
  State s0 = stacked();
  Event e = parseEvent(d, "<1,goTo(p2)>; <0,grasp(p2)>");
  EXPECT_DOUBLE_EQ(stepProbability(d, m, s0, {}, Step::ok(Action::goTo(p2))), 0.95);
  EXPECT_DOUBLE_EQ(stepProbability(d, m, s0, {}, Step::failed(Action::goTo(p2))), 1 - 0.95);
  EXPECT_DOUBLE_EQ(stepProbability(d, m, s0, {}, Step::ok(Action::grasp(p2))), 0.0);
  EXPECT_NEAR(stepProbability(d, m, s0, e, Step::nature(Exogenous::fall(p2))), 0.6, 1e-15);
  EXPECT_NEAR(stepProbability(d, m, s0, e, Step::nature(Exogenous::shift(p2, l3))), 0.05, 1e-15);
  EXPECT_EQ(stepProbability(d, m, s0, e, Step::nature(Exogenous::slip())), 0.0);
  // After a success, or a forced failure, nature does nothing.
  Event ok = parseEvent(d, "<1,goTo(p2)>");
  EXPECT_EQ(stepProbability(d, m, s0, ok, Step::nature(Exogenous::slip())), 0.0);
  Event forced = parseEvent(d, "<0,grasp(p2)>");
  EXPECT_EQ(stepProbability(d, m, s0, forced, Step::nature(Exogenous::fall(p2))), 0.0);
}

TEST_F(FailureModelTest, LeafProbabilityMultipliesTheSteps) {
  State s0 = stacked();
  Event e = parseEvent(d, "<1,goTo(p2)>; <0,grasp(p2)>; fall(p2); <0,moveTo(p2,l2)>; <1,goTo(l0)>");
  EXPECT_NEAR(leafProbability(d, m, s0, e), 0.95 * 0.1 * 0.6 * 1.0 * 0.95, 1e-15);
  // A failure with no exogenous action takes the "none" mass.
  EXPECT_NEAR(leafProbability(d, m, s0, parseEvent(d, "<1,goTo(p2)>; <0,grasp(p2)>")),
              0.95 * 0.1 * 0.3, 1e-15);
  EXPECT_EQ(leafProbability(d, m, s0, parseEvent(d, "<1,goTo(p2)>; slip")), 0.0);
  EXPECT_EQ(leafProbability(d, m, s0, parseEvent(d, "<1,grasp(p2)>")), 0.0);
  EXPECT_EQ(leafProbability(d, m, s0, parseEvent(d, "slip")), 0.0);
  EXPECT_EQ(planOf(e), parsePlan(d, "goTo(p2); grasp(p2); moveTo(p2,l2); goTo(l0)"));
}

}  // namespace
}  // namespace pegaso
