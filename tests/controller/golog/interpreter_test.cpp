// Conformance of Do(δ, s) with Golog's semantics: sequence, test, choice, pi
// over each sort, if, while, star, procedures with parameters and recursion,
// a blocks-world tower program, and the search bounds.
#include <gtest/gtest.h>

#include "tests/controller/golog/test_util.h"

namespace pegaso::golog {
namespace {

using namespace testing;

class GologDo : public ::testing::Test {
 protected:
  Domain d = world(2, 2);  // p1, p2, l1, l2 (and l0)
  // s0: p1 on l1, p2 on l2. s1: p1 on l1, p2 on the ground, l2 free. s2:
  // both on the ground, every place clear (goTo reaches only clear places).
  State s0 = towers(d, {{{"l1", {"p1"}}, {"l2", {"p2"}}}, {}, "", "l0"});
  State s1 = towers(d, {{{"l1", {"p1"}}}, {"p2"}, "", "l0"});
  State s2 = towers(d, {{}, {"p1", "p2"}, "", "l0"});

  std::vector<std::string> traces(const std::string& body, const State& s, Limits limits = {}) {
    return texts(d, run(d, "proc main() " + body + " end", s, limits));
  }
  // Do(main) from s2 with at most `depth` actions in a trace.
  Traces upTo(int depth, const std::string& body) {
    Limits limits;
    limits.max_depth = depth;
    return run(d, "proc main() " + body + " end", s2, limits);
  }
};

TEST_F(GologDo, SequenceRunsInOrderAndNeedsEveryStepPossible) {
  Traces t = run(d, "proc main() goTo(p1); grasp(p1); moveTo(p1, p2) end", s0);
  EXPECT_EQ(texts(d, t), plans(d, {"goTo(p1); grasp(p1); moveTo(p1, p2)"}));
  EXPECT_TRUE(t.traces[0].final.on(0, 1));
  EXPECT_EQ(t.traces[0].final.ee(), 0);
  EXPECT_FALSE(t.bounded.any());
  EXPECT_TRUE(traces("goTo(p1); grasp(p1); goTo(l0)", s0).empty());  // goTo needs an empty hand
  EXPECT_TRUE(traces("goTo(p1); grasp(p1); moveTo(p1, l2)", s0).empty());  // l2 is not clear
  EXPECT_EQ(traces("nil", s0), std::vector<std::string>{""});
}

TEST_F(GologDo, TestSeesTheStateOfItsPlace) {
  EXPECT_EQ(traces("?(on(p1, l1)); goTo(p1)", s0), plans(d, {"goTo(p1)"}));
  EXPECT_TRUE(traces("?(on(p1, l2)); goTo(p1)", s0).empty());
  EXPECT_EQ(traces("goTo(p1); ?(eeAt(p1)); goTo(p2)", s0), plans(d, {"goTo(p1); goTo(p2)"}));
  EXPECT_TRUE(traces("goTo(p1); ?(eeAt(l0)); goTo(p2)", s0).empty());
}

TEST_F(GologDo, ChoiceTakesEveryBranchInOrderAndMergesEqualTraces) {
  EXPECT_EQ(traces("(goTo(p1) | goTo(l1) | goTo(p1))", s2), plans(d, {"goTo(p1)", "goTo(l1)"}));
  EXPECT_EQ(traces("(goTo(p1); goTo(l1) | goTo(l2))", s2),
            plans(d, {"goTo(p1); goTo(l1)", "goTo(l2)"}));
  EXPECT_EQ(traces("(goTo(l1) | goTo(p1))", s0), plans(d, {"goTo(p1)"}));  // p1 is on l1
  EXPECT_EQ(traces("(goTo(p1); grasp(p2) | goTo(p2); grasp(p2))", s0),
            plans(d, {"goTo(p2); grasp(p2)"}));
}

TEST_F(GologDo, PiRangesOverEachSortInIdOrder) {
  EXPECT_EQ(traces("pi x in Payload: goTo(x)", s0), plans(d, {"goTo(p1)", "goTo(p2)"}));
  EXPECT_EQ(traces("pi x in Land: goTo(x)", s2), plans(d, {"goTo(l1)", "goTo(l2)"}));
  EXPECT_EQ(traces("pi x in Place: goTo(x)", s2),
            plans(d, {"goTo(p1)", "goTo(p2)", "goTo(l1)", "goTo(l2)", "goTo(l0)"}));
  // Landmarks under a tower cannot be reached.
  EXPECT_EQ(traces("pi x in Place: goTo(x)", s0), plans(d, {"goTo(p1)", "goTo(p2)", "goTo(l0)"}));
  EXPECT_EQ(traces("pi x in Land: ?(clear(x)); goTo(x)", s1), plans(d, {"goTo(l2)"}));
  EXPECT_EQ(
      traces("pi x in Payload, y in Land: ?(!on(x, y) & clear(y)); goTo(x); grasp(x); "
             "moveTo(x, y)",
             s1),
      plans(d, {"goTo(p1); grasp(p1); moveTo(p1, l2)", "goTo(p2); grasp(p2); moveTo(p2, l2)"}));
  EXPECT_EQ(traces("pi x in Payload: ?(exists y in Land: on(x, y)); goTo(x)", s1),
            plans(d, {"goTo(p1)"}));
  EXPECT_EQ(traces("pi x in Payload: goTo(l1)", s2), plans(d, {"goTo(l1)"}));
}

TEST_F(GologDo, IfTakesTheBranchItsConditionSays) {
  EXPECT_EQ(traces("if holding(p1) then goTo(l1) else goTo(l2) end", s2), plans(d, {"goTo(l2)"}));
  EXPECT_EQ(traces("if eeAt(l0) then goTo(p1) end; goTo(l1)", s2),
            plans(d, {"goTo(p1); goTo(l1)"}));
  EXPECT_EQ(traces("if eeAt(p2) then goTo(p1) end; goTo(l1)", s2), plans(d, {"goTo(l1)"}));
}

TEST_F(GologDo, WhileIteratesUntilItsConditionFails) {
  EXPECT_EQ(traces("while !eeAt(l1) do goTo(l1) end", s2), plans(d, {"goTo(l1)"}));
  Traces t = upTo(3, "while !eeAt(l2) do (goTo(l1) | goTo(l2)) end");
  EXPECT_EQ(texts(d, t),
            plans(d, {"goTo(l1); goTo(l1); goTo(l2)", "goTo(l1); goTo(l2)", "goTo(l2)"}));
  EXPECT_TRUE(t.bounded.depth);
  // A loop that never acts has no complete execution, and stops at once.
  Traces none = upTo(12, "while true do ?(true) end");
  EXPECT_TRUE(none.traces.empty());
  EXPECT_FALSE(none.bounded.any());
}

TEST_F(GologDo, StarTriesZeroIterationsFirst) {
  Traces t = upTo(3, "(goTo(l1))*; goTo(l2)");
  EXPECT_EQ(texts(d, t),
            plans(d, {"goTo(l2)", "goTo(l1); goTo(l2)", "goTo(l1); goTo(l1); goTo(l2)"}));
  EXPECT_TRUE(t.bounded.depth);
  Traces idle = upTo(12, "(?(true))*; goTo(l1)");
  EXPECT_EQ(texts(d, idle), plans(d, {"goTo(l1)"}));
  EXPECT_FALSE(idle.bounded.any());
}

TEST_F(GologDo, ProceduresTakeParameters) {
  const std::string move = "proc move(x, y) goTo(x); grasp(x); moveTo(x, y) end\n";
  EXPECT_EQ(texts(d, run(d, move + "proc main() move(p1, p2) end", s0)),
            plans(d, {"goTo(p1); grasp(p1); moveTo(p1, p2)"}));
  EXPECT_EQ(texts(d, run(d, move + "proc main() pi z in Payload: ?(z != p1); move(z, p1) end", s0)),
            plans(d, {"goTo(p2); grasp(p2); moveTo(p2, p1)"}));
}

TEST_F(GologDo, RecursiveProcedures) {
  // Up a tower from its landmark to its top, the one place of it goTo reaches.
  State tall = towers(d, {{{"l1", {"p1", "p2"}}}, {}, "", "l0"});
  const std::string up =
      "proc goTop(x) (?(clear(x)); goTo(x) | pi y in Payload: ?(on(y, x)); goTop(y)) end\n";
  EXPECT_EQ(texts(d, run(d, up + "proc main() goTop(l1) end", tall)), plans(d, {"goTo(p2)"}));
  EXPECT_EQ(texts(d, run(d, up + "proc main() goTop(l2) end", tall)), plans(d, {"goTo(l2)"}));
  // Not tail recursive: a^n b^n needs the stack of continuations.
  Traces t = upTo(4, "(nil | goTo(l1); main(); goTo(l2))");
  EXPECT_EQ(texts(d, t),
            plans(d, {"", "goTo(l1); goTo(l2)", "goTo(l1); goTo(l1); goTo(l2); goTo(l2)"}));
  EXPECT_TRUE(t.bounded.depth);
}

// The classic: build one tower on l3 out of every block, moving only clear
// blocks onto the top of the tower. From l1: [p1, p3], l2: [p2] there are
// exactly three ways.
class BlocksWorld : public ::testing::Test {
 protected:
  Domain d = world(3, 3);
  State s = towers(d, {{{"l1", {"p1", "p3"}}, {"l2", {"p2"}}}, {}, "", "l0"});
  const std::string stack = "proc stack(x, y) goTo(x); grasp(x); moveTo(x, y) end\n";
  const std::string pick =
      "pi x in Payload, y in Place: "
      "?(clear(x) & !bottom(x, l3) & clear(y) & (y = l3 | bottom(y, l3))); stack(x, y)";
  const std::vector<std::string> expected = {
      "goTo(p2); grasp(p2); moveTo(p2, l3); goTo(p3); grasp(p3); moveTo(p3, p2); "
      "goTo(p1); grasp(p1); moveTo(p1, p3)",
      "goTo(p3); grasp(p3); moveTo(p3, l3); goTo(p1); grasp(p1); moveTo(p1, p3); "
      "goTo(p2); grasp(p2); moveTo(p2, p1)",
      "goTo(p3); grasp(p3); moveTo(p3, l3); goTo(p2); grasp(p2); moveTo(p2, p3); "
      "goTo(p1); grasp(p1); moveTo(p1, p2)",
  };
  const std::string loop =
      "proc main() while exists x in Payload: !bottom(x, l3) do " + pick + " end end";

