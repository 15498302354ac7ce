// findPath(a, s) on the express pallet: Poss first, then IK and the whole
// trajectory checked collision-free; where each action's motion ends by the
// world's own EEAt rule; the guard PossG on nominal scenes.
#include <gtest/gtest.h>

#include <random>

#include "controller/planner/planner.h"
#include "controller/planner/sim_world.h"
#include "sim/world.h"
#include "tests/fixtures/world.h"

namespace pegaso::planner {
namespace {

class PathsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    planner_ = std::make_unique<Planner>(w_->model(), s_, plannerOptionsFor(*w_));
  }
  Action act(const char* text) const { return parseAction(w_->domain(), text); }
  PlaceId id(const char* name) const { return *w_->domain().find(name); }
  // The world's EEAt for the arm at q, the rest of the world as it is.
  PlaceId eeAtArm(const std::vector<double>& q) {
    std::array<double, sim::kArmJoints> a;
    std::copy(q.begin(), q.end(), a.begin());
    w_->teleportArm(a);
    return w_->trueState().ee();
  }
  // Every waypoint and the lines between them, at 2 mm, by an independent model.
  bool pathCollides(const ActionPath& p, const std::vector<CollisionScene>& scenes) {
    CollisionOptions co;
    co.design_poses.push_back(planner_->options().places.home);
    CollisionModel check(planner_->arm(), co);
    const std::vector<double> reach = check.jointReach(0.2);
    for (size_t m = 0; m < p.motions.size(); ++m)
      for (size_t k = 1; k < p.motions[m].q.size(); ++k) {
        Eigen::Map<const Eigen::VectorXd> a(p.motions[m].q[k - 1].data(), 7);
        Eigen::Map<const Eigen::VectorXd> b(p.motions[m].q[k].data(), 7);
        double travel = 0;
        for (int j = 0; j < 7; ++j) travel += std::abs(b[j] - a[j]) * reach[j];
        const int n = std::max(1, static_cast<int>(std::ceil(travel / 0.002)));
        for (int i = 0; i <= n; ++i)
          if (check.collides(a + (b - a) * (static_cast<double>(i) / n), scenes[m])) return true;
      }
    return false;
  }

  fixtures::SettledWorld shipped_{"express_pallet.yaml", 1};
  const ScenarioFile& s_ = shipped_.s;
  sim::World* w_ = &shipped_.world;
  std::unique_ptr<Planner> planner_;
};

TEST_F(PathsTest, NotPossibleMeansNoPath) {
  NoPath why = NoPath::kCollision;
  // p1 is under p2.
  EXPECT_FALSE(planner_->findPath(act("grasp(p1)"), w_->trueState(), planningScene(*w_), &why));
  EXPECT_EQ(why, NoPath::kNotPossible);
}

TEST_F(PathsTest, ALandmarkUnderATowerHasNoPath) {
  const State s = w_->trueState();
  NoPath why = NoPath::kCollision;
  // goTo(l1) is not possible: a tower stands on l1 (docs/theory.md, "Control actions").
  EXPECT_FALSE(poss(w_->domain(), s, act("goTo(l1)")));
  EXPECT_FALSE(planner_->findPath(act("goTo(l1)"), s, planningScene(*w_), &why));
  EXPECT_EQ(why, NoPath::kNotPossible);
  EXPECT_FALSE(planner_->possG(act("goTo(l1)"), s));
  EXPECT_TRUE(planner_->possG(act("goTo(l3)"), s));
  // Believed clear (its tower on the ground), it is possible, but in the
  // scene its pose is inside the tower on l1.
  State believed = s;
  for (const char* x : {"p1", "p2", "p3"}) believed.setOn(id(x), w_->domain().ground());
  ASSERT_TRUE(poss(w_->domain(), believed, act("goTo(l1)")));
  EXPECT_FALSE(planner_->findPath(act("goTo(l1)"), believed, planningScene(*w_), &why));
  EXPECT_EQ(why, NoPath::kCollision);
}

