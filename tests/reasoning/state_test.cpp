// The state: towers in and out, the derived fluents, and the packed form
// the tables of the dynamic programs keep.
#include "reasoning/state.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "reasoning/error.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::state;
using fixtures::ThreeByThree;

using StateTest = ThreeByThree;

TEST_F(StateTest, ANewStateHasEveryPayloadOnGroundAndTheArmHomeEmptyHanded) {
  const State s(d);
  ASSERT_EQ(s.numPayloads(), 3);
  for (int x = 0; x < 3; ++x) EXPECT_EQ(s.support(x), d.ground()) << x;
  EXPECT_EQ(s.holding(), State::kNone);
  EXPECT_EQ(s.ee(), d.l0());
}

TEST_F(StateTest, TowersGiveSupportsBottomFirstAndComeBackUnchanged) {
  const Towers t{{{"l1", {"p1", "p2"}}}, {"p3"}, "", "p2"};
  const State s = State::fromTowers(d, t);
  EXPECT_EQ(s.support(p1), l1);
  EXPECT_EQ(s.support(p2), p1);
  EXPECT_EQ(s.support(p3), d.ground());
  EXPECT_EQ(s.ee(), p2);
  EXPECT_EQ(s.toTowers(d), t);
}

TEST_F(StateTest, AHeldPayloadIsOnNothingAndNamedAsHeld) {
  const State s = holdingP2();
  EXPECT_EQ(s.support(p2), State::kHeld);
  EXPECT_EQ(s.holding(), p2);
  EXPECT_EQ(s.toTowers(d).holding, "p2");
  EXPECT_EQ(s.bottom(d, p2), State::kHeld);
  EXPECT_FALSE(s.onPallet(d, p2));
}

// Every tower comes back in landmark order, whatever order it was given in.
TEST_F(StateTest, TowersComeBackInLandmarkOrder) {
  const State s = state(d, {{{"l3", {"p3"}}, {"l1", {"p1"}}}, {"p2"}, "", "l0"});
  const Towers t = s.toTowers(d);
  ASSERT_EQ(t.towers.size(), 2u);
  EXPECT_EQ(t.towers[0].first, "l1");
  EXPECT_EQ(t.towers[1].first, "l3");
}

