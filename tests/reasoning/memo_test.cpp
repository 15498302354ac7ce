// Memo: each key's value computed once and shared, emptied when full,
// nothing remembered for a computation that throws; PlanKeyHash hashes
// equal keys alike and tells keys apart by every field.
#include "reasoning/memo.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

struct IntHash {
  size_t operator()(int k) const { return static_cast<size_t>(k) * 7; }
};

TEST(Memo, ComputesEachKeyOnceAndSharesTheValue) {
  Memo<int, std::string, IntHash> memo(10);
  int calls = 0;
  auto square = [&](int k) {
    return [&calls, k] {
      ++calls;
      return std::to_string(k * k);
    };
  };
  const auto a = memo.get(3, square(3));
  const auto b = memo.get(3, square(3));
  EXPECT_EQ(*a, "9");
  EXPECT_EQ(a, b);  // the same value, not a copy
  EXPECT_EQ(*memo.get(4, square(4)), "16");
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(memo.misses(), 2);
  EXPECT_EQ(memo.size(), 2u);
}

TEST(Memo, EmptiesWhenFullAndComputesAgain) {
  Memo<int, int, IntHash> memo(3);
  int calls = 0;
  for (int round = 0; round < 2; ++round)
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(*memo.get(k, [&] { return ++calls, 10 * k; }), 10 * k);
      EXPECT_LE(memo.size(), 3u);
    }
  EXPECT_EQ(calls, 10);  // 3 keys fit: 0 1 2, then 3 4 0 after emptying, ...
  EXPECT_EQ(*memo.get(4, [&] { return ++calls, -1; }), 40);  // 4 is still held
}

TEST(Memo, RemembersNothingForAComputationThatThrows) {
  Memo<int, int, IntHash> memo(4);
  EXPECT_THROW(memo.get(1, []() -> int { throw std::runtime_error("no"); }), std::runtime_error);
  EXPECT_EQ(memo.size(), 0u);
  EXPECT_EQ(*memo.get(1, [] { return 5; }), 5);
}

TEST(PlanKeyHash, EqualKeysHashAlikeAndEveryFieldCounts) {
  const Domain d = fixtures::threeByThree();
  const State s = State::fromTowers(d, {{{"l1", {"p1", "p2"}}}, {"p3"}, "", "l0"});
  const Plan plan = parsePlan(d, "goTo(p2); grasp(p2)");
  const PlanKey key{s, plan, perceptsOf(d, s)};
  PlanKey same = key;
  same.percepts[0].confidence = 0.5;  // confidence is not hashed, but compared
  EXPECT_EQ(PlanKeyHash{}(key), PlanKeyHash{}(same));
  EXPECT_FALSE(key == same);
  PlanKey other_state = key, other_plan = key, other_percept = key;
  other_state.from.setEE(*d.find("p2"));
  other_plan.plan.pop_back();
  other_percept.percepts[3].value = PerceptValue::kUnknown;
  for (const PlanKey* k : {&other_state, &other_plan, &other_percept}) {
    EXPECT_FALSE(*k == key);
    EXPECT_NE(PlanKeyHash{}(*k), PlanKeyHash{}(key));
  }
}

}  // namespace
}  // namespace pegaso