TEST_F(PathsTest, GoToStartsHereEndsAtThePlaceAndIsFree) {
  const PlanningScene scene = planningScene(*w_);
  auto path = planner_->findPath(act("goTo(p3)"), w_->trueState(), scene);
  ASSERT_TRUE(path);
  ASSERT_EQ(path->motions.size(), 1u);
  const sim::ArmMotion& m = path->motions[0];
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(m.q.front()[j], sim::kHomePose[j], 1e-3);
  EXPECT_FALSE(pathCollides(*path, {{scene.qpos.data(), -1, {}, -1}}));
  EXPECT_GT(path->collision_checks, 10);
  EXPECT_EQ(eeAtArm(m.q.back()), id("p3"));
}

TEST_F(PathsTest, GraspAndMoveToAreFreeAndEndAtThePayload) {
  State s = w_->trueState();
  PlanningScene scene = planningScene(*w_);
  auto go = planner_->findPath(act("goTo(p3)"), s, scene);
  ASSERT_TRUE(go);
  planner_->arm().writeArm(Eigen::Map<const Eigen::VectorXd>(go->motions[0].q.back().data(), 7),
                           scene.qpos.data());
  s = progress(w_->domain(), s, act("goTo(p3)"));
  auto grasp = planner_->findPath(act("grasp(p3)"), s, scene);
  ASSERT_TRUE(grasp);
  ASSERT_EQ(grasp->motions.size(), 2u);
  EXPECT_EQ(grasp->motions[0].after, sim::GripperAction::kEngage);
  EXPECT_EQ(grasp->motions[0].payload, id("p3"));
  EXPECT_EQ(grasp->motions[1].after, sim::GripperAction::kKeep);
  const int b3 = planner_->payloadBody(id("p3"));
  // Going down the gripper may touch p3; coming up it carries it.
  CollisionScene down{scene.qpos.data(), -1, {}, b3};
  EXPECT_FALSE(pathCollides(*grasp, {down, down}));
  // Physically: engage at the bottom, lift; the world then says held at p3.
  for (const sim::ArmMotion& m : grasp->motions) sim::track(*w_, m);
  s = progress(w_->domain(), s, act("grasp(p3)"));
  EXPECT_EQ(w_->trueState(), s);
  scene = planningScene(*w_);
  auto move = planner_->findPath(act("moveTo(p3,l3)"), s, scene);
  ASSERT_TRUE(move);
  ASSERT_EQ(move->motions.size(), 2u);
  EXPECT_EQ(move->motions[0].after, sim::GripperAction::kRelease);
  CollisionScene carry{scene.qpos.data(), b3, scene.held_offset, -1};
  EXPECT_FALSE(pathCollides({{move->motions[0]}, {}, 0, 0}, {carry}));
  for (const sim::ArmMotion& m : move->motions) sim::track(*w_, m);
  EXPECT_EQ(w_->trueState(), progress(w_->domain(), s, act("moveTo(p3,l3)")));
}

TEST_F(PathsTest, PossGFollowsAPlanOnNominalScenes) {
  State s = w_->trueState();
  for (const Action& a : parsePlan(w_->domain(), "goTo(p3); grasp(p3); moveTo(p3,l3); goTo(p2)")) {
    EXPECT_TRUE(planner_->possG(a, s)) << toString(w_->domain(), a);
    s = progress(w_->domain(), s, a);
  }
  // grasp(p1) is not possible there: p1 is under p2 and the ee is at p2.
  EXPECT_FALSE(planner_->possG(act("grasp(p1)"), s));
}

TEST_F(PathsTest, LostPathEndsAtNoPlace) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 5; ++i) {
    auto path = planner_->findLostPath(w_->trueState(), planningScene(*w_), 0.02, rng);
    ASSERT_TRUE(path);
    EXPECT_EQ(eeAtArm(path->motions.back().q.back()), w_->domain().lost());
    std::array<double, 7> home;
    std::copy(sim::kHomePose.begin(), sim::kHomePose.end(), home.begin());
    w_->teleportArm(home);
  }
}

}  // namespace
}  // namespace pegaso::planner