TEST_F(StateTest, BadTowersAreInputErrorsNamingTheObject) {
  auto message = [&](const Towers& t) {
    try {
      State::fromTowers(d, t);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({{{"l9", {"p1"}}}, {"p2", "p3"}, "", "l0"}), "state: 'l9' is not a landmark");
  EXPECT_EQ(message({{{"p1", {"p2"}}}, {"p1", "p3"}, "", "l0"}), "state: 'p1' is not a landmark");
  EXPECT_EQ(message({{{"l1", {"p1", "l2"}}}, {"p2", "p3"}, "", "l0"}),
            "state: 'l2' is not a payload");
  EXPECT_EQ(message({{{"l1", {"p1"}}}, {"p1", "p2", "p3"}, "", "l0"}),
            "state: payload 'p1' appears twice");
  EXPECT_EQ(message({{{"l1", {"p1"}}}, {"p3"}, "p1", "p1"}), "state: payload 'p1' appears twice");
  EXPECT_EQ(message({{{"l1", {"p1"}}}, {"p3"}, "", "l0"}), "state: payload 'p2' is missing");
  EXPECT_EQ(message({{}, {"p1", "p2", "p3"}, "", "ground"}),
            "state: ee 'ground' is not a payload, landmark, l0 or lost");
  EXPECT_EQ(message({{{"l1", {"p1"}}, {"l1", {"p2"}}}, {"p3"}, "", "l0"}),
            "state: 'p1' and 'p2' on one support");
  // Many on ground, and lost, are states.
  EXPECT_EQ(message({{}, {"p1", "p2", "p3"}, "", "lost"}), "accepted");
}

TEST_F(StateTest, TheInitialStateOfAScenarioIsItsTowersWithTheArmHome) {
  Scenario sc;
  sc.initial_towers = {{"l2", {"p3", "p1"}}};
  sc.initial_ground = {"p2"};
  const State s = State::initial(d, sc);
  EXPECT_EQ(s.support(p3), l2);
  EXPECT_EQ(s.support(p1), p3);
  EXPECT_EQ(s.support(p2), d.ground());
  EXPECT_EQ(s.holding(), State::kNone);
  EXPECT_EQ(s.ee(), d.l0());
  sc.initial_ground.clear();
  EXPECT_THROW(State::initial(d, sc), InputError);
}

TEST_F(StateTest, ClearIsNothingDirectlyOnIt) {
  const State s = stacked();
  EXPECT_FALSE(s.clear(l1));
  EXPECT_FALSE(s.clear(p1));
  EXPECT_TRUE(s.clear(p2));
  EXPECT_TRUE(s.clear(p3));
  EXPECT_TRUE(s.clear(l2));
}

TEST_F(StateTest, TheBottomOfAPayloadIsTheLandmarkOrGroundUnderItsTower) {
  const State s = stacked();
  EXPECT_EQ(s.bottom(d, p2), l1);
  EXPECT_EQ(s.bottom(d, p1), l1);
  EXPECT_EQ(s.bottom(d, p3), d.ground());
  EXPECT_TRUE(s.onPallet(d, p2));
  EXPECT_FALSE(s.onPallet(d, p3));
  EXPECT_TRUE(s.badPosition(d, p3));
  EXPECT_FALSE(s.badPosition(d, p2));
  // A payload on one on ground is off the pallet, and not itself on ground.
  State u = state(d, {{{"l1", {"p1"}}}, {"p2", "p3"}, "", "l0"});
  u.setOn(p2, p3);
  EXPECT_EQ(u.bottom(d, p2), d.ground());
  EXPECT_FALSE(u.onPallet(d, p2));
  EXPECT_FALSE(u.badPosition(d, p2));
}

TEST_F(StateTest, ToStringIsTheJsonOfItsTowers) {
  EXPECT_EQ(stacked("p2").toString(d),
            R"({"towers": {"l1": ["p1", "p2"]}, "ground": ["p3"], "holding": null, "ee": "p2"})");
  EXPECT_EQ(holdingP2().toString(d),
            R"({"towers": {"l1": ["p1"]}, "ground": ["p3"], "holding": "p2", "ee": "p2"})");
}

TEST_F(StateTest, PackingKeepsEverySupportTheHeldPayloadAndTheEndEffector) {
  const State a = holdingP2();
  ASSERT_EQ(a.packedSize(), 5);
  std::vector<int8_t> bytes(a.packedSize(), 99);
  a.pack(bytes.data());
  EXPECT_EQ(bytes, (std::vector<int8_t>{static_cast<int8_t>(l1), State::kHeld,
                                        static_cast<int8_t>(d.ground()), static_cast<int8_t>(p2),
                                        static_cast<int8_t>(p2)}));
  State b = stacked("lost");
  ASSERT_NE(a, b);
  b.unpack(bytes.data());
  EXPECT_EQ(a, b);
}

TEST_F(StateTest, EqualStatesHashEquallyAndOneMoveChangesTheHash) {
  const State a = stacked(), b = stacked();
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(StateHash{}(a), a.hash());
  State c = a;
  c.setEE(l2);
  EXPECT_NE(a.hash(), c.hash());
  State e = a;
  e.setOn(p3, l3);
  EXPECT_NE(a.hash(), e.hash());
}

TEST(StateLimits, MoreObjectsThanPackedBytesHoldAreRefused) {
  std::vector<std::string> payloads, landmarks{"l1"};
  for (int i = 0; i < 124; ++i) payloads.push_back("p" + std::to_string(i));
  EXPECT_THROW(State(Domain(payloads, landmarks)), std::logic_error);
  payloads.pop_back();
  EXPECT_NO_THROW(State(Domain(payloads, landmarks)));
}

}  // namespace
}  // namespace pegaso
