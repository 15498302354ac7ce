// Injected events against the injection model's expectation, from the true
// state before each action (docs/theory.md, "Stochastic actions and the
// event tree", the express pallet's example).
#include "bench/mc/tally.h"

#include <gtest/gtest.h>

#include "bench/scenario/yaml.h"
#include "tests/fixtures/paths.h"

namespace pegaso::mc {
namespace {

struct Pallet {
  ScenarioFile s = loadScenario(fixtures::shippedScenarioPath("express_pallet.yaml"));
  Domain d = Domain::fromScenario(s);
  FailureModel m = FailureModel::fromSpec(d, s.model);
  State s0 = State::initial(d, s);
};

const Tally& of(const Tallies& t, Kind k) { return t[static_cast<int>(k)]; }

TEST(TallyInjected, ExpectationAndVarianceFromTheTrueStateBeforeEachAction) {
  Pallet p;
  const Event e = parseEvent(p.d, "<1,goTo(p3)>; <0,grasp(p3)>; fall(p3)");
  const Tallies t = tallyInjected(p.d, p.m, p.s0, e);
  // goTo(p3): fails 0.05, slips 0.05 x 0.3; then grasp(p3) at p3: fails
  // 0.1, p3 falls 0.1 x 0.6, shifts 0.1 x 0.1.
  EXPECT_NEAR(of(t, Kind::kGoToFailure).expected, 0.05, 1e-12);
  EXPECT_NEAR(of(t, Kind::kGoToFailure).variance, 0.05 * 0.95, 1e-12);
  EXPECT_NEAR(of(t, Kind::kGraspFailure).expected, 0.1, 1e-12);
  EXPECT_NEAR(of(t, Kind::kSlip).expected, 0.015, 1e-12);
  EXPECT_NEAR(of(t, Kind::kFall).expected, 0.06, 1e-12);
  EXPECT_NEAR(of(t, Kind::kFall).variance, 0.06 * 0.94, 1e-12);
  EXPECT_NEAR(of(t, Kind::kShift).expected, 0.01, 1e-12);
  EXPECT_EQ(of(t, Kind::kMoveToFailure).expected, 0.0);
  EXPECT_EQ(of(t, Kind::kGoToFailure).observed, 0);
  EXPECT_EQ(of(t, Kind::kGraspFailure).observed, 1);
  EXPECT_EQ(of(t, Kind::kFall).observed, 1);
  EXPECT_EQ(of(t, Kind::kShift).observed, 0);
}

TEST(TallyInjected, AForcedFailureIsCertainAndFollowsTheHistoryState) {
  Pallet p;
  // After p3 fell, moveTo(p3,l3) is impossible: a forced failure.
  const Event e = parseEvent(p.d, "<1,goTo(p3)>; <0,grasp(p3)>; fall(p3); <0,moveTo(p3,l3)>");
  const Tallies t = tallyInjected(p.d, p.m, p.s0, e);
  EXPECT_NEAR(of(t, Kind::kMoveToFailure).expected, 1.0, 1e-12);
  EXPECT_NEAR(of(t, Kind::kMoveToFailure).variance, 0.0, 1e-12);
  EXPECT_EQ(of(t, Kind::kMoveToFailure).observed, 1);
  EXPECT_NEAR(of(t, Kind::kFall).expected, 0.06, 1e-12);  // nothing after a forced failure
}

TEST(TallyInjected, NoStepsNothing) {
  Pallet p;
  for (const Tally& t : tallyInjected(p.d, p.m, p.s0, {})) {
    EXPECT_EQ(t.observed, 0);
    EXPECT_EQ(t.expected, 0.0);
  }
}

TEST(StepsFrom, TheTailOfAHistory) {
  Pallet p;
  const Event e = parseEvent(p.d, "<1,goTo(p3)>; <0,grasp(p3)>; fall(p3)");
  EXPECT_EQ(stepsFrom(e, 1), Event(e.begin() + 1, e.end()));
  EXPECT_TRUE(stepsFrom(e, 3).empty());
  EXPECT_TRUE(stepsFrom(e, 9).empty());
}

}  // namespace
}  // namespace pegaso::mc
