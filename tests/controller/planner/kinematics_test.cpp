// The planner's kinematics on the world's MuJoCo model: collision checks,
// the reach bound that discretises paths, and trajectories (IK: ik_test).
#include <gtest/gtest.h>

#include <random>

#include "controller/planner/collision.h"
#include "controller/planner/ik.h"
#include "controller/planner/planner.h"
#include "controller/planner/sim_world.h"
#include "controller/planner/trajectory.h"
#include "sim/world.h"
#include "tests/fixtures/world.h"

namespace pegaso::planner {
namespace {

class KinematicsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    arm_ = std::make_unique<ArmModel>(w_->model());
    home_ = Eigen::Map<const Eigen::VectorXd>(sim::kHomePose.data(), sim::kArmJoints);
  }
  Eigen::VectorXd random(std::mt19937_64& rng) const {
    Eigen::VectorXd q(arm_->dof());
    for (int j = 0; j < arm_->dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(arm_->lower(j), arm_->upper(j))(rng);
    return q;
  }
  fixtures::SettledWorld shipped_{"express_pallet.yaml", 1};
  sim::World* w_ = &shipped_.world;
  std::unique_ptr<ArmModel> arm_;
  Eigen::VectorXd home_;
};

TEST_F(KinematicsTest, CollisionsWithPalletPayloadsAndNothing) {
  PlannerOptions o = plannerOptionsFor(*w_);
  CollisionOptions co;
  co.design_poses.push_back(o.places.home);
  CollisionModel cm(*arm_, co);
  Ik ik(*arm_);
  const std::vector<double> qpos(w_->qpos());
  const CollisionScene scene{qpos.data(), -1, {}, -1};
  EXPECT_FALSE(cm.collides(home_, scene));
  const sim::PayloadExtent p3 = w_->payloadExtent(2);
  const Eigen::Vector3d c(p3.centre[0], p3.centre[1], p3.centre[2]);
  const double yaw = M_PI + std::atan2(c.y(), c.x());
  auto above = ik.solve({c + Eigen::Vector3d(0, 0, 0.08), toolDownRotation(yaw)}, home_);
  auto inside = ik.solve({c, toolDownRotation(yaw)}, home_);
  auto pallet = ik.solve({Eigen::Vector3d(0.5, 0.1, -0.03), toolDownRotation(yaw)}, home_);
  ASSERT_TRUE(above && inside && pallet);
  EXPECT_FALSE(cm.collides(*above, scene));
  EXPECT_TRUE(cm.collides(*inside, scene));
  EXPECT_TRUE(cm.collides(*pallet, scene));
  // The payload the gripper may touch does not count against it.
  EXPECT_FALSE(cm.collides(*inside, {qpos.data(), -1, {}, w_->index().payload_body[2]}));
}

TEST_F(KinematicsTest, SelfCollisionIsChecked) {
  CollisionModel cm(*arm_);
  EXPECT_GT(cm.numSelfPairs(), 10);
  Eigen::VectorXd folded = Eigen::VectorXd::Zero(7);
  folded[3] = 2.9;  // the elbow fully folded: forearm back along the upper arm
  folded[5] = 2.2;  // and the wrist bent back onto it
  EXPECT_TRUE(cm.selfCollides(folded));
  EXPECT_FALSE(cm.selfCollides(Eigen::VectorXd::Zero(7)));
  // The folded wrist of the home pose touches the forearm by design: a
  // model told so stops checking that pair, and only that one.
  EXPECT_TRUE(cm.selfCollides(home_));
  CollisionOptions co;
  co.design_poses.push_back({sim::kHomePose.begin(), sim::kHomePose.end()});
  CollisionModel designed(*arm_, co);
  EXPECT_FALSE(designed.selfCollides(home_));
  EXPECT_EQ(designed.numSelfPairs(), cm.numSelfPairs() - 1);
  // Other folds still count: some random configurations hit themselves.
  std::mt19937_64 rng(8);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) hits += designed.selfCollides(random(rng));
  EXPECT_GT(hits, 0);
  EXPECT_LT(hits, 500);
}

TEST_F(KinematicsTest, ReachBoundsEveryPointsDisplacement) {
  CollisionModel cm(*arm_);
  const std::vector<double> reach = cm.jointReach(0.0);
  Ik ik(*arm_);
  std::mt19937_64 rng(5);
  const std::vector<double> qpos(w_->qpos());
  for (int i = 0; i < 50; ++i) {
    Eigen::VectorXd a = random(rng), b = a;
    for (int j = 0; j < 7; ++j) b[j] += std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
    double bound = 0;
    for (int j = 0; j < 7; ++j) bound += std::abs(b[j] - a[j]) * reach[j];
    // The tool tip and every body origin of the arm move less than the bound.
    EXPECT_LE((ik.forward(a).p - ik.forward(b).p).norm(), bound + 1e-12);
    for (int body = 1; body < w_->model()->nbody; ++body) {
      if (body > arm_->toolBody()) break;
      Pose pa = cm.bodyPose(a, qpos.data(), body), pb = cm.bodyPose(b, qpos.data(), body);
      EXPECT_LE((pa.p - pb.p).norm(), bound + 1e-12);
    }
  }
}

TEST(Trajectory, MotionThroughKeysIsSmoothAndWithinLimits) {
  TimingOptions o;
  std::vector<Eigen::VectorXd> keys(3, Eigen::VectorXd::Zero(7));
  keys[1] << 0.5, -0.3, 0.2, 0.8, 0, 0.4, 0;
  keys[2] << 1.0, -0.2, 0.2, 0.5, 0.1, 0.4, -0.3;
  const sim::ArmMotion m = makeMotion(keys, o);
  ASSERT_EQ(m.t.size(), m.q.size());
  EXPECT_EQ(m.t.front(), 0.0);
  for (int j = 0; j < 7; ++j) {
    EXPECT_DOUBLE_EQ(m.q.front()[j], keys[0][j]);
    EXPECT_NEAR(m.q.back()[j], keys[2][j], 1e-12);
  }
  for (size_t i = 1; i < m.t.size(); ++i) {
    ASSERT_GT(m.t[i], m.t[i - 1]);
    for (int j = 0; j < 7; ++j) {
      const double v = (m.q[i][j] - m.q[i - 1][j]) / (m.t[i] - m.t[i - 1]);
      EXPECT_LE(std::abs(v), 1.3 * o.max_velocity) << i << " " << j;
    }
  }
  // j1 keeps its direction through the middle key: it does not stop there.
  const double t1 = segmentDuration(keys[0], keys[1], o);
  size_t mid = 0;
  while (m.t[mid] < t1 - 1e-9) ++mid;
  EXPECT_GT(m.q[mid + 1][0] - m.q[mid - 1][0], 0.01);
}

TEST(Trajectory, StopShortAndReturnRetracesThePath) {
  TimingOptions o;
  std::vector<Eigen::VectorXd> keys(2, Eigen::VectorXd::Zero(7));
  keys[1] << 1.0, 0.5, 0, 0, 0, 0, 0;
  const sim::ArmMotion m = makeMotion(keys, o);
  const sim::ArmMotion back = stopShortAndReturn(m, 0.5, o);
  EXPECT_EQ(back.q.front(), m.q.front());
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(back.q.back()[j], keys[0][j], 1e-12);
  double far = 0;
  for (const auto& q : back.q) {
    far = std::max(far, q[0]);
    EXPECT_NEAR(q[1], 0.5 * q[0], 1e-9);  // on the straight path, nowhere else
  }
  EXPECT_NEAR(far, 0.5, 1e-6);
}

}  // namespace
}  // namespace pegaso::planner
