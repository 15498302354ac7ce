// One layer of the event tree: interning distinct states, the packed view
// the effects run on, the filter of settled payloads, and the expansion of
// a layer by one action.
#include "reasoning/internal/state_layer.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::kNo;
using fixtures::kYes;
using fixtures::ThreeByThree;

using StateLayerTest = ThreeByThree;

// Every state of the three payloads with the arm home and the hand empty
// that has at most one payload on each landmark (the others on ground).
std::vector<State> flatStates(const Domain& d) {
  std::vector<State> out;
  const int places = d.numLandmarks() + 1;  // a landmark, or ground
  for (int a = 0; a < places; ++a)
    for (int b = 0; b < places; ++b)
      for (int c = 0; c < places; ++c) {
        const int at[] = {a, b, c};
        State s(d);
        std::set<int> used;
        bool ok = true;
        for (int x = 0; x < 3; ++x) {
          if (at[x] == d.numLandmarks()) continue;
          ok = ok && used.insert(at[x]).second;
          s.setOn(x, d.landmark(at[x]));
        }
        if (ok) out.push_back(s);
      }
  return out;
}

TEST_F(StateLayerTest, InterningNumbersDistinctStatesInOrderOfArrival) {
  StateLayer layer(stacked());
  EXPECT_EQ(layer.size(), 0);
  EXPECT_EQ(layer.intern(stacked()), 0);
  EXPECT_EQ(layer.intern(holdingP2()), 1);
  EXPECT_EQ(layer.intern(stacked()), 0);
  EXPECT_EQ(layer.intern(stacked("p2")), 2);
  EXPECT_EQ(layer.size(), 3);
  EXPECT_EQ(layer.state(1), holdingP2());
  State s = stacked();
  layer.load(2, &s);
  EXPECT_EQ(s, stacked("p2"));
}

// 3 payloads and 2 bytes more fit one word; 7 payloads and 2 more need two.
TEST_F(StateLayerTest, AStateTakesAsManyWordsAsItsPackedBytesNeed) {
  EXPECT_EQ(StateLayer(stacked()).width(), 1);
  const Domain big({"p1", "p2", "p3", "p4", "p5", "p6", "p7"}, {"l1"});
  EXPECT_EQ(StateLayer(State(big)).width(), 2);  // 7 + 2 bytes
}

TEST_F(StateLayerTest, PackedStatesAndStatesInternToTheSameIndex) {
  StateLayer layer(stacked());
  const int i = layer.intern(holdingP2());
  std::vector<uint64_t> key(layer.width(), 0);
  holdingP2().pack(reinterpret_cast<int8_t*>(key.data()));
  EXPECT_EQ(layer.internPacked(key.data()), i);
  EXPECT_TRUE(std::equal(key.begin(), key.end(), layer.words(i)));
}

// Past the first table's 64 slots the layer rehashes: every state keeps its
// index, and one asked for again is found, not added.
TEST_F(StateLayerTest, GrowingPastItsTableKeepsEveryIndex) {
  const Domain big({"p1", "p2", "p3", "p4", "p5", "p6"}, {"l1", "l2", "l3", "l4", "l5", "l6"});
  std::vector<State> states;
  for (int x = 0; x < 6; ++x)
    for (int j = 0; j < 6; ++j)
      for (int ee = 0; ee < 4; ++ee) {
        State s(big);
        s.setOn(x, big.landmark(j));
        s.setEE(ee == 0 ? big.l0() : big.landmark(ee));
        states.push_back(s);
      }
  ASSERT_EQ(states.size(), 144u);
  StateLayer layer(State{big});
  for (size_t i = 0; i < states.size(); ++i) ASSERT_EQ(layer.intern(states[i]), int(i));
  for (size_t i = 0; i < states.size(); ++i) {
    EXPECT_EQ(layer.intern(states[i]), int(i));
    EXPECT_EQ(layer.state(static_cast<int>(i)), states[i]);
  }
  EXPECT_EQ(layer.size(), 144);
}

TEST_F(StateLayerTest, ResetEmptiesTheLayer) {
  StateLayer layer(stacked());
  for (const State& s : flatStates(d)) layer.intern(s);
  ASSERT_GT(layer.size(), 1);
  layer.reset(stacked(), 4);
  EXPECT_EQ(layer.size(), 0);
  EXPECT_EQ(layer.intern(holdingP2()), 0);
}

