// Exogenous effects, the event notation, trans, and the tie order.
#include "reasoning/event.h"

#include <gtest/gtest.h>

#include "reasoning/error.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::state;

class EventTest : public fixtures::ThreeByThree {
 protected:
  State holding = holdingP2();
};

TEST_F(EventTest, SlipLosesTheEndEffectorAndKeepsWhatIsHeld) {
  State s = holding;
  applyExogenous(d, s, Exogenous::slip());
  EXPECT_EQ(s.ee(), d.lost());
  EXPECT_EQ(s.holding(), p2);
  EXPECT_EQ(s.support(p2), State::kHeld);
}

TEST_F(EventTest, FallPutsThePayloadOnGroundAndLosesAnEndEffectorAtIt) {
  State s = holding;
  applyExogenous(d, s, Exogenous::fall(p2));
  EXPECT_EQ(s, state(d, {{{"l1", {"p1"}}}, {"p3", "p2"}, "", "lost"}));
  EXPECT_TRUE(s.badPosition(d, p2));
  // The end effector elsewhere stays where it is.
  State t = stacked("l2");
  applyExogenous(d, t, Exogenous::fall(p2));
  EXPECT_EQ(t.ee(), l2);
  EXPECT_EQ(t.support(p2), d.ground());
  EXPECT_TRUE(t.clear(p1));
}

TEST_F(EventTest, ShiftPutsThePayloadOnTheLandmark) {
  State s = stacked("p2");
  applyExogenous(d, s, Exogenous::shift(p2, l3));
  EXPECT_EQ(s, state(d, {{{"l1", {"p1"}}, {"l3", {"p2"}}}, {"p3"}, "", "lost"}));
  State t = stacked();
  applyExogenous(d, t, Exogenous::shift(p2, l3));
  EXPECT_EQ(t.ee(), d.l0());
}

TEST_F(EventTest, StepsPrintInThePapersNotationAndParseBack) {
  const std::vector<std::string> texts = {"<1,goTo(p1)>", "<0,grasp(p1)>", "fall(p1)",
                                          "shift(p2,l3)", "slip",          "<1,moveTo(p1,p2)>"};
  Event e = parseEvent(d, texts);
  ASSERT_EQ(e.size(), texts.size());
  EXPECT_EQ(e[0], Step::ok(Action::goTo(p1)));
  EXPECT_EQ(e[1], Step::failed(Action::grasp(p1)));
  EXPECT_EQ(e[2], Step::nature(Exogenous::fall(p1)));
  EXPECT_EQ(e[3], Step::nature(Exogenous::shift(p2, l3)));
  EXPECT_EQ(e[4], Step::nature(Exogenous::slip()));
  EXPECT_EQ(toStrings(d, e), texts);
  EXPECT_EQ(parseStep(d, " < 0 , goTo( l2 ) > "), Step::failed(Action::goTo(l2)));
  EXPECT_EQ(parseEvent(d, "<1,goTo(p1)>; slip"),
            (Event{Step::ok(Action::goTo(p1)), Step::nature(Exogenous::slip())}));
  EXPECT_EQ(toString(d, parseEvent(d, "<1,goTo(p1)>;slip")), "<1,goTo(p1)>; slip");
}

TEST_F(EventTest, BadStepsAreInputErrors) {
  for (const char* bad : {"<2,goTo(p1)>", "<1,goTo(p1)", "<1 goTo(p1)>", "fall(l1)", "fall(p9)",
                          "shift(p1,p2)", "shift(p1)", "slip(p1)", "jump", "<1,fly(p1)>"})
    EXPECT_THROW(parseStep(d, bad), InputError) << bad;
}

TEST_F(EventTest, TransDropsTheFailedControlSteps) {
  Event e = parseEvent(d, "<1,goTo(p2)>; <0,grasp(p2)>; fall(p2); <0,moveTo(p2,l2)>; <1,goTo(l0)>");
  EXPECT_EQ(toString(d, trans(e)), "<1,goTo(p2)>; fall(p2); <1,goTo(l0)>");
  EXPECT_EQ(exogenousCount(e), 1);
  EXPECT_EQ(failureCount(e), 2);
  State s0 = stacked();
  State end = state(d, {{{"l1", {"p1"}}}, {"p3", "p2"}, "", "l0"});
  EXPECT_EQ(stateAfter(d, s0, e), end);
  Situation sit = explainedSituation(s0, e);
  EXPECT_EQ(sit.initial, s0);
  EXPECT_EQ(sit.history, trans(e));
  EXPECT_EQ(sit.state(d), end);
}

TEST_F(EventTest, TieOrderComparesTheFirstDifferingStep) {
  auto less = [&](const char* a, const char* b) {
    return compareTieOrder(d, parseEvent(d, a), parseEvent(d, b)) < 0;
  };
  // Success before failure.
  EXPECT_TRUE(less("<1,goTo(p1)>; <0,grasp(p1)>", "<0,goTo(p1)>; <1,grasp(p1)>"));
  // "none" (the next control step) before any exogenous action.
  EXPECT_TRUE(less("<0,goTo(p1)>; <0,goTo(l2)>; slip", "<0,goTo(p1)>; slip; <0,goTo(l2)>"));
  EXPECT_TRUE(less("<0,goTo(p1)>", "<0,goTo(p1)>; slip"));
  // slip, fall, shift.
  EXPECT_TRUE(less("<0,moveTo(p1,l2)>; slip", "<0,moveTo(p1,l2)>; fall(p1)"));
  EXPECT_TRUE(less("<0,grasp(p1)>; fall(p1)", "<0,grasp(p1)>; shift(p1,l2)"));
  // Arguments by name.
  EXPECT_TRUE(less("<0,grasp(p1)>; shift(p1,l2)", "<0,grasp(p1)>; shift(p1,l3)"));
  EXPECT_FALSE(less("<0,grasp(p1)>; shift(p1,l2)", "<0,grasp(p1)>; shift(p1,l2)"));
  EXPECT_TRUE(compareTieOrder(d, parseEvent(d, "slip"), parseEvent(d, "slip")) == 0);
}

TEST(EventNames, ArgumentsCompareByNameNotByNumber) {
  // l10 is declared after l2 but sorts before it.
  Domain d({"p1"}, {"l1", "l2", "l10"});
  EXPECT_TRUE(compareSteps(d, parseStep(d, "shift(p1,l10)"), parseStep(d, "shift(p1,l2)")) < 0);
}

}  // namespace
}  // namespace pegaso
