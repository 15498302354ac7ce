// Inverse kinematics on the world's MuJoCo model: the arm it finds, poses
// reached within tolerance and inside the joint limits, unreachable ones
// reported, one answer per seed.
#include "controller/planner/ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controller/planner/planner.h"
#include "sim/arm_geometry.h"
#include "tests/fixtures/world.h"

namespace pegaso::planner {
namespace {

class IkTest : public ::testing::Test {
 protected:
  Eigen::VectorXd random(std::mt19937_64& rng) const {
    Eigen::VectorXd q(arm_.dof());
    for (int j = 0; j < arm_.dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(arm_.lower(j), arm_.upper(j))(rng);
    return q;
  }
  void expectWithinLimits(const Eigen::VectorXd& q) const {
    for (int j = 0; j < arm_.dof(); ++j) {
      EXPECT_GE(q[j], arm_.lower(j)) << j;
      EXPECT_LE(q[j], arm_.upper(j)) << j;
    }
  }
  fixtures::SettledWorld shipped_{"express_pallet.yaml", 1};
  const sim::World& w_ = shipped_.world;
  ArmModel arm_{w_.model()};
  Eigen::VectorXd home_ = Eigen::Map<const Eigen::VectorXd>(sim::kHomePose.data(), sim::kArmJoints);
};

TEST_F(IkTest, ArmModelFindsTheSevenJoints) {
  EXPECT_EQ(arm_.dof(), 7);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(arm_.qposAdr(j), j);
  EXPECT_EQ(arm_.toolBody(), w_.index().gripper_body);
  for (int j = 0; j < 7; ++j) EXPECT_LT(arm_.lower(j), arm_.upper(j)) << j;
}

TEST_F(IkTest, ArmModelRefusesAModelWithoutTheToolSite) {
  EXPECT_THROW(ArmModel(w_.model(), "no_such_site"), std::invalid_argument);
}

TEST_F(IkTest, ClampKeepsEveryJointInsideItsLimits) {
  Eigen::VectorXd q(7);
  for (int j = 0; j < 7; ++j) q[j] = j % 2 ? 10.0 : -10.0;
  arm_.clamp(q);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(q[j], j % 2 ? arm_.upper(j) : arm_.lower(j)) << j;
  Eigen::VectorXd inside = home_;
  arm_.clamp(inside);
  EXPECT_EQ(inside, home_);
}

TEST_F(IkTest, ArmPartOfQposRoundTrips) {
  std::vector<double> qpos(w_.model()->nq, 0.0);
  arm_.writeArm(home_, qpos.data());
  EXPECT_EQ(arm_.armOf(qpos.data()), home_);
}

// The pose of a configuration reached from the home pose: within the
// solver's tolerances, every joint inside its limits.
TEST_F(IkTest, ReachesPosesOfRandomConfigurations) {
  Ik ik(arm_);
  std::mt19937_64 rng(3);
  int solved = 0;
  for (int i = 0; i < 40; ++i) {
    const Pose target = ik.forward(random(rng));
    auto q = ik.solve(target, home_);
    if (!q) continue;
    ++solved;
    const Pose got = ik.forward(*q);
    EXPECT_LT((got.p - target.p).norm(), 1e-3);
    EXPECT_LT(rotationError(got.R, target.R).norm(), 1e-2);
    expectWithinLimits(*q);
  }
  EXPECT_GE(solved, 36);  // restarts make nearly every reachable pose converge
}

// A tool-down pose over the pallet, from the home pose, within the default
// tolerances (0.5 mm, 5 mrad).
TEST_F(IkTest, ReachesAToolDownPoseOverThePalletWithinTolerance) {
  IkOptions o;
  Ik ik(arm_, o);
  const Pose target{Eigen::Vector3d(0.5, 0.1, 0.15), toolDownRotation(0.3)};
  auto q = ik.solve(target, home_);
  ASSERT_TRUE(q);
  const Pose got = ik.forward(*q);
  EXPECT_LT((got.p - target.p).norm(), o.position_tolerance);
  EXPECT_LT(rotationError(got.R, target.R).norm(), o.rotation_tolerance);
  expectWithinLimits(*q);
  EXPECT_GT(ik.lastIterations(), 0);
}

TEST_F(IkTest, ReportsAnUnreachablePose) {
  Ik ik(arm_);
  EXPECT_FALSE(ik.solve({Eigen::Vector3d(2.0, 0, 0.2), toolDownRotation(0)}, home_));
  // Every restart was tried before giving up.
  IkOptions o;
  EXPECT_EQ(ik.lastIterations(), (o.restarts + 1) * o.max_iterations);
}

// A seed outside the limits starts from its clamp; the answer stays inside.
TEST_F(IkTest, ASeedOutsideTheLimitsGivesAnAnswerInsideThem) {
  Ik ik(arm_);
  Eigen::VectorXd seed = home_;
  seed[3] = arm_.upper(3) + 1.0;
  const Pose target = ik.forward(home_);
  auto q = ik.solve(target, seed);
  ASSERT_TRUE(q);
  expectWithinLimits(*q);
  EXPECT_LT((ik.forward(*q).p - target.p).norm(), 1e-3);
}

// The seed already at the target is the answer, without a step.
TEST_F(IkTest, ASeedAtTheTargetIsKept) {
  Ik ik(arm_);
  auto q = ik.solve(ik.forward(home_), home_);
  ASSERT_TRUE(q);
  EXPECT_EQ(*q, home_);
  EXPECT_EQ(ik.lastIterations(), 0);
}

// The restarts draw from the options' seed: one call, one answer.
TEST_F(IkTest, OneSeedGivesOneAnswer) {
  std::mt19937_64 rng(9);
  const Pose target = Ik(arm_).forward(random(rng));
  Eigen::VectorXd far = home_;
  far[0] = arm_.lower(0);
  auto a = Ik(arm_).solve(target, far), b = Ik(arm_).solve(target, far);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
}

TEST(RotationError, IsTheRotationVectorFromOneFrameToTheOther) {
  const Eigen::Matrix3d a = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d b = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() * a;
  const Eigen::Vector3d e = rotationError(a, b);
  EXPECT_NEAR(e.norm(), 0.3, 1e-12);
  EXPECT_NEAR(e.normalized().dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-12);
  EXPECT_NEAR(rotationError(a, a).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace pegaso::planner
