#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "reasoning/error.h"
#include "sim/arm_geometry.h"
#include "sim/layout.h"
#include "sim_fixtures.h"

namespace pegaso::sim {
namespace {

double distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(World, SettlesWithNoPayloadMovingMoreThanTwoMillimetres) {
  World w(testing::mixedScenario(), {}, {}, 3);
  std::vector<Vec3> before;
  for (int x = 0; x < w.domain().numPayloads(); ++x) before.push_back(w.payloadExtent(x).centre);
  w.settle();
  for (int x = 0; x < w.domain().numPayloads(); ++x)
    EXPECT_LT(distance(w.payloadExtent(x).centre, before[x]), 0.002) << w.domain().name(x);
  // And they are at rest, not merely passing through.
  for (int i = 0; i < w.model()->nv; ++i) EXPECT_LT(std::abs(w.data()->qvel[i]), 0.01) << i;
  EXPECT_FALSE(w.unstable());
}

TEST(World, ArmStartsAtHomeAndHoldsIt) {
  World w(testing::mixedScenario(), {}, {}, 3);
  auto q = w.armQpos();
  for (int i = 0; i < kArmJoints; ++i) EXPECT_DOUBLE_EQ(q[i], kHomePose[i]);
  Vec3 home = w.eePosition();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(home[k], kHomeTip[k], 0.001);
  // Tool pointing down at home, well above every payload.
  const mjtNum* r = w.data()->site_xmat + 9 * w.index().ee_site;
  EXPECT_LT(r[8], -0.999);
  for (int x = 0; x < w.domain().numPayloads(); ++x)
    EXPECT_GT(home[2] - w.payloadExtent(x).top, 0.25);
  w.settle();
  EXPECT_LT(distance(w.eePosition(), home), 0.001);
}

TEST(World, TowersStandCentredOnTheirLandmarks) {
  ScenarioFile s = testing::mixedScenario();
  auto at = initialPositions(s, 3);
  // p1..p4 on l1, bottom first, each resting on the one below.
  double z = 0;
  for (int x = 0; x < 4; ++x) {
    EXPECT_DOUBLE_EQ(at[x][0], 0.40);
    EXPECT_DOUBLE_EQ(at[x][1], -0.20);
    EXPECT_DOUBLE_EQ(at[x][2], z + s.payloads[x].halfHeight());
    z += 2 * s.payloads[x].halfHeight();
  }
}

TEST(World, GroundPayloadsLieOnFreeReachablePalletSurface) {
  ScenarioFile s = testing::mixedScenario();
  for (uint64_t seed : {1, 2, 3, 99}) {
    auto at = initialPositions(s, seed);
    for (int x : {6, 7}) {
      const auto f = s.payloads[x].halfFootprint();
      EXPECT_DOUBLE_EQ(at[x][2], s.payloads[x].halfHeight());
      const double r = std::hypot(at[x][0], at[x][1]);
      EXPECT_GE(r, kArmMinReach);
      EXPECT_LE(r, kArmMaxReach);
      EXPECT_LE(std::abs(at[x][0] - s.pallet.at[0]) + f[0], s.pallet.size[0] / 2);
      EXPECT_LE(std::abs(at[x][1] - s.pallet.at[1]) + f[1], s.pallet.size[1] / 2);
      for (const auto& l : s.landmarks)
        EXPECT_TRUE(std::abs(at[x][0] - l.at[0]) >= f[0] + l.size[0] ||
                    std::abs(at[x][1] - l.at[1]) >= f[1] + l.size[1])
            << "seed " << seed << " payload " << x << " on " << l.name;
    }
    const auto f6 = s.payloads[6].halfFootprint(), f7 = s.payloads[7].halfFootprint();
    EXPECT_TRUE(std::abs(at[6][0] - at[7][0]) >= f6[0] + f7[0] ||
                std::abs(at[6][1] - at[7][1]) >= f6[1] + f7[1]);
  }
}

TEST(World, GroundPlacementFollowsTheSeed) {
  ScenarioFile s = testing::mixedScenario();
  EXPECT_EQ(initialPositions(s, 5), initialPositions(s, 5));
  EXPECT_NE(initialPositions(s, 5), initialPositions(s, 6));
}

TEST(World, NoRoomForGroundPayloadsIsBadInput) {
  ScenarioFile s = testing::singleScenario();
  s.pallet = {{0.45, 0.0}, {0.10, 0.30}};  // just the slots
  s.payloads.push_back(testing::payload("p2", Shape::kBox, {0.03, 0.03, 0.03}, {0, 1, 0}));
  s.initial_ground = {"p2"};
  EXPECT_THROW(World(s, s.sim, s.vision, 1), InputError);
}

TEST(World, SteppingIsDeterministicAndIndependentOfHowItIsSplit) {
  World a(testing::mixedScenario(), {}, {}, 3), b(testing::mixedScenario(), {}, {}, 3),
      c(testing::mixedScenario(), {}, {}, 3);
  // The arm is sent somewhere halfway, so the servos and contacts work.
  std::array<double, kArmJoints> target{0.3, -0.4, 0.2, 0.5, -0.1, 0.3, 0.2};
  a.step(100);
  a.setArmTarget(target);
  a.step(100);
  b.step(50);
  b.step(50);
  b.setArmTarget(target);
  b.step(100);
  // Without the forward pass in between (what the executor's loops do).
  for (int i = 0; i < 10; ++i) c.advance(10);
  c.setArmTarget(target);
  c.advance(70);
  c.advance(30);
  c.sync();
  for (int i = 0; i < a.model()->nq; ++i) {
    EXPECT_EQ(a.data()->qpos[i], b.data()->qpos[i]) << i;
    EXPECT_EQ(a.data()->qpos[i], c.data()->qpos[i]) << i;
  }
  for (int i = 0; i < a.model()->nv; ++i) EXPECT_EQ(a.data()->qvel[i], c.data()->qvel[i]) << i;
  for (int i = 0; i < 3 * a.model()->nbody; ++i) EXPECT_EQ(a.data()->xpos[i], c.data()->xpos[i]);
}

// A run's world is a copy of the scenario's settled one (the Monte Carlo's
// cache of settled worlds): it must go on as the original would, sleeping
// islands and all, and neither may disturb the other.
TEST(World, ACopyGoesOnBitForBitAsTheOriginal) {
  World a(testing::mixedScenario(), {}, {}, 3);
  a.settle();
  ASSERT_NE(a.sleeper(), nullptr);
  ASSERT_GT(a.sleeper()->asleepCount(), 0);
  World b(a);
  EXPECT_EQ(b.sleeper()->asleepCount(), a.sleeper()->asleepCount());
  EXPECT_NE(b.model(), a.model());
  // The copy moves first, the arm reaching into the towers' room.
  const std::array<double, kArmJoints> target{0.3, -0.4, 0.2, 0.5, -0.1, 0.3, 0.2};
  for (World* w : {&b, &a}) {
    w->setArmTarget(target);
    w->step(600);
  }
  for (int i = 0; i < a.model()->nq; ++i) EXPECT_EQ(a.data()->qpos[i], b.data()->qpos[i]) << i;
  for (int i = 0; i < a.model()->nv; ++i) EXPECT_EQ(a.data()->qvel[i], b.data()->qvel[i]) << i;
  for (int g = 0; g < a.model()->ngeom; ++g)
    EXPECT_EQ(a.model()->geom_contype[g], b.model()->geom_contype[g]) << g;
  EXPECT_EQ(a.sleeper()->wakes(), b.sleeper()->wakes());
  EXPECT_EQ(a.sleeper()->sleeps(), b.sleeper()->sleeps());
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.trueState(), b.trueState());
}

TEST(World, EngagedGraspCarriesThePayloadWithoutAJump) {
  World w(testing::singleScenario(), {}, {}, 1);
  w.settle();
  Vec3 top = w.preGraspPosition(0);
  top[2] -= kApproachClearance;  // touching the payload's top face
  auto q = testing::toolDownIk(w.model(), {top[0], top[1], top[2]}, kHomePose);
  ASSERT_TRUE(q);
  w.teleportArm(*q);
  w.step(50);
  const Vec3 before = w.payloadExtent(0).centre;
  const Vec3 ee_before = w.eePosition();
  w.engageGrasp(0);
  EXPECT_EQ(w.held(), 0);
  w.step(5);
  EXPECT_LT(distance(w.payloadExtent(0).centre, before), 0.002);
  // Lift 10 cm: the payload comes along, at the same offset from the tool.
  auto lifted = testing::toolDownIk(w.model(), {top[0], top[1], top[2] + 0.10}, *q);
  ASSERT_TRUE(lifted);
  w.setArmTarget(*lifted);
  w.step(1000);
  const Vec3 after = w.payloadExtent(0).centre, ee_after = w.eePosition();
  EXPECT_NEAR(after[2] - before[2], 0.10, 0.005);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(after[k] - ee_after[k], before[k] - ee_before[k], 0.003);
  w.releaseGrasp();
  EXPECT_EQ(w.held(), State::kNone);
  w.step(500);
  EXPECT_LT(w.payloadExtent(0).centre[2], before[2] + 0.002);  // fell back down
}

// The tool tip's height below where the arm is told to hold it, carrying a
// payload of `mass` lifted 10 cm off its landmark.
double sagCarrying(double mass) {
  ScenarioFile s = testing::singleScenario();
  s.payloads[0].mass = mass;
  World w(s, {}, {}, 1);
  w.settle();
  Vec3 top = w.preGraspPosition(0);
  top[2] -= kApproachClearance;
  auto q = testing::toolDownIk(w.model(), {top[0], top[1], top[2]}, kHomePose);
  if (!q) return INFINITY;
  auto lifted = testing::toolDownIk(w.model(), {top[0], top[1], top[2] + 0.10}, *q);
  if (!lifted) return INFINITY;
  w.teleportArm(*q);
  w.step(50);
  w.engageGrasp(0);
  w.setArmTarget(*lifted);
  w.step(1000);
  return top[2] + 0.10 - w.eePosition()[2];
}

TEST(World, AHeavyPayloadSagsNoLowerThanALightOne) {
  // The compensation carries the held payload's weight: without it, 2 kg
  // pulls the tip down by millimetres through the joints' finite stiffness,
  // and a payload set down meant to drop 3 mm is pressed onto its support.
  const double light = sagCarrying(0.05), heavy = sagCarrying(2.0);
  EXPECT_LT(std::abs(light), 0.0005);
  EXPECT_LT(std::abs(heavy), 0.0005);
  EXPECT_LT(std::abs(heavy - light), 0.0003);
}

}  // namespace
}  // namespace pegaso::sim
