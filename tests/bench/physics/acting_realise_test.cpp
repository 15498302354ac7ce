// Each realisation of a failed action and of each exogenous action, checked
// on the physical state afterwards: the state read from physics, and the
// poses that state does not capture (where the arm went, where a payload
// came to rest).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bench/physics/acting.h"
#include "sim/arm_geometry.h"
#include "sim/realise.h"
#include "sim/truth.h"
#include "tests/fixtures/world.h"

namespace pegaso::physics {
namespace {

class RealiseTest : public ::testing::Test {
 protected:
  void SetUp() override { actor_ = std::make_unique<Actor>(s_, *w_, 11); }
  PlaceId id(const char* name) const { return *w_->domain().find(name); }
  Action act(const char* text) const { return parseAction(w_->domain(), text); }
  // Realises an outcome and checks the truth; returns the report.
  ActionReport realise(const char* action, bool success, Exogenous e = {}) {
    Outcome o{success, false, e, 1.0};
    ActionReport r = actor_->realise(act(action), o);
    EXPECT_TRUE(r.planned) << action;
    EXPECT_FALSE(r.mismatch()) << action << "\n expected " << r.expected.toString(w_->domain())
                               << "\n physical " << r.physical.toString(w_->domain());
    return r;
  }
  std::array<double, sim::kArmJoints> arm() const { return w_->armQpos(); }
  static double maxDiff(const std::array<double, sim::kArmJoints>& a,
                        const std::array<double, sim::kArmJoints>& b) {
    double d = 0;
    for (int j = 0; j < sim::kArmJoints; ++j) d = std::max(d, std::abs(a[j] - b[j]));
    return d;
  }
  double moved(int x, const sim::Vec3& before) const {
    sim::Vec3 now = w_->payloadExtent(x).centre;
    return std::hypot(now[0] - before[0], now[1] - before[1], now[2] - before[2]);
  }
  // A payload resting upright on the pallet, off every slot and clear of the others.
  void expectOnFreeGround(int x) const {
    const sim::PayloadExtent e = w_->payloadExtent(x);
    EXPECT_NEAR(e.bottom, w_->index().places.pallet_top, 0.003);
    for (const sim::Region& l : w_->index().places.landmarks)
      EXPECT_FALSE(l.contains(e.centre[0], e.centre[1]));
    for (int y = 0; y < w_->domain().numPayloads(); ++y) {
      if (y == x) continue;
      sim::Vec3 c = w_->payloadExtent(y).centre;
      EXPECT_GT(std::hypot(c[0] - e.centre[0], c[1] - e.centre[1]), 0.05) << y;
    }
  }

