// Nothing rests on a round payload (docs/theory.md, "Control actions"):
// moveTo(x, y) needs y a landmark or a payload with a flat top, a static
// fact of y's shape the Domain carries, so Poss, the event tree, EP,
// diagnosis and the injector all refuse a payload put on a sphere or an
// ellipsoid.
//
// World: p1 box, p2 sphere, p3 ellipsoid, p4 cylinder; l1 .. l4. Each of
// p2, p3, p4 stands alone on l2, l3, l4; p1 is held above l1.
#include <gtest/gtest.h>

#include "reasoning/diagnosis.h"
#include "reasoning/expected_probability.h"
#include "reasoning/injector.h"
#include "tests/reasoning/fixtures.h"

namespace pegaso {
namespace {

using fixtures::id;
using fixtures::state;

Scenario shapes() {
  Scenario s;
  const Shape kinds[] = {Shape::kBox, Shape::kSphere, Shape::kEllipsoid, Shape::kCylinder};
  for (int i = 0; i < 4; ++i) {
    PayloadSpec p;
    p.name = "p" + std::to_string(i + 1);
    p.shape = kinds[i];
    s.payloads.push_back(p);
    s.landmarks.push_back({"l" + std::to_string(i + 1), {0.4, 0.1 * i}, {0.04, 0.04}});
  }
  return s;
}

class FlatTop : public ::testing::Test {
 protected:
  Domain d = Domain::fromScenario(shapes());
  FailureModel m = fixtures::defaults(d);
  PlaceId p1 = id(d, "p1"), p2 = id(d, "p2"), p3 = id(d, "p3"), p4 = id(d, "p4");
  PlaceId l1 = id(d, "l1");
  State held = state(d, {{{"l2", {"p2"}}, {"l3", {"p3"}}, {"l4", {"p4"}}}, {}, "p1", "p1"});
};

TEST_F(FlatTop, IsAFactOfTheShape) {
  EXPECT_TRUE(hasFlatTop(Shape::kBox));
  EXPECT_TRUE(hasFlatTop(Shape::kCylinder));
  EXPECT_FALSE(hasFlatTop(Shape::kSphere));
  EXPECT_FALSE(hasFlatTop(Shape::kEllipsoid));
  EXPECT_TRUE(d.flatTop(p1));
  EXPECT_FALSE(d.flatTop(p2));
  EXPECT_FALSE(d.flatTop(p3));
  EXPECT_TRUE(d.flatTop(p4));
  EXPECT_TRUE(d.flatTop(l1));
  EXPECT_FALSE(d.flatTop(d.ground()));
  // A domain of names alone has every payload flat-topped, as before.
  const Domain names({"p1"}, {"l1"});
  EXPECT_TRUE(names.flatTop(0));
}

TEST_F(FlatTop, MoveToARoundPayloadIsNotPossible) {
  EXPECT_TRUE(poss(d, held, Action::moveTo(p1, l1)));
  EXPECT_TRUE(poss(d, held, Action::moveTo(p1, p4)));   // a cylinder's flat top
  EXPECT_FALSE(poss(d, held, Action::moveTo(p1, p2)));  // a sphere
  EXPECT_FALSE(poss(d, held, Action::moveTo(p1, p3)));  // an ellipsoid
  // The failure is forced: one branch, no exogenous action.
  const auto os = m.outcomes(d, held, Action::moveTo(p1, p2));
  ASSERT_EQ(os.size(), 1u);
  EXPECT_TRUE(os[0].forced);
  EXPECT_EQ(m.successProbability(d, held, Action::moveTo(p1, p3)), 0.0);
  // The ideal outcome leaves p1 held.
  EXPECT_EQ(idealOutcome(d, held, {Action::moveTo(p1, p2)}), held);
}

TEST_F(FlatTop, ExpectedProbabilityAndDiagnosisSeeIt) {
  const Belief b = Belief::known(held);
  auto onTop = [&](PlaceId y) { return [this, y](const State& s) { return s.support(p1) == y; }; };
  EXPECT_EQ(evaluatePlan(d, m, b, {Action::moveTo(p1, p2)}, onTop(p2)).ep, 0.0);
  EXPECT_EQ(evaluatePlan(d, m, b, {Action::moveTo(p1, p3)}, onTop(p3)).ep, 0.0);
  EXPECT_NEAR(evaluatePlan(d, m, b, {Action::moveTo(p1, p4)}, onTop(p4)).ep, 0.9, 1e-15);
  // p1 seen on the sphere after moveTo(p1, p2): no history explains it.
  State on_sphere =
      state(d, {{{"l2", {"p2", "p1"}}, {"l3", {"p3"}}, {"l4", {"p4"}}}, {}, "", "p1"});
  EXPECT_FALSE(diagnose(d, m, b, {Action::moveTo(p1, p2)}, perceptsOf(d, on_sphere)).consistent);
}

TEST_F(FlatTop, TheInjectorNeverPutsAPayloadOnARoundOne) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    FailureInjector injector(d, m, seed);
    const Outcome o = injector.sample(held, Action::moveTo(p1, p2));
    EXPECT_FALSE(o.success);
    EXPECT_TRUE(o.forced);
  }
}

}  // namespace
}  // namespace pegaso
