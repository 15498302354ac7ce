// The arm model: what it reaches with the tool pointing down, and how its
// position servos track.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/arm_geometry.h"
#include "sim/world.h"
#include "sim_fixtures.h"

namespace pegaso::sim {
namespace {

// Grasping the lowest payload puts the tip ~2 cm above the pallet.
TEST(Arm, ReachesTheWholeRingToolDownFromThePalletUpToItsReachHeight) {
  World w(testing::emptyScenario(), {}, {}, 1);
  int failures = 0, tried = 0;
  for (double r = kArmMinReach; r <= kArmMaxReach + 1e-9; r += 0.05)
    for (double a = -M_PI; a < M_PI - 1e-9; a += M_PI / 6)
      for (double z : {0.02, 0.1, 0.2, 0.3, kArmReachHeight}) {
        ++tried;
        Eigen::Vector3d t(r * std::cos(a), r * std::sin(a), z);
        if (!testing::toolDownIk(w.model(), t, kHomePose)) {
          ++failures;
          ADD_FAILURE() << "unreachable: r " << r << " azimuth " << a << " z " << z;
        }
      }
  EXPECT_EQ(failures, 0) << "of " << tried;
}

// Drives the arm from its pose to `goal` along a straight joint-space line
// in T seconds, commanding ctrl = q_ref + (damping / kp) dq_ref, then holds
// for 0.5 s. Returns the largest joint error (rad) on the way, and the
// error at the end of the hold.
std::pair<double, double> track(World& w, const std::array<double, kArmJoints>& goal, double T) {
  const mjModel* m = w.model();
  const auto start = w.armQpos();
  const int steps = static_cast<int>(T / m->opt.timestep), hold = 250;
  double during = 0, settled = 0;
  for (int i = 1; i <= steps + hold; ++i) {
    const double s = std::min(1.0, static_cast<double>(i) / steps);
    std::array<double, kArmJoints> ctrl, ref;
    for (int j = 0; j < kArmJoints; ++j) {
      const double v = i < steps ? (goal[j] - start[j]) / T : 0;
      ref[j] = start[j] + s * (goal[j] - start[j]);
      const int a = w.index().arm_actuator[j];
      ctrl[j] =
          ref[j] + m->dof_damping[w.index().arm_dof[j]] / m->actuator_gainprm[mjNGAIN * a] * v;
    }
    w.setArmTarget(ctrl);
    w.step(1);
    const auto q = w.armQpos();
    for (int j = 0; j < kArmJoints; ++j) {
      if (i <= steps) during = std::max(during, std::abs(q[j] - ref[j]));
      if (i == steps + hold) settled = std::max(settled, std::abs(q[j] - ref[j]));
    }
  }
  return {during, settled};
}

TEST(Arm, ServosTrackAJointSpaceMoveClosely) {
  World w(testing::singleScenario(), {}, {}, 1);
  auto q = testing::toolDownIk(w.model(), {0.75, -0.2, 0.05}, kHomePose);
  ASSERT_TRUE(q);
  auto [during, settled] = track(w, *q, 1.5);
  EXPECT_LT(during, 0.02);  // rad
  EXPECT_LT(settled, 0.001);
  const Vec3 ee = w.eePosition();
  EXPECT_NEAR(ee[0], 0.75, 0.002);
  EXPECT_NEAR(ee[1], -0.2, 0.002);
  EXPECT_NEAR(ee[2], 0.05, 0.002);
  EXPECT_FALSE(w.unstable());
}

TEST(Arm, AStepInTheTargetSettlesWithoutRinging) {
  World w(testing::singleScenario(), {}, {}, 1);
  auto target = kHomePose;
  for (double& v : target) v += 0.1;
  w.setArmTarget(target);
  double overshoot = 0;
  for (int i = 0; i < 500; ++i) {
    w.step(1);
    const auto q = w.armQpos();
    for (int j = 0; j < kArmJoints; ++j) overshoot = std::max(overshoot, q[j] - target[j]);
  }
  EXPECT_LT(overshoot, 0.01);  // rad, a tenth of the step
  const auto q = w.armQpos();
  for (int j = 0; j < kArmJoints; ++j) EXPECT_NEAR(q[j], target[j], 0.002) << j;
}

}  // namespace
}  // namespace pegaso::sim