  fixtures::SettledWorld shipped_{"express_pallet.yaml", 5};
  const ScenarioFile& s_ = shipped_.s;
  sim::World* w_ = &shipped_.world;
  std::unique_ptr<Actor> actor_;
};

TEST_F(RealiseTest, FailedGoToReturnsWhereItStarted) {
  const auto start = arm();
  const sim::Vec3 p3 = w_->payloadExtent(id("p3")).centre;
  ActionReport r = realise("goTo(p3)", false);
  EXPECT_EQ(r.physical.ee(), w_->domain().l0());
  EXPECT_LT(maxDiff(arm(), start), 0.01);
  EXPECT_LT(moved(id("p3"), p3), 0.001);
  EXPECT_GT(r.physics_steps, 0);  // it did move, and came back
}

TEST_F(RealiseTest, SlipAfterFailedGoToEndsNearButAtNoPlace) {
  const sim::Vec3 tip = w_->eePosition();
  ActionReport r = realise("goTo(p3)", false, Exogenous::slip());
  EXPECT_EQ(r.physical.ee(), w_->domain().lost());
  const sim::Vec3 now = w_->eePosition();
  EXPECT_LT(std::hypot(now[0] - tip[0], now[1] - tip[1], now[2] - tip[2]), 0.5);
  EXPECT_GT(std::hypot(now[0] - tip[0], now[1] - tip[1], now[2] - tip[2]), sim::kHomeRadius);
}

TEST_F(RealiseTest, FailedGraspDoesNotEngage) {
  realise("goTo(p3)", true);
  const sim::Vec3 p3 = w_->payloadExtent(id("p3")).centre;
  ActionReport r = realise("grasp(p3)", false);
  EXPECT_EQ(w_->held(), State::kNone);
  EXPECT_EQ(r.physical.ee(), id("p3"));
  EXPECT_TRUE(r.physical.on(id("p3"), id("p2")));
  EXPECT_LT(moved(id("p3"), p3), 0.003);
}

TEST_F(RealiseTest, FallAfterFailedGraspRestsOnFreeGround) {
  realise("goTo(p3)", true);
  ActionReport r = realise("grasp(p3)", false, Exogenous::fall(id("p3")));
  EXPECT_EQ(r.physical.support(id("p3")), w_->domain().ground());
  EXPECT_EQ(r.physical.ee(), w_->domain().lost());
  expectOnFreeGround(id("p3"));
}

TEST_F(RealiseTest, ShiftAfterFailedGraspLandsOnTheLandmark) {
  realise("goTo(p3)", true);
  ActionReport r = realise("grasp(p3)", false, Exogenous::shift(id("p3"), id("l4")));
  EXPECT_TRUE(r.physical.on(id("p3"), id("l4")));
  EXPECT_EQ(r.physical.ee(), w_->domain().lost());
  const sim::PayloadExtent e = w_->payloadExtent(id("p3"));
  const sim::Region& l4 = w_->index().places.landmarks[3];  // l1, l2, l3, l4
  EXPECT_LT(std::hypot(e.centre[0] - l4.x, e.centre[1] - l4.y), 0.005);
  EXPECT_NEAR(e.bottom, w_->index().places.pallet_top, 0.003);
}

TEST_F(RealiseTest, FailedMoveToKeepsHolding) {
  realise("goTo(p3)", true);
  realise("grasp(p3)", true);
  const sim::Vec3 p3 = w_->payloadExtent(id("p3")).centre;
  const auto start = arm();
  ActionReport r = realise("moveTo(p3,l3)", false);
  EXPECT_EQ(w_->held(), id("p3"));
  EXPECT_EQ(r.physical.ee(), id("p3"));
  EXPECT_LT(maxDiff(arm(), start), 0.01);
  EXPECT_LT(moved(id("p3"), p3), 0.01);
}

TEST_F(RealiseTest, FallAfterFailedMoveToReleasesOntoFreeGround) {
  realise("goTo(p3)", true);
  realise("grasp(p3)", true);
  ActionReport r = realise("moveTo(p3,l3)", false, Exogenous::fall(id("p3")));
  EXPECT_EQ(w_->held(), State::kNone);
  EXPECT_EQ(r.physical.support(id("p3")), w_->domain().ground());
  EXPECT_EQ(r.physical.ee(), w_->domain().lost());
  expectOnFreeGround(id("p3"));
}

TEST_F(RealiseTest, SlipAfterFailedMoveToStillHolds) {
  realise("goTo(p3)", true);
  realise("grasp(p3)", true);
  ActionReport r = realise("moveTo(p3,l3)", false, Exogenous::slip());
  EXPECT_EQ(w_->held(), id("p3"));
  EXPECT_EQ(r.physical.ee(), w_->domain().lost());
  // Held high above everything: no place's band reaches it.
  double highest = 0;
  for (int y = 0; y < w_->domain().numPayloads(); ++y)
    if (y != id("p3")) highest = std::max(highest, w_->payloadExtent(y).top);
  EXPECT_GT(w_->payloadExtent(id("p3")).bottom - highest, sim::kAtAbove);
  // And a moveTo from there still works.
  realise("moveTo(p3,l3)", true);
  EXPECT_TRUE(w_->trueState().on(id("p3"), id("l3")));
}

TEST_F(RealiseTest, ForcedFailureChangesNothing) {
  std::vector<double> before(w_->data()->qpos, w_->data()->qpos + w_->model()->nq);
  // p1 is under p2: grasp(p1) is not possible, its failure forced.
  ActionReport r = actor_->realise(act("grasp(p1)"), Outcome{false, true, {}, 1.0});
  EXPECT_FALSE(r.mismatch());
  EXPECT_EQ(r.physics_steps, 0);
  for (int i = 0; i < w_->model()->nq; ++i) EXPECT_EQ(w_->data()->qpos[i], before[i]) << i;
}

// goTo(y) needs y clear (docs/theory.md, "Control actions"). After a failed
// grasp of p3, which stays on p2, goTo(p2) cannot reach p2: the injector,
// on the state read from physics, makes it a forced failure, nothing moves,
// and the end effector is still at p3, as the theory says.
TEST_F(RealiseTest, GoToAPayloadUnderAnotherIsAForcedFailureThatMovesNothing) {
  realise("goTo(p3)", true);
  realise("grasp(p3)", false);
  const State now = w_->trueState();
  ASSERT_TRUE(now.on(id("p3"), id("p2")));
  const auto outcomes = FailureModel::fromSpec(w_->domain(), s_.injected())
                            .outcomes(w_->domain(), now, act("goTo(p2)"));
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_TRUE(outcomes[0].forced);
  std::vector<double> before(w_->data()->qpos, w_->data()->qpos + w_->model()->nq);
  const sim::Vec3 tip = w_->eePosition();
  ActionReport r = actor_->execute(act("goTo(p2)"));  // sampled by the injector
  EXPECT_FALSE(r.outcome.success);
  EXPECT_TRUE(r.outcome.forced);
  EXPECT_EQ(r.outcome.exogenous.type, ExogenousType::kNone);
  EXPECT_EQ(toString(w_->domain(), actor_->history().back()), "<0,goTo(p2)>");
  EXPECT_EQ(r.physics_steps, 0);
  for (int i = 0; i < w_->model()->nq; ++i) EXPECT_EQ(w_->data()->qpos[i], before[i]) << i;
  EXPECT_EQ(w_->eePosition(), tip);
  EXPECT_FALSE(r.mismatch()) << "expected " << r.expected.toString(w_->domain()) << "\n physical "
                             << r.physical.toString(w_->domain());
  EXPECT_EQ(r.physical.ee(), id("p3"));
  EXPECT_EQ(r.expected, now);
  EXPECT_TRUE(actor_->mismatches().empty());
}

// A landmark with a tower on it cannot be reached either.
TEST_F(RealiseTest, GoToALandmarkUnderATowerIsAForcedFailureThatMovesNothing) {
  const sim::Vec3 tip = w_->eePosition();
  ActionReport r = actor_->execute(act("goTo(l2)"));  // l2: p4, p5, p6
  EXPECT_TRUE(r.outcome.forced);
  EXPECT_EQ(r.physics_steps, 0);
  EXPECT_EQ(w_->eePosition(), tip);
  EXPECT_FALSE(r.mismatch());
  EXPECT_EQ(r.physical.ee(), w_->domain().l0());
}

TEST_F(RealiseTest, FallOfAPayloadHeldAtNoPlace) {
  // A payload dropped while held at no place: it comes to rest on free ground.
  realise("goTo(p6)", true);
  realise("grasp(p6)", true);
  realise("moveTo(p6,l4)", false, Exogenous::slip());
  ActionReport r = realise("moveTo(p6,l4)", false, Exogenous::fall(id("p6")));
  EXPECT_EQ(r.physical.support(id("p6")), w_->domain().ground());
  expectOnFreeGround(id("p6"));
}

}  // namespace
}  // namespace pegaso::physics
