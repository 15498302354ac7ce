// No stack grows past what the arm builds where it stands (docs/theory.md,
// "Control actions"): moveTo(x, y) needs the tower under y, with x on top,
// no higher than the stack limit of the landmark it stands on, a static
// fact the Domain carries from LandmarkSpec::max_stack.
//
// World: p1, p2, p3 boxes 5 cm high, p4 a box 10 cm high; l1 holds stacks
// up to 10 cm, l2 has no limit.
#include <gtest/gtest.h>

#include "reasoning/action.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::id;
using fixtures::state;

Scenario world() {
  Scenario s;
  for (int i = 1; i <= 4; ++i) {
    PayloadSpec p;
    p.name = "p" + std::to_string(i);
    p.size = {0.025, 0.025, i == 4 ? 0.05 : 0.025};
    s.payloads.push_back(p);
  }
  s.landmarks.push_back({"l1", {0.4, 0.0}, {0.04, 0.04}, 0.10});
  s.landmarks.push_back({"l2", {0.4, 0.2}, {0.04, 0.04}});
  return s;
}

Action moveTo(const Domain& d, const char* x, const char* y) {
  return {ActionType::kMoveTo, id(d, x), id(d, y)};
}

TEST(StackLimit, HeightsAndLimitsComeFromTheScenario) {
  const Domain d = Domain::fromScenario(world());
  EXPECT_DOUBLE_EQ(d.height(id(d, "p1")), 0.05);
  EXPECT_DOUBLE_EQ(d.height(id(d, "p4")), 0.10);
  EXPECT_TRUE(d.stackFits(id(d, "l1"), 0.10));
  EXPECT_FALSE(d.stackFits(id(d, "l1"), 0.101));
  EXPECT_TRUE(d.stackFits(id(d, "l2"), 5.0));
}

TEST(StackLimit, MoveToIsPossibleUpToTheLimitOfTheTowersLandmark) {
  const Domain d = Domain::fromScenario(world());
  // p2 held; p1 alone on l1: two boxes make 10 cm, the limit.
  const State one = state(d, {{{"l1", {"p1"}}, {"l2", {"p3", "p4"}}}, {}, "p2", "p2"});
  EXPECT_TRUE(poss(d, one, moveTo(d, "p2", "p1")));
  // On l2, without a limit, onto a 15 cm tower.
  EXPECT_TRUE(poss(d, one, moveTo(d, "p2", "p4")));
  // p4 held: 5 cm on l1 plus 10 cm is past the limit; alone on l1 it fits.
  const State tall = state(d, {{{"l1", {"p1"}}, {"l2", {"p3", "p2"}}}, {}, "p4", "p4"});
  EXPECT_FALSE(poss(d, tall, moveTo(d, "p4", "p1")));
  const State bare = state(d, {{{"l2", {"p1", "p3", "p2"}}}, {}, "p4", "p4"});
  EXPECT_TRUE(poss(d, bare, moveTo(d, "p4", "l1")));
  // Three boxes on l1: the tower under the top counts down to the landmark.
  const State two = state(d, {{{"l1", {"p1", "p3"}}, {"l2", {"p4"}}}, {}, "p2", "p2"});
  EXPECT_FALSE(poss(d, two, moveTo(d, "p2", "p3")));
}

TEST(StackLimit, ADomainWithoutHeightsHasNoLimit) {
  const Domain d({"p1", "p2", "p3"}, {"l1"});
  const State s = state(d, {{{"l1", {"p1", "p2"}}}, {}, "p3", "p3"});
  EXPECT_TRUE(poss(d, s, moveTo(d, "p3", "p2")));
}

}  // namespace
}  // namespace pegaso
