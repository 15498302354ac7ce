// No unintended contact: motions from an arm stopped short by a failure
// leave the towers they pass alone, and the watch records, as a realisation
// mismatch naming the action and the payloads, any payload that moves when
// no step of the outcome names it (docs/theory.md, "The true history in the
// simulator").
#include <gtest/gtest.h>

#include <cmath>

#include "bench/physics/acting.h"
#include "tests/fixtures/world.h"

namespace pegaso::physics {
namespace {

struct Forced {
  const char* action;
  bool success;
};

PlaceId id(const sim::World& w, const char* name) { return *w.domain().find(name); }
Action act(const sim::World& w, const char* text) { return parseAction(w.domain(), text); }

// The express pallet as it starts, with an Actor.
class WatchTest : public ::testing::Test {
 protected:
  // Gives payload `name` a horizontal speed (m/s) along the world's x axis,
  // then realises a successful goTo(p3), which names no payload that may move.
  ActionReport pushDuringGoTo(const char* name, double speed) {
    const mjModel* m = w_.model();
    w_.wakeAll();  // a payload set moving by hand is woken first (sim/sleep.h)
    w_.data()->qvel[m->jnt_dofadr[m->body_jntadr[w_.index().payload_body[id(w_, name)]]]] = speed;
    return actor_.realise(act(w_, "goTo(p3)"), Outcome{true, false, {}, 1.0});
  }

  fixtures::SettledWorld shipped_{"express_pallet.yaml", 5};
  sim::World& w_ = shipped_.world;
  Actor actor_{shipped_.s, w_, 11};
};

// The plan goTo(p3); grasp(p3); moveTo(p3,l3); goTo(l0); goTo(p2); ... with
// goTo(l0) failing: the arm turns back to where it put p3 down, low beside
// the tower on l2, and from there goes to p2. With these seeds, pegaso exec
// of that plan knocked p5 and p6 off l2 on the way.
TEST(NoContact, FromAFailedGoToHomeTheNextGoToLeavesTheTowerOnL2Alone) {
  const Forced plan[] = {{"goTo(p3)", true},      {"grasp(p3)", true}, {"moveTo(p3,l3)", true},
                         {"goTo(l0)", false},     {"goTo(p2)", true},  {"grasp(p2)", true},
                         {"moveTo(p2,l4)", true}, {"goTo(l0)", true}};
  for (uint64_t seed : {39, 128, 152, 249}) {
    fixtures::SettledWorld shipped("express_pallet.yaml", seed);
    sim::World& w = shipped.world;
    Actor actor(shipped.s, w, seed);
    for (const Forced& step : plan) {
      ActionReport r = actor.realise(act(w, step.action), Outcome{step.success, false, {}, 1.0});
      EXPECT_TRUE(r.planned) << seed << " " << step.action;
      EXPECT_EQ(r.physical, r.expected)
          << seed << " " << step.action << "\n expected " << r.expected.toString(w.domain())
          << "\n physical " << r.physical.toString(w.domain());
    }
    EXPECT_TRUE(actor.mismatches().empty()) << seed;
    const State now = w.trueState();
    EXPECT_TRUE(now.on(id(w, "p4"), id(w, "l2"))) << seed;
    EXPECT_TRUE(now.on(id(w, "p5"), id(w, "p4"))) << seed;
    EXPECT_TRUE(now.on(id(w, "p6"), id(w, "p5"))) << seed;
    EXPECT_EQ(now, stateAfter(w.domain(), actor.initial(), actor.history())) << seed;
  }
}

// p6 is pushed and slides on p5 while the arm goes to p3: the state read
// from physics is still the expected one, but the watch records it.
TEST_F(WatchTest, APayloadThatSlidesUnexplainedIsAMismatchNamingIt) {
  ActionReport r = pushDuringGoTo("p6", 0.5);
  EXPECT_EQ(r.physical, r.expected);
  EXPECT_EQ(r.moved, std::vector<int>{id(w_, "p6")});
  EXPECT_TRUE(r.mismatch());
  ASSERT_EQ(actor_.mismatches().size(), 1u);
  const monitor::Mismatch& m = actor_.mismatches()[0];
  EXPECT_EQ(m.index, 0);
  EXPECT_EQ(m.action, "goTo(p3)");
  EXPECT_EQ(m.moved, std::vector<std::string>{"p6"});
  EXPECT_EQ(m.seed, 11u);
}

// Pushed harder, p6 comes off the tower: the state disagrees too, and the
// mismatch still names p6.
TEST_F(WatchTest, APayloadKnockedOffIsAMismatchNamingIt) {
  ActionReport r = pushDuringGoTo("p6", 1.0);
  EXPECT_FALSE(r.physical == r.expected);
  EXPECT_EQ(r.physical.support(id(w_, "p6")), w_.domain().ground());
  ASSERT_EQ(actor_.mismatches().size(), 1u);
  EXPECT_EQ(actor_.mismatches()[0].moved, std::vector<std::string>{"p6"});
}

// What the outcome names may move: the grasped or moved payload (unless the
// failure is forced), the fallen or shifted one; a goTo names none.
TEST(Watch, ExplainedMoversAreThePayloadsTheOutcomeNames) {
  const Outcome ok{true, false, {}, 1.0}, forced{false, true, {}, 1.0};
  EXPECT_TRUE(explainedMovers(Action::goTo(2), ok).empty());
  EXPECT_EQ(explainedMovers(Action::grasp(2), ok), std::vector<int>{2});
  EXPECT_EQ(explainedMovers(Action::moveTo(1, 3), ok), std::vector<int>{1});
  EXPECT_TRUE(explainedMovers(Action::grasp(2), forced).empty());
  const Outcome fell{false, false, Exogenous::fall(2), 0.1};
  EXPECT_EQ(explainedMovers(Action::grasp(2), fell), std::vector<int>{2});
  const Outcome slid{false, false, Exogenous::shift(4, 7), 0.1};
  EXPECT_EQ(explainedMovers(Action::goTo(0), slid), std::vector<int>{4});
}

// The tolerances: a few millimetres, a few degrees.
TEST(Watch, MovesBeyondTheTolerancesAreSeen) {
  std::vector<PayloadPose> before(4), after(4);
  after[0].position[0] = 0.5 * kWatchDistance;  // within
  after[1].position[2] = 1.5 * kWatchDistance;  // beyond
  const double half = 0.75 * kWatchAngle;       // turned 1.5 kWatchAngle about z
  after[2].quat = {std::cos(half), 0, 0, std::sin(half)};
  after[3].position[1] = 0.1;  // explained
  EXPECT_EQ(unexplainedMoves(before, after, {3}), (std::vector<int>{1, 2}));
  EXPECT_NEAR(before[2].angle(after[2]), 1.5 * kWatchAngle, 1e-12);
  // The quaternion's sign is no rotation.
  PayloadPose flipped;
  flipped.quat = {-1, 0, 0, 0};
  EXPECT_NEAR(before[0].angle(flipped), 0.0, 1e-12);
}

}  // namespace
}  // namespace pegaso::physics
