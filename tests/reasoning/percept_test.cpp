// The percept vocabulary: text form, agreement with a state, the percepts
// a known state implies, and the state percepts describe.
#include "reasoning/percept.h"

#include <gtest/gtest.h>

#include "reasoning/error.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::kNo;
using fixtures::kUnknown;
using fixtures::kYes;
using fixtures::state;

class PerceptTest : public fixtures::ThreeByThree {
 protected:
  State s = stacked("l2");
};

TEST_F(PerceptTest, AtomsPrintAndParse) {
  for (const char* atom : {"isOn(p2,p1)", "isOn(p3,ground)", "isHolding(p1)", "isEEAt(lost)",
                           "isEEAt(l0)", "isClear(l3)", "isClear(ground)"}) {
    Percept p = parsePercept(d, atom, kYes, 0.9);
    EXPECT_EQ(toString(d, p), atom);
    EXPECT_EQ(p.value, kYes);
    EXPECT_DOUBLE_EQ(p.confidence, 0.9);
  }
  EXPECT_EQ(parsePercept(d, " isOn( p2 , p1 ) ", kNo), Percept::isOn(p2, p1, kNo));
  for (const char* bad : {"isOn(p2)", "isOn(l1,p1)", "isOn(p1,l0)", "isHolding(l1)",
                          "isEEAt(ground)", "isClear(l0)", "sees(p1)", "isOn(p1,p9)"})
    EXPECT_THROW(parsePercept(d, bad, kYes), InputError) << bad;
}

TEST_F(PerceptTest, KnownPerceptsMustAgreeUnknownOnesAreIgnored) {
  EXPECT_TRUE(consistent(d, s,
                         {Percept::isOn(p2, p1, kYes), Percept::isClear(p2, kYes),
                          Percept::isClear(l1, kNo), Percept::isEEAt(l2, kYes),
                          Percept::isHolding(p3, kNo), Percept::isOn(p3, d.ground(), kYes)}));
  EXPECT_FALSE(consistent(d, s, {Percept::isOn(p2, l2, kYes)}));
  EXPECT_FALSE(consistent(d, s, {Percept::isClear(p1, kYes)}));
  EXPECT_FALSE(consistent(d, s, {Percept::isEEAt(d.l0(), kYes)}));
  EXPECT_TRUE(consistent(d, s, {Percept::isOn(p2, l2, kUnknown), Percept::isEEAt(p1, kUnknown)}));
  EXPECT_TRUE(consistent(d, s, {}));
  // Ground is always clear.
  EXPECT_TRUE(consistent(d, s, {Percept::isClear(d.ground(), kYes)}));
  EXPECT_FALSE(consistent(d, s, {Percept::isClear(d.ground(), kNo)}));
  Percepts ps = {Percept::isOn(p2, p1, kYes), Percept::isOn(p1, l2, kYes)};
  EXPECT_EQ(mistaken(d, s, ps), (Percepts{Percept::isOn(p1, l2, kYes)}));
}

TEST_F(PerceptTest, TheMatcherAgreesWithThePlainCheck) {
  const std::vector<Percepts> cases = {
      {Percept::isClear(d.ground(), kNo)},
      {Percept::isClear(l2, kNo)},
      {Percept::isClear(p2, kYes), Percept::isHolding(p1, kNo), Percept::isEEAt(l2, kYes)},
      {Percept::isOn(p1, l1, kNo)},
      perceptsOf(d, s)};
  State other = state(d, {{{"l2", {"p2"}}}, {"p3", "p1"}, "", "lost"});
  for (auto& ps : cases)
    for (const State& x : {s, other})
      EXPECT_EQ(PerceptMatcher(d, ps).matches(x), consistent(d, x, ps));
}

TEST_F(PerceptTest, AKnownStateImpliesEveryPercept) {
  Percepts ps = perceptsOf(d, s);
  // isOn: 3 payloads x (5 others + ground); isHolding: 3; isEEAt: 6, l0 and lost;
  // isClear: 6.
  EXPECT_EQ(ps.size(), 3u * 6 + 3 + 8 + 6);
  EXPECT_TRUE(consistent(d, s, ps));
  for (auto& p : ps) EXPECT_TRUE(p.known());
  State moved = s;
  moved.setEE(d.lost());
  EXPECT_FALSE(consistent(d, moved, ps));
  EXPECT_EQ(stateFromPercepts(d, ps), s);
}

TEST_F(PerceptTest, TheStateThePerceptsDescribe) {
  Percepts ps = {Percept::isOn(p1, l1, kYes), Percept::isOn(p2, p1, kYes),
                 Percept::isOn(p3, d.ground(), kYes), Percept::isEEAt(l2, kYes)};
  EXPECT_EQ(stateFromPercepts(d, ps), s);
  ps.pop_back();  // the end effector unknown
  EXPECT_FALSE(stateFromPercepts(d, ps).has_value());
  ps.push_back(Percept::isEEAt(l2, kYes));
  ps.push_back(Percept::isClear(p1, kYes));  // contradicts isOn(p2, p1)
  EXPECT_FALSE(stateFromPercepts(d, ps).has_value());
  // A cycle is no state.
  EXPECT_FALSE(stateFromPercepts(d, {Percept::isOn(p1, p2, kYes), Percept::isOn(p2, p1, kYes),
                                     Percept::isOn(p3, l1, kYes), Percept::isEEAt(l2, kYes)})
                   .has_value());
}

}  // namespace
}  // namespace pegaso
