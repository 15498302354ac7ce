// The canonical form of lumping: states that differ by a permutation of
// their dead payloads get the same bytes, other states keep theirs apart.
#include "reasoning/internal/lumping.h"

#include <gtest/gtest.h>

#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::state;

// The bytes of s in canonical form at `depth`.
std::vector<int8_t> form(const DeadPayloads& dead, const State& s, size_t depth) {
  std::vector<uint64_t> words((s.packedSize() + 7) / 8, 0);
  PackedState packed{reinterpret_cast<int8_t*>(words.data()), s.numPayloads()};
  s.pack(packed.bytes);
  dead.canonicalise(packed, depth);
  return std::vector<int8_t>(packed.bytes, packed.bytes + s.packedSize());
}

struct Lumping : ::testing::Test {
  Domain d{{"p1", "p2", "p3", "p4"}, {"l1", "l2", "l3"}};
  // p1, p2 and p3 are moved, then never named again: dead after step 3.
  Plan plan = parsePlan(d, "grasp(p1); grasp(p2); grasp(p3); goTo(p4)");
  State start = state(d, {{{"l1", {"p1", "p2", "p3"}}}, {"p4"}, "", "l0"});
  DeadPayloads dead{d, Belief::known(start), plan, {}};

  std::vector<int8_t> canonical(const Towers& t, size_t depth = 3) const {
    return form(dead, state(d, t), depth);
  }
};

TEST_F(Lumping, PermutedDeadPayloadsShareTheirForm) {
  auto a = canonical({{{"l1", {"p1"}}, {"l2", {"p2", "p3"}}}, {"p4"}, "", "l0"});
  EXPECT_EQ(a, canonical({{{"l1", {"p3"}}, {"l2", {"p1", "p2"}}}, {"p4"}, "", "l0"}));
  EXPECT_EQ(a, canonical({{{"l1", {"p2"}}, {"l2", {"p3", "p1"}}}, {"p4"}, "", "l0"}));
  // Another shape, or a named payload in another place, stay apart.
  EXPECT_NE(a, canonical({{{"l1", {"p1", "p2"}}, {"l2", {"p3"}}}, {"p4"}, "", "l0"}));
  EXPECT_NE(a, canonical({{{"l1", {"p1"}}, {"l2", {"p2", "p3", "p4"}}}, {}, "", "l0"}));
  // Before step 3, p3 is still named: it is not exchanged.
  EXPECT_NE(canonical({{{"l1", {"p1"}}, {"l2", {"p2", "p3"}}}, {"p4"}, "", "l0"}, 2),
            canonical({{{"l1", {"p3"}}, {"l2", {"p1", "p2"}}}, {"p4"}, "", "l0"}, 2));
}

TEST_F(Lumping, TowersOnGroundByTheirFirstNamedPayload) {
  EXPECT_EQ(canonical({{{"l1", {"p3"}}}, {"p1", "p2", "p4"}, "", "l0"}),
            canonical({{{"l1", {"p1"}}}, {"p2", "p3", "p4"}, "", "l0"}));
  // p4 on a dead payload on ground: which one does not matter, and towers
  // of dead payloads on ground are told apart by their heights only.
  State a = state(d, {{{"l1", {"p3"}}}, {"p1", "p2", "p4"}, "", "l0"});
  a.setOn(3, 1);  // p4 on p2
  State b = a;
  b.setOn(3, 0);  // p4 on p1
  EXPECT_EQ(form(dead, a, 3), form(dead, b, 3));
  State c = state(d, {{}, {"p1", "p2", "p3", "p4"}, "", "l0"});
  c.setOn(0, 1);  // p1 on p2: a tower of two, and p3 alone
  State e = c;
  e.setOn(0, d.ground());
  e.setOn(2, 0);  // p3 on p1: a tower of two, and p2 alone
  EXPECT_EQ(form(dead, c, 3), form(dead, e, 3));
  EXPECT_NE(form(dead, c, 3), form(dead, a, 3));
}

TEST_F(Lumping, HeldPayloadAndEndEffectorStayNamed) {
  auto a = canonical({{{"l1", {"p2"}}, {"l2", {"p3"}}}, {"p4"}, "p1", "p1"});
  EXPECT_EQ(a, canonical({{{"l1", {"p3"}}, {"l2", {"p2"}}}, {"p4"}, "p1", "p1"}));
  EXPECT_NE(a, canonical({{{"l1", {"p1"}}, {"l2", {"p3"}}}, {"p4"}, "p2", "p2"}));
  // The end effector at p2 pins it: p2 and p3 are not exchanged.
  EXPECT_NE(canonical({{{"l1", {"p2"}}, {"l2", {"p3"}}}, {"p1", "p4"}, "", "p2"}),
            canonical({{{"l1", {"p3"}}, {"l2", {"p2"}}}, {"p1", "p4"}, "", "p2"}));
}

TEST_F(Lumping, PerceptsThatPlaceAPayloadKeepItNamed) {
  // isOn(p3, l2) known: p3 is no dead payload; p1 and p2 still are.
  DeadPayloads seen{
      d, Belief::known(start), plan, {Percept::isOn(2, d.landmark(1), PerceptValue::kFalse)}};
  auto at = [&](const Towers& t) { return form(seen, state(d, t), 3); };
  EXPECT_NE(at({{{"l1", {"p1"}}, {"l2", {"p2", "p3"}}}, {"p4"}, "", "l0"}),
            at({{{"l1", {"p3"}}, {"l2", {"p1", "p2"}}}, {"p4"}, "", "l0"}));
  EXPECT_EQ(at({{{"l1", {"p1"}}, {"l2", {"p2", "p3"}}}, {"p4"}, "", "l0"}),
            at({{{"l1", {"p2"}}, {"l2", {"p1", "p3"}}}, {"p4"}, "", "l0"}));
}

TEST_F(Lumping, PayloadsThatNeverMovedAreLeftAlone) {
  // Nothing moves p1 or p2 and every world has them where they are: a
  // permutation of them is no state of the tree, so they are not lumped.
  DeadPayloads still{d, Belief::known(start), parsePlan(d, "grasp(p3); goTo(p4)"), {}};
  EXPECT_NE(form(still, state(d, {{{"l1", {"p1"}}, {"l2", {"p2"}}}, {"p3", "p4"}, "", "l0"}), 2),
            form(still, state(d, {{{"l1", {"p2"}}, {"l2", {"p1"}}}, {"p3", "p4"}, "", "l0"}), 2));
}

}  // namespace
}  // namespace pegaso