  Traces towerBy(const std::string& main, int depth, int64_t steps = 10'000'000) {
    Limits limits;
    limits.max_depth = depth;
    limits.max_steps = steps;
    return run(d, stack + main, s, limits);
  }
};

TEST_F(BlocksWorld, WhileLoopFindsExactlyTheThreeTowers) {
  Traces t = towerBy(loop, 9);
  EXPECT_EQ(texts(d, t), plans(d, expected));
  EXPECT_FALSE(t.bounded.any());
  for (const auto& tr : t.traces) EXPECT_EQ(tr.final.bottom(d, 0), id(d, "l3"));
}

TEST_F(BlocksWorld, RecursionFindsTheSameTowers) {
  Traces t =
      towerBy("proc main() (?(forall x in Payload: bottom(x, l3)) | " + pick + "; main()) end", 9);
  EXPECT_EQ(texts(d, t), plans(d, expected));
  EXPECT_FALSE(t.bounded.any());
}

TEST_F(BlocksWorld, TooShallowASearchSaysSo) {
  Traces t = towerBy(loop, 6);
  EXPECT_TRUE(t.traces.empty());
  EXPECT_TRUE(t.bounded.depth);
  Traces cut = towerBy(loop, 9, 50);
  EXPECT_TRUE(cut.bounded.steps);
  EXPECT_EQ(cut.bounded.describe(), "max_steps");
}

TEST_F(GologDo, MaxTracesIsReportedOnlyWhenThereAreMore) {
  Limits two;
  two.max_traces = 2;
  Traces t = run(d, "proc main() pi x in Place: goTo(x) end", s2, two);
  EXPECT_EQ(t.traces.size(), 2u);
  EXPECT_TRUE(t.bounded.traces);
  Limits five;
  five.max_traces = 5;
  Traces all = run(d, "proc main() pi x in Place: goTo(x) end", s2, five);
  EXPECT_EQ(all.traces.size(), 5u);
  EXPECT_FALSE(all.bounded.any());
}

TEST_F(GologDo, RecursionWithoutActionsHitsTheCallBound) {
  Traces t = run(d, "proc spin() (?(true); spin() | nil) end proc main() spin(); goTo(l1) end", s2);
  EXPECT_EQ(texts(d, t), plans(d, {"goTo(l1)"}));
  EXPECT_TRUE(t.bounded.calls);
  EXPECT_EQ(t.bounded.describe(), "max_calls");
}

TEST_F(GologDo, TheDeepestSearchRunsAndADeeperOneIsBadInput) {
  Traces t = upTo(kMaxSearchDepth, "while true do goTo(l1) end");
  EXPECT_TRUE(t.traces.empty());  // the loop never ends
  EXPECT_TRUE(t.bounded.depth);
  Traces last = upTo(kMaxSearchDepth, "while !eeAt(l2) do (goTo(l2) | goTo(l1)) end");
  EXPECT_EQ(last.traces.size(), static_cast<size_t>(kMaxSearchDepth));
  EXPECT_EQ(last.traces.back().actions.size(), static_cast<size_t>(kMaxSearchDepth));
  EXPECT_THROW(upTo(kMaxSearchDepth + 1, "nil"), InputError);
}

TEST_F(GologDo, FindPathFiltersActionsInTheirState) {
  FindPath no_l1 = [&](const State&, const Action& a) { return a.x != id(d, "l1"); };
  EXPECT_EQ(texts(d, run(d, "proc main() pi x in Place: goTo(x) end", s2, {}, {}, no_l1)),
            plans(d, {"goTo(p1)", "goTo(p2)", "goTo(l2)", "goTo(l0)"}));
  FindPath not_from_p1 = [&](const State& s, const Action&) { return s.ee() != id(d, "p1"); };
  EXPECT_EQ(
      texts(d, run(d, "proc main() (goTo(p1); goTo(l1) | goTo(l2)) end", s2, {}, {}, not_from_p1)),
      plans(d, {"goTo(l2)"}));
}

TEST_F(GologDo, GoalAndGoalOnComeFromTheScenarioGoal) {
  const std::string lib =
      "proc main() ?(!goal()); pi x in Payload, l in Land: ?(goalOn(x, l)); goTo(x); grasp(x); "
      "moveTo(x, l); ?(goal()) end";
  Goal towers_goal = Goal::fromTowers(d, {{"l2", {"p1"}}});
  EXPECT_EQ(texts(d, run(d, lib, s1, {}, towers_goal)),
            plans(d, {"goTo(p1); grasp(p1); moveTo(p1, l2)"}));
  Goal formula_goal = Goal::fromSentence(d, parseFormula("on(p1, l2) & !holding(p2)", d));
  EXPECT_EQ(texts(d, run(d, lib, s1, {}, formula_goal)),
            plans(d, {"goTo(p1); grasp(p1); moveTo(p1, l2)"}));
  EXPECT_TRUE(run(d, lib, s0, {}, towers_goal).traces.empty());  // l2 is taken
}

TEST_F(GologDo, WrongArgumentsAreALogicError) {
  Library lib = parseLibrary("proc move(x, y) goTo(x) end", d, "t");
  EXPECT_THROW(doProc(lib, {}, 0, {0}, s0, {}), std::invalid_argument);
  EXPECT_THROW(doProc(lib, {}, "absent", s0, {}), std::invalid_argument);
}

}  // namespace
}  // namespace pegaso::golog