// The effects on the packed view give the packed bytes of the State's.
TEST_F(StateLayerTest, EffectsOnThePackedViewMatchThoseOnTheState) {
  const State start = stacked("p2");
  for (const Action& a : {Action::grasp(p2), Action::goTo(l3)}) {
    State s = start;
    progressInPlace(d, s, a);
    std::vector<int8_t> bytes(start.packedSize());
    start.pack(bytes.data());
    PackedState packed{bytes.data(), start.numPayloads()};
    progressEffect(d, packed, a);
    State t = start;
    t.unpack(bytes.data());
    EXPECT_EQ(t, s) << toString(d, a);
  }
  State held = holdingP2();
  std::vector<int8_t> bytes(held.packedSize());
  held.pack(bytes.data());
  PackedState packed{bytes.data(), held.numPayloads()};
  exogenousEffect(d, packed, Exogenous::fall(p2));
  applyExogenous(d, held, Exogenous::fall(p2));
  State t = held;
  t.unpack(bytes.data());
  EXPECT_EQ(t, held);
  EXPECT_EQ(packed.support(p2), d.ground());
  EXPECT_EQ(packed.holding(), State::kNone);
  EXPECT_EQ(packed.ee(), d.lost());
}

// p1 is never grasped nor moved by the plan: once a percept says it is on
// l2, no state with it elsewhere can agree, at any depth. p3 is moved by
// steps 1 and 2, so it is settled only once the plan is done (depth 3).
TEST_F(StateLayerTest, OnlyPayloadsNoLaterStepMovesAreSettled) {
  const Plan plan = parsePlan(d, "goTo(p3); grasp(p3); moveTo(p3,l3)");
  const Percepts seen{Percept::isOn(p1, l2, kYes), Percept::isOn(p3, l3, kYes)};
  const PerceptMatcher matcher(d, seen);
  const SettledFilter filter(d, plan, matcher);
  const State s = stacked();  // p1 on l1, p3 on ground
  for (size_t depth = 0; depth <= plan.size(); ++depth)
    EXPECT_FALSE(filter.viable(s, depth)) << depth;
  State p1_ok = s;
  p1_ok.setOn(p1, l2);
  p1_ok.setOn(p2, p1);
  EXPECT_TRUE(filter.viable(p1_ok, 0));
  EXPECT_TRUE(filter.viable(p1_ok, 1));
  EXPECT_TRUE(filter.viable(p1_ok, 2));
  EXPECT_FALSE(filter.viable(p1_ok, 3));  // p3 still on ground after its moveTo
  const Percepts none{Percept::isOn(p3, l1, kNo)};
  const PerceptMatcher loose(d, none);
  EXPECT_TRUE(SettledFilter(d, plan, loose).viable(s, 3));
}

TEST_F(StateLayerTest, BranchesAreTheModelsOutcomesWithTheirSuccessors) {
  StateLayer from(stacked());
  from.intern(stacked("p2"));
  from.intern(stacked("l0"));
  const Action a = Action::grasp(p2);
  std::vector<std::pair<int, int>> seen;
  forEachBranch(d, m, from, a, [&](int node, int j, const Outcome& o, const State& next) {
    const State s = from.state(node);
    const std::vector<Outcome> outs = m.outcomes(d, s, a);
    ASSERT_LT(j, static_cast<int>(outs.size()));
    EXPECT_EQ(o.p, outs[j].p);
    State expected = s;
    applyOutcome(d, expected, a, o);
    EXPECT_EQ(next, expected);
    seen.emplace_back(node, j);
  });
  const size_t n0 = m.outcomes(d, from.state(0), a).size();
  const size_t n1 = m.outcomes(d, from.state(1), a).size();
  ASSERT_EQ(seen.size(), n0 + n1);
  for (size_t k = 0; k < seen.size(); ++k)
    EXPECT_EQ(seen[k],
              (k < n0 ? std::pair<int, int>(0, int(k)) : std::pair<int, int>(1, int(k - n0))));
}

// The expansion interns exactly the successors forEachBranch reaches, and
// the keep predicate drops the branches it refuses.
TEST_F(StateLayerTest, ExpandingALayerInternsTheDistinctSuccessors) {
  StateLayer from(stacked());
  from.intern(stacked("p2"));
  from.intern(stacked("p1"));
  const Action a = Action::grasp(p2);
  std::set<State> reached;
  int branches = 0;
  forEachBranch(d, m, from, a, [&](int, int, const Outcome&, const State& next) {
    reached.insert(next);
    ++branches;
  });
  StateLayer to;
  int kept = 0;
  expandLayer(d, m, from, a, &to, [&](int, int, const Outcome&, int node) {
    EXPECT_TRUE(reached.count(to.state(node)));
    ++kept;
  });
  EXPECT_EQ(kept, branches);
  EXPECT_EQ(to.size(), static_cast<int>(reached.size()));

  StateLayer successes;
  int ok = 0;
  expandLayer(
      d, m, from, a, &successes,
      [](const PackedState&, int, const Outcome& o) { return o.success; },
      [&](int, int, const Outcome& o, int) { ok += o.success; });
  EXPECT_EQ(successes.size(), 1);  // only from p2 can the grasp succeed
  EXPECT_EQ(successes.state(0).holding(), p2);
  EXPECT_EQ(ok, 1);
}

}  // namespace
}  // namespace pegaso
