// Control actions: their text form, Poss and successor-state effects.
#include "reasoning/action.h"

#include <gtest/gtest.h>

#include "reasoning/error.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::state;

class ActionTest : public fixtures::ThreeByThree {
 protected:
  State s = stacked();
};

TEST_F(ActionTest, PlansPrintAsTheyParse) {
  Plan p = parsePlan(d, "goTo(p1); grasp(p1); moveTo(p1,l3); goTo(l0)");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], Action::goTo(p1));
  EXPECT_EQ(p[2], Action::moveTo(p1, l3));
  EXPECT_EQ(toString(d, p), "goTo(p1); grasp(p1); moveTo(p1,l3); goTo(l0)");
  EXPECT_EQ(parsePlan(d, "  goTo( p2 ) ;grasp(p2 ) ; moveTo(p2 , p3)"),
            (Plan{Action::goTo(p2), Action::grasp(p2), Action::moveTo(p2, p3)}));
  EXPECT_TRUE(parsePlan(d, "  ").empty());
}

TEST_F(ActionTest, BadPlansAreInputErrorsNamingTheProblem) {
  auto message = [&](const std::string& text) {
    try {
      parsePlan(d, text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("goTo(p1); grasp(p9)").find("plan step 2"), std::string::npos);
  EXPECT_NE(message("goTo(p1); grasp(p9)").find("unknown object 'p9'"), std::string::npos);
  EXPECT_NE(message("fly(p1)").find("unknown action 'fly'"), std::string::npos);
  EXPECT_NE(message("moveTo(p1)").find("takes 2 arguments, not 1"), std::string::npos);
  EXPECT_NE(message("goTo(p1, p2)").find("takes 1 argument, not 2"), std::string::npos);
  EXPECT_NE(message("grasp(l1)").find("'l1' is not a payload"), std::string::npos);
  EXPECT_NE(message("goTo(ground)").find("is not a payload, a landmark or l0"), std::string::npos);
  EXPECT_NE(message("moveTo(p1, l0)").find("is not a payload or a landmark"), std::string::npos);
  EXPECT_NE(message("goTo(p1);; grasp(p1)").find("step 2 is empty"), std::string::npos);
  EXPECT_NE(message("goTo(p1").find("expected ')'"), std::string::npos);
  EXPECT_NE(message("goTo p1").find("expected a name"), std::string::npos);
}

TEST_F(ActionTest, GoToNeedsAnEmptyHand) {
  EXPECT_TRUE(poss(d, s, Action::goTo(p2)));
  EXPECT_TRUE(poss(d, s, Action::goTo(l2)));
  EXPECT_TRUE(poss(d, s, Action::goTo(d.l0())));
  State held = holdingP2();
  EXPECT_FALSE(poss(d, held, Action::goTo(l2)));
  EXPECT_FALSE(poss(d, held, Action::goTo(d.l0())));
  EXPECT_FALSE(poss(d, s, Action::goTo(d.ground())));
  EXPECT_FALSE(poss(d, s, Action::goTo(d.lost())));
}

TEST_F(ActionTest, GoToNeedsAClearPlaceOrHome) {
  EXPECT_FALSE(poss(d, s, Action::goTo(p1)));  // p2 is on p1
  EXPECT_FALSE(poss(d, s, Action::goTo(l1)));  // a tower stands on l1
  EXPECT_TRUE(poss(d, s, Action::goTo(p2)));   // the top of that tower
  EXPECT_TRUE(poss(d, s, Action::goTo(p3)));   // a clear payload on ground
  EXPECT_TRUE(poss(d, s, Action::goTo(l3)));   // a clear landmark
  // Wherever the end effector is, even at the covered payload itself.
  const State at_p1 = stacked("p1");
  EXPECT_FALSE(poss(d, at_p1, Action::goTo(p1)));
  EXPECT_TRUE(poss(d, at_p1, Action::goTo(d.l0())));
  const State lost = stacked("lost");
  EXPECT_FALSE(poss(d, lost, Action::goTo(l1)));
  EXPECT_TRUE(poss(d, lost, Action::goTo(d.l0())));
  // Once p2 is off p1, p1 and then l1 (p1 gone too) can be reached.
  const State lifted = holdingP2();
  State put = progress(d, lifted, Action::moveTo(p2, l2));
  EXPECT_TRUE(poss(d, put, Action::goTo(p1)));
  EXPECT_FALSE(poss(d, put, Action::goTo(l1)));
  EXPECT_FALSE(poss(d, put, Action::goTo(l2)));
  put.setOn(p1, d.ground());
  EXPECT_TRUE(poss(d, put, Action::goTo(l1)));
}

TEST_F(ActionTest, GraspNeedsTheEndEffectorAtAClearPayloadAndAnEmptyHand) {
  State at_p2 = progress(d, s, Action::goTo(p2));
  EXPECT_TRUE(poss(d, at_p2, Action::grasp(p2)));
  EXPECT_FALSE(poss(d, s, Action::grasp(p2)));      // the end effector is at l0
  State at_p1 = stacked("p1");                      // (reached before p2 was put on p1)
  EXPECT_FALSE(poss(d, at_p1, Action::grasp(p1)));  // p2 is on p1
  State at_p3 = progress(d, s, Action::goTo(p3));
  EXPECT_TRUE(poss(d, at_p3, Action::grasp(p3)));  // a payload on ground can be grasped
  State held = holdingP2();
  held.setEE(p3);
  EXPECT_FALSE(poss(d, held, Action::grasp(p3)));  // the hand is full
  State at_l1 = progress(d, s, Action::goTo(l1));
  EXPECT_FALSE(poss(d, at_l1, Action::grasp(l1)));  // not a payload
}

TEST_F(ActionTest, MoveToNeedsTheHeldPayloadAndAClearLandmarkOrPalletPayload) {
  State held = holdingP2();
  EXPECT_TRUE(poss(d, held, Action::moveTo(p2, l2)));
  EXPECT_TRUE(poss(d, held, Action::moveTo(p2, p1)));   // p1 is on the pallet and clear
  EXPECT_FALSE(poss(d, held, Action::moveTo(p2, p3)));  // p3 lies on ground
  EXPECT_FALSE(poss(d, held, Action::moveTo(p2, l1)));  // l1 is not clear
  EXPECT_FALSE(poss(d, held, Action::moveTo(p2, p2)));  // onto itself
  EXPECT_FALSE(poss(d, held, Action::moveTo(p1, l2)));  // p1 is not held
  EXPECT_FALSE(poss(d, s, Action::moveTo(p2, l2)));     // nothing is held
}

TEST_F(ActionTest, SuccessorStateEffects) {
  State a = progress(d, s, Action::goTo(p2));
  EXPECT_EQ(a.ee(), p2);
  EXPECT_EQ(a.support(p2), p1);  // nothing else changes

  State b = progress(d, a, Action::grasp(p2));
  EXPECT_EQ(b.holding(), p2);
  EXPECT_EQ(b.support(p2), State::kHeld);
  EXPECT_TRUE(b.clear(p1));
  EXPECT_EQ(b.ee(), p2);

  State c = progress(d, b, Action::moveTo(p2, l2));
  EXPECT_EQ(c.support(p2), l2);
  EXPECT_EQ(c.holding(), State::kNone);
  EXPECT_EQ(c.ee(), p2);
  EXPECT_EQ(c, state(d, {{{"l1", {"p1"}}, {"l2", {"p2"}}}, {"p3"}, "", "p2"}));

  State inPlace = s;
  progressInPlace(d, inPlace, Action::goTo(p2));
  EXPECT_EQ(inPlace, a);
}

}  // namespace
}  // namespace pegaso
