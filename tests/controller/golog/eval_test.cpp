// Formulas against hand-built states: fluents, quantifiers, equality,
// defined predicates (recursive ones too), goal formulas and goals.
#include "controller/golog/eval.h"

#include <gtest/gtest.h>

#include "controller/golog/goal.h"
#include "tests/controller/golog/test_util.h"

namespace pegaso::golog {
namespace {

using namespace testing;

class GologEval : public ::testing::Test {
 protected:
  Domain d = Domain({"p1", "p2", "p3", "p4"}, {"l1", "l2", "l3"},
                    {{1, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 1}});
  // p1 on l1, p2 on p1, p4 on the ground, p3 held, the arm at p3.
  State s = towers(d, {{{"l1", {"p1", "p2"}}}, {"p4"}, "p3", "p3"});

  bool holds(const std::string& f) { return parseFormula(f, d).holds(s); }
};

TEST_F(GologEval, Fluents) {
  EXPECT_TRUE(holds("on(p2, p1) & on(p1, l1) & !on(p1, p2) & !on(l1, p1)"));
  EXPECT_TRUE(holds("holding(p3) & !holding(p1) & eeAt(p3) & !eeAt(l0)"));
  EXPECT_TRUE(holds("clear(p2) & !clear(p1) & !clear(l1) & clear(l2) & clear(p3)"));
  EXPECT_TRUE(holds("clear(ground) & clear(l0)"));
  EXPECT_TRUE(holds("bottom(p2, l1) & bottom(p1, l1) & bottom(p4, ground) & !bottom(p3, l1)"));
  EXPECT_TRUE(holds("onPallet(p2) & !onPallet(p4) & !onPallet(p3) & !onPallet(l1)"));
  EXPECT_TRUE(holds("sameColor(p1, p3) & !sameColor(p1, p2) & !sameColor(l1, l1)"));
  EXPECT_TRUE(holds("badPosition(p4) & !badPosition(p1) & !badPosition(p3)"));
  EXPECT_TRUE(holds("payload(p1) & !payload(l1) & land(l3) & !land(l0) & !land(p1)"));
  EXPECT_TRUE(holds("on(p4, ground)"));
}

TEST_F(GologEval, ConnectivesAndEquality) {
  EXPECT_TRUE(holds("true & !false"));
  EXPECT_TRUE(holds("false | true"));
  EXPECT_TRUE(holds("false -> false"));
  EXPECT_FALSE(holds("true -> false"));
  EXPECT_TRUE(holds("p1 = p1 & p1 != p2 & l0 != l1"));
}

TEST_F(GologEval, QuantifiersRangeOverTheirSorts) {
  EXPECT_TRUE(holds("exists x in Payload: holding(x)"));
  EXPECT_FALSE(holds("exists x in Land: holding(x)"));
  EXPECT_TRUE(holds("forall l in Land: l != l0"));
  EXPECT_TRUE(holds("exists y in Place: y = l0"));       // Place holds l0 ...
  EXPECT_FALSE(holds("exists y in Place: y = ground"));  // ... but neither ground nor lost
  EXPECT_TRUE(holds("forall x in Payload: onPallet(x) | badPosition(x) | holding(x)"));
  EXPECT_FALSE(holds("forall x in Payload: onPallet(x)"));
  EXPECT_TRUE(holds("exists x in Payload, y in Payload: on(x, y) & sameColor(x, p4)"));
  // p4 lies on ground, which is no Place.
  EXPECT_FALSE(holds("forall x in Payload: exists y in Place: on(x, y) | holding(x)"));
  EXPECT_TRUE(holds("forall x in Payload: (exists y in Place: on(x, y)) | holding(x) | x = p4"));
}

TEST_F(GologEval, OnAtomsOfTheTopLevelConjunction) {
  Sentence f = parseFormula("on(p1, l3) & (on(p2, p1) & clear(p2)) & (on(p3, l1) | on(p3, l2))", d);
  auto atoms = f.onAtoms();
  ASSERT_EQ(atoms.size(), 2u);
  EXPECT_EQ(atoms[0], std::make_pair(id(d, "p1"), id(d, "l3")));
  EXPECT_EQ(atoms[1], std::make_pair(id(d, "p2"), id(d, "p1")));
}

TEST_F(GologEval, GoalFromTowersOrFormula) {
  Goal g = Goal::fromTowers(d, {{"l1", {"p1", "p2"}}});
  EXPECT_TRUE(g.holds(s));
  EXPECT_TRUE(g.goalOn(id(d, "p2"), id(d, "p1")));
  EXPECT_FALSE(g.goalOn(id(d, "p1"), id(d, "p2")));
  EXPECT_EQ(g.text(d), "on(p1, l1) & on(p2, p1)");
  Goal f = Goal::fromSentence(d, parseFormula("on(p2, p1) & !holding(p3)", d));
  EXPECT_FALSE(f.holds(s));
  EXPECT_TRUE(f.goalOn(id(d, "p2"), id(d, "p1")));
  EXPECT_EQ(f.onAtoms().size(), 1u);
  EXPECT_TRUE(Goal().holds(s));
  EXPECT_THROW(Goal::fromTowers(d, {{"l9", {"p1"}}}), InputError);
  Scenario sc;
  sc.file = "x.yaml";
  sc.goal_formula = "on(p1, l7)";
  try {
    Goal::fromScenario(d, sc);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "x.yaml: goal.formula: column 8: unknown variable or object 'l7'");
  }
}

TEST_F(GologEval, RecursivePredicatesWalkTowers) {
  Library lib = parseLibrary(
      "pred above(x, y) := on(x, y) | (exists z in Payload: on(x, z) & above(z, y)).\n"
      "pred under(x, y) := on(y, x) | (exists z in Payload: on(z, x) & under(z, y)).",
      d, "t");
  State tall = towers(d, {{{"l1", {"p1", "p2", "p3", "p4"}}}, {}, "", "l0"});
  Evaluator ev(d, &lib, nullptr);
  ev.setState(tall);
  auto call = [&](const char* pred, const char* x, const char* y) {
    PlaceId args[] = {id(d, x), id(d, y)};
    return ev.callPred(lib.findPred(pred), args);
  };
  EXPECT_TRUE(call("above", "p4", "l1"));
  EXPECT_TRUE(call("above", "p4", "p2"));
  EXPECT_FALSE(call("above", "p2", "p4"));
  EXPECT_TRUE(call("under", "l1", "p4"));
  EXPECT_FALSE(call("under", "p3", "p1"));
  EXPECT_EQ(ev.cycles(), 0);
}

TEST_F(GologEval, ACycleThroughPredicatesIsFalseAndTerminates) {
  // Guarded, yet p walks down and q walks up: p(p2) -> q(p1) -> p(p2).
  Library lib = parseLibrary(
      "pred p(x) := exists y in Payload: on(x, y) & q(y).\n"
      "pred q(x) := false | (exists y in Payload: on(y, x) & p(y)).",
      d, "t");
  State two = towers(d, {{{"l1", {"p1", "p2"}}}, {"p3", "p4"}, "", "l0"});
  Evaluator ev(d, &lib, nullptr);
  ev.setState(two);
  PlaceId p2[] = {id(d, "p2")};
  EXPECT_FALSE(ev.callPred(lib.findPred("p"), p2));
  EXPECT_GT(ev.cycles(), 0);
}

TEST_F(GologEval, ShippedGoodTower) {
  Domain w = world(4, 5);
  Library lib =
      loadLibrary(std::string(PEGASO_SOURCE_DIR) + "/scenarios/tasks/express_pallet.golog", w);
  Goal g = Goal::fromTowers(w, {{"l3", {"p1", "p3"}}, {"l4", {"p2"}}});
  auto good = [&](const State& st) {
    Evaluator ev(w, &lib, &g);
    ev.setState(st);
    std::string out;
    for (PlaceId x = 0; x < w.numPayloads(); ++x)
      if (ev.callPred(lib.findPred("goodTower"), &x)) out += w.name(x);
    return out;
  };
  EXPECT_EQ(good(towers(w, {{{"l3", {"p1", "p3"}}, {"l4", {"p2"}}}, {"p4"}, "", "l0"})), "p1p2p3");
  EXPECT_EQ(good(towers(w, {{{"l1", {"p1", "p3"}}, {"l4", {"p2"}}}, {"p4"}, "", "l0"})), "p2");
  EXPECT_EQ(good(towers(w, {{{"l3", {"p2", "p3"}}, {"l4", {"p1"}}}, {"p4"}, "", "l0"})), "");
  EXPECT_EQ(good(towers(w, {{{"l3", {"p1"}}, {"l5", {"p2"}}}, {"p4"}, "p3", "l0"})), "p1");
}

}  // namespace
}  // namespace pegaso::golog
