// Payloads on the ground beside towers (docs/theory.md, "The true history in
// the simulator"; docs/design.md, "Motions"): a fallen payload rests where
// the gripper can come down on it clear of every tower, and one carried from
// beside a tower onto it keeps the clearance until it comes down on top.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bench/physics/acting.h"
#include "bench/physics/arrange_scene.h"
#include "sim/realise.h"
#include "sim/realise_ground.h"
#include "tests/fixtures/world.h"

namespace pegaso::physics {
namespace {

PlaceId id(const sim::World& w, const char* name) { return *w.domain().find(name); }
Action act(const sim::World& w, const char* text) { return parseAction(w.domain(), text); }

// The express pallet in state `t`, with payload `x` moved to rest upright at
// (x, y) of the pallet, turned by yaw.
struct GroundScene {
  GroundScene(const Towers& t, const char* x, double at_x, double at_y, double yaw) {
    arrangeScene(w, shipped.s, t, 17);
    const double z = w.index().places.pallet_top + sim::restingHalfHeight(w, id(w, x));
    sim::teleportPayload(w, id(w, x), {at_x, at_y, z}, yaw);
    mj_forward(w.model(), w.data());
    sim::hold(w, sim::kComeToRest);
  }
  fixtures::SettledWorld shipped{"express_pallet.yaml", 5};
  sim::World& w = shipped.world;
};

// Pegaso run of express_pallet, seed 2270958130545493676: p2 fell 11 cm in
// front of the tower [p4, p6] on l4 and was then put on p6. The carry went
// straight from beside the tower towards the place above it, checked against
// p6 without the clearance, and swept p6 off p4 on the way.
TEST(CarryOntoATower, FromBesideItLeavesTheTowerStanding) {
  const Towers t{{{"l3", {"p3", "p1", "p5"}}, {"l4", {"p4", "p6"}}}, {"p2"}, "", "l0"};
  GroundScene scene(t, "p2", 0.6260, -0.2092, 2 * std::atan2(0.777, 0.629));
  sim::World& w = scene.w;
  ASSERT_EQ(w.trueTowers(), t);
  Actor actor(scene.shipped.s, w, 23);
  for (const char* a : {"goTo(p2)", "grasp(p2)", "moveTo(p2,p6)", "goTo(l0)"}) {
    ActionReport r = actor.realise(act(w, a), Outcome{true, false, {}, 1.0});
    EXPECT_TRUE(r.planned) << a;
    EXPECT_EQ(r.physical, r.expected) << a << "\n physical " << r.physical.toString(w.domain());
    EXPECT_TRUE(r.moved.empty()) << a;
  }
  EXPECT_TRUE(actor.mismatches().empty());
  const State now = w.trueState();
  EXPECT_TRUE(now.on(id(w, "p6"), id(w, "p4")));
  EXPECT_TRUE(now.on(id(w, "p2"), id(w, "p6")));
}

// Whether the planner finds goTo(x) from l0 and then grasp(x) from where
// goTo left the arm.
bool goesDownOn(Actor& actor, sim::World& w, int x) {
  State s = w.trueState();
  planner::Planner& planner = actor.planner();
  auto go = planner.findPath(Action::goTo(x), s, planner::planningScene(w));
  if (!go) return false;
  const std::vector<double>& end = go->motions.back().q.back();
  std::array<double, sim::kArmJoints> q{};
  std::copy(end.begin(), end.end(), q.begin());
  w.teleportArm(q);
  mj_forward(w.model(), w.data());
  progressInPlace(w.domain(), s, Action::goTo(x));
  return planner.findPath(Action::grasp(x), s, planner::planningScene(w)).has_value();
}

// Pegaso run of express_pallet, seed 8392123148533390784: p6 fell 2 cm off
// the slot of l3, beside the tower [p3, p1, p5]. The payload was clear of the
// slot, but the gripper's flange (wider than p6) was not clear of the tower
// by the planner's 2 cm, so grasp(p6) had no path. That spot is no free
// ground now, and p6 fallen on any free ground can be grasped.
TEST(FallenPayload, RestsWhereTheGripperCanComeDownOnIt) {
  const Towers t{{{"l3", {"p3", "p1", "p5"}}, {"l4", {"p4"}}, {"l5", {"p2"}}}, {"p6"}, "", "l0"};
  GroundScene scene(t, "p6", 0.3441, 0.1172, 2 * std::atan2(0.995, -0.101));
  sim::World& w = scene.w;
  ASSERT_EQ(w.trueTowers(), t);
  const int p6 = id(w, "p6");
  const auto& places = w.index().places;
  const double r = sim::footprintRadius(w, p6);
  const std::vector<sim::Disc> others = sim::payloadFootprints(w, p6);
  EXPECT_FALSE(sim::isFreeGround(places, r, others, 0.3441, 0.1172));
  Actor actor(scene.shipped.s, w, 12);
  const std::vector<double> home = w.qpos();
  EXPECT_FALSE(goesDownOn(actor, w, p6));
  std::mt19937_64 rng(12);
  for (int fall = 0; fall < 30; ++fall) {
    auto spot = sim::freeGroundSpot(places, r, others, rng);
    ASSERT_TRUE(spot);
    std::copy(home.begin(), home.end(), w.data()->qpos);
    const double z = places.pallet_top + sim::restingHalfHeight(w, p6);
    sim::teleportPayload(w, p6, {(*spot)[0], (*spot)[1], z});
    mj_forward(w.model(), w.data());
    EXPECT_TRUE(goesDownOn(actor, w, p6)) << (*spot)[0] << " " << (*spot)[1];
  }
}

}  // namespace
}  // namespace pegaso::physics
