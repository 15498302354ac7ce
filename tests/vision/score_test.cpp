#include "vision/score.h"

#include <gtest/gtest.h>

namespace pegaso::vision {
namespace {

TEST(Confusion, CountsPrecisionAndRecallPerPerceptType) {
  const Domain d({"p1", "p2"}, {"l1"});
  Towers t;
  t.towers = {{"l1", {"p1", "p2"}}};
  const State s = State::fromTowers(d, t);
  const Percepts truth = perceptsOf(d, s);
  Percepts seen = truth;
  // isOn(p1,l1) missed (unknown), isOn(p1,ground) claimed wrongly.
  for (Percept& p : seen) {
    if (p.kind == PerceptKind::kIsOn && p.x == 0 && p.y == d.landmark(0))
      p.value = PerceptValue::kUnknown;
    if (p.kind == PerceptKind::kIsOn && p.x == 0 && p.y == d.ground())
      p.value = PerceptValue::kTrue;
  }
  Confusion c;
  c.add(truth, seen);
  EXPECT_EQ(c.count(PerceptKind::kIsOn, 1, 1), 1);   // isOn(p2,p1)
  EXPECT_EQ(c.count(PerceptKind::kIsOn, 1, -1), 1);  // isOn(p1,l1)
  EXPECT_EQ(c.count(PerceptKind::kIsOn, 0, 1), 1);   // isOn(p1,ground)
  EXPECT_DOUBLE_EQ(c.precision(PerceptKind::kIsOn), 0.5);
  EXPECT_DOUBLE_EQ(c.recall(PerceptKind::kIsOn), 0.5);
  EXPECT_DOUBLE_EQ(c.precision(PerceptKind::kIsEEAt), 1.0);
  EXPECT_DOUBLE_EQ(c.recall(PerceptKind::kIsClear), 1.0);
  EXPECT_EQ(c.atoms(), static_cast<long>(truth.size()));
  EXPECT_NE(c.table().find("isHolding"), std::string::npos);
  Percepts fewer(truth.begin(), truth.end() - 1);
  EXPECT_THROW(c.add(truth, fewer), std::logic_error);
}

}  // namespace
}  // namespace pegaso::vision
