#include "sim/truth.h"

#include <gtest/gtest.h>

#include "sim/world.h"
#include "sim_fixtures.h"

namespace pegaso::sim {
namespace {

State initialState(const Scenario& s) {
  Towers t;
  t.towers = s.initial_towers;
  t.ground = s.initial_ground;
  return State::fromTowers(Domain::fromScenario(s), t);
}

// Puts payload x upright at `centre`, at rest, and lets the world settle.
void placePayload(World& w, int x, const Vec3& centre) {
  w.wakeAll();  // a payload moved by hand is woken first (sim/sleep.h)
  const mjModel* m = w.model();
  mjData* d = w.data();
  const int joint = m->body_jntadr[w.index().payload_body[x]];
  double* q = d->qpos + m->jnt_qposadr[joint];
  const double pose[7] = {centre[0], centre[1], centre[2], 1, 0, 0, 0};
  std::copy(pose, pose + 7, q);
  std::fill(d->qvel + m->jnt_dofadr[joint], d->qvel + m->jnt_dofadr[joint] + 6, 0.0);
  mj_forward(m, d);
  w.settle();
}

TEST(TrueState, AfterSettlingEqualsTheInitialStateForEverySeed) {
  const ScenarioFile s = testing::mixedScenario();
  for (uint64_t seed : {1, 2, 3}) {
    World w(s, s.sim, s.vision, seed);
    w.settle();
    EXPECT_EQ(w.trueState(), initialState(s)) << w.trueState().toString(w.domain());
  }
  World one(testing::singleScenario(), {}, {}, 1);
  one.settle();
  EXPECT_EQ(one.trueState(), initialState(testing::singleScenario()));
}

TEST(TrueState, FollowsAPayloadMovedOntoAFreeLandmark) {
  World w(testing::mixedScenario(), {}, {}, 3);
  w.settle();
  // p4, the top of l1's tower, onto l3.
  placePayload(w, 3, {0.65, 0.0, 0.025});
  const Domain& d = w.domain();
  State s = w.trueState();
  EXPECT_EQ(s.support(3), d.landmark(2));
  EXPECT_TRUE(s.clear(2));  // p3 is the new top of l1
  EXPECT_EQ(s.support(2), 1);
}

TEST(TrueState, APayloadOffTheSlotsOrOnAGroundPayloadIsOnGround) {
  World w(testing::mixedScenario(), {}, {}, 3);
  w.settle();
  const Domain& d = w.domain();
  // p4 on the bare pallet, in a corner no ground payload is placed in.
  placePayload(w, 3, {0.80, 0.25, 0.025});
  EXPECT_EQ(w.trueState().support(3), d.ground());
  // p3 on top of the ground box p8: stacked on ground counts as ground.
  const Vec3 p8 = w.payloadExtent(7).centre;
  placePayload(w, 2, {p8[0], p8[1], w.payloadExtent(7).top + 0.025});
  EXPECT_EQ(w.trueState().support(2), d.ground());
  EXPECT_EQ(w.trueState().support(7), d.ground());
}

TEST(TrueState, TwoPayloadsInOneSlotLeaveTheFartherOnGround) {
  World w(testing::mixedScenario(), {}, {}, 3);
  w.settle();
  const Domain& d = w.domain();
  placePayload(w, 7, {0.65 - 0.035, 0.0, 0.02});  // box, 3.5 cm off l3's centre
  placePayload(w, 3, {0.65 + 0.03, 0.0, 0.025});  // cylinder, 3 cm off
  State s = w.trueState();
  EXPECT_EQ(s.support(3), d.landmark(2));
  EXPECT_EQ(s.support(7), d.ground());
}

TEST(TrueState, AGraspedPayloadIsHeldAndItsSupportBecomesClear) {
  World w(testing::mixedScenario(), {}, {}, 3);
  w.settle();
  w.engageGrasp(3);
  State s = w.trueState();
  EXPECT_EQ(s.holding(), 3);
  EXPECT_EQ(s.support(3), State::kHeld);
  EXPECT_TRUE(s.clear(2));
  // Held right where it rested: the end effector is at it.
  EXPECT_EQ(s.ee(), 3);
}

TEST(TrueState, TheEndEffectorIsAtThePlaceWhosePreGraspPoseItReaches) {
  World w(testing::mixedScenario(), {}, {}, 3);
  w.settle();
  const Domain& d = w.domain();
  // Tower tops, a ground payload, a free landmark, home.
  for (PlaceId y : {PlaceId{3}, PlaceId{5}, PlaceId{6}, d.landmark(2), d.l0()}) {
    Vec3 p = w.preGraspPosition(y);
    auto q = testing::toolDownIk(w.model(), {p[0], p[1], p[2]}, kHomePose);
    ASSERT_TRUE(q) << d.name(y);
    w.teleportArm(*q);
    EXPECT_EQ(w.trueState().ee(), y) << d.name(y);
  }
  // Off the pallet, and high above a tower: lost.
  for (Vec3 p : {Vec3{0.10, -0.35, 0.10}, Vec3{0.40, -0.20, 0.45}}) {
    auto q = testing::toolDownIk(w.model(), {p[0], p[1], p[2]}, kHomePose);
    ASSERT_TRUE(q);
    w.teleportArm(*q);
    EXPECT_EQ(w.trueState().ee(), d.lost());
  }
}

// The EEAt rule on plain geometry: a tower of two on l1, l2 free.
class EeAtRule : public ::testing::Test {
 protected:
  Domain d{{"a", "b"}, {"l1", "l2"}};
  Places places{{0.5, 0, 0.35, 0.3},
                0.0,
                {{0.4, -0.2, 0.04, 0.04}, {0.4, 0.2, 0.04, 0.04}},
                {0.16, 0.1, 0.54}};
  std::vector<PayloadExtent> p{{{0.4, -0.2, 0.025}, 0.05, 0.0}, {{0.4, -0.2, 0.075}, 0.10, 0.05}};
};

TEST_F(EeAtRule, HomeWithinItsRadius) {
  EXPECT_EQ(eeAt(d, places, p, {0.16, 0.1, 0.54 + 0.049}, State::kNone), d.l0());
  EXPECT_EQ(eeAt(d, places, p, {0.16, 0.1, 0.54 + 0.051}, State::kNone), d.lost());
}

TEST_F(EeAtRule, AboveATowerIsAtItsTop) {
  EXPECT_EQ(eeAt(d, places, p, {0.4, -0.2, 0.15}, State::kNone), 1);
  EXPECT_EQ(eeAt(d, places, p, {0.42, -0.2, 0.10 + kAtAbove}, State::kNone), 1);
  EXPECT_EQ(eeAt(d, places, p, {0.4, -0.2, 0.10 + kAtAbove + 0.001}, State::kNone), d.lost());
  EXPECT_EQ(eeAt(d, places, p, {0.4 + kAtRadius + 0.001, -0.2, 0.15}, State::kNone), d.lost());
}

TEST_F(EeAtRule, AboveAFreeSlotIsAtTheLandmark) {
  EXPECT_EQ(eeAt(d, places, p, {0.4, 0.2, 0.05}, State::kNone), d.landmark(1));
  EXPECT_EQ(eeAt(d, places, p, {0.4, 0.2, -kAtBelow - 0.001}, State::kNone), d.lost());
}

TEST_F(EeAtRule, HoldingIsAtTheHeldPayloadOnlyJustAboveASurface) {
  // b held 2 cm above a: still where it was lifted from.
  p[1].centre[2] += 0.02, p[1].top += 0.02, p[1].bottom += 0.02;
  EXPECT_EQ(eeAt(d, places, p, {0.4, -0.2, p[1].top}, 1), 1);
  // Carried 30 cm up: lost, wherever the tool is.
  for (auto* v : {&p[1].centre[2], &p[1].top, &p[1].bottom}) *v += 0.30;
  EXPECT_EQ(eeAt(d, places, p, {0.4, -0.2, p[1].top}, 1), d.lost());
}

}  // namespace
}  // namespace pegaso::sim
