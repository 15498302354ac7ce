// Hostile texts: nesting far beyond any library, chains tens of thousands
// long, quantifiers no evaluation can finish. Each is rejected with an
// InputError at its position, or runs within its bounds; none crashes.
#include <gtest/gtest.h>

#include "controller/golog/eval.h"
#include "controller/golog/goal.h"
#include "tests/controller/golog/test_util.h"

namespace pegaso::golog {
namespace {

using namespace testing;

std::string repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * n);
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// `piece` n times, joined by `sep`.
std::string joined(const std::string& piece, const std::string& sep, int n) {
  return repeat(piece + sep, n - 1) + piece;
}

const std::string kMain = "proc main() ";  // 12 columns

// Every payload of a world on the ground, the arm at l0.
State grounded(const Domain& d) {
  Towers t;
  for (PlaceId x = 0; x < d.numPayloads(); ++x) t.ground.push_back(d.name(x));
  return State::fromTowers(d, t);
}
const std::string kDeeper = "nesting deeper than " + std::to_string(kMaxNesting);

// A library rejected at line 1, `column`, for nesting too deep.
void expectTooDeep(const std::string& text, int column) {
  try {
    parseLibrary(text, world(2, 2), "deep.golog");
    FAIL() << "accepted a text of " << text.size() << " characters";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "deep.golog");
    EXPECT_EQ(e.line(), 1) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_EQ(e.message(), kDeeper) << e.what();
  }
}

// A lone formula rejected at `column` for nesting too deep.
void expectFormulaTooDeep(const std::string& text, int column) {
  try {
    parseFormula(text, world(2, 2));
    FAIL() << "accepted a formula of " << text.size() << " characters";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "column " + std::to_string(column) + ": " + kDeeper);
  }
}

TEST(GologHostile, TheDeepestNestingParses) {
  // Program level 1 is the body; each "(" opens one more.
  int n = kMaxNesting - 1;
  Library lib = parseLibrary(kMain + repeat("(", n) + "nil" + repeat(")*", n) + " end", world(2, 2),
                             "deep.golog");
  EXPECT_EQ(lib.procs()[0].body->kind, Program::Kind::kStar);
  EXPECT_TRUE(parseFormula(repeat("(", kMaxNesting - 1) + "true" + repeat(")", kMaxNesting - 1),
                           world(2, 2))
                  .holds(grounded(world(2, 2))));
}

TEST(GologHostile, DeepIterationsAreRejectedAtTheOneTooMany) {
  // The body is level 1 and starts at the first "(": level k starts at the
  // k-th "(", and level 257 is one too many.
  expectTooDeep(kMain + repeat("(", 2000) + "nil" + repeat(")*", 2000) + " end",
                12 + kMaxNesting + 1);
}

TEST(GologHostile, DeepParenthesesInATestAreRejected) {
  // "proc main() ?(" is 14 columns; the body is level 1, the test's formula
  // level 2 at the first "(", so the 256th "(" opens level 257.
  expectTooDeep(kMain + "?(" + repeat("(", 11000) + "true" + repeat(")", 11000) + ") end",
                14 + kMaxNesting);
}

TEST(GologHostile, DeepParenthesesInAFormulaAreRejected) {
  expectFormulaTooDeep(repeat("(", 11000) + "true" + repeat(")", 11000), kMaxNesting + 1);
  // In a file, from where the formula starts (a scenario's goal.formula).
  try {
    parseFormula(repeat("(", 11000) + "true" + repeat(")", 11000), world(2, 2), "s.yaml",
                 Pos{7, 10});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:7:" + std::to_string(10 + kMaxNesting) + ": " + kDeeper);
  }
}

TEST(GologHostile, DeepIfsAreRejected) {
  // "if true then " is 13 columns; the k-th if is level k, its condition
  // level k + 1, so the condition of if 256 is one level too many.
  int if256 = 13 + 13 * (kMaxNesting - 1);
  expectTooDeep(kMain + repeat("if true then ", 30000) + "nil" + repeat(" end", 30000) + " end",
                if256 + 3);
}

TEST(GologHostile, DeepChoicesAreRejected) {
  // "(nil | " is 7 columns; the k-th "(" is level k, its first alternative
  // level k + 1: the nil after the 256th "(" is one level too many.
  int paren256 = 13 + 7 * (kMaxNesting - 1);
  expectTooDeep(kMain + repeat("(nil | ", 19000) + "nil" + repeat(")", 19000) + " end",
                paren256 + 1);
}

TEST(GologHostile, DeepQuantifiersAreRejected) {
  // Each quantifier is a level for its variable and one for its body: the
  // 129th starts level 257.
  expectFormulaTooDeep(repeat("exists x in Place: ", 18000) + "true", 1 + 19 * 128);
  // pi likewise, in a program: the 128th pi's body starts level 257.
  expectTooDeep(kMain + repeat("pi x in Place: ", 18000) + "nil end", 13 + 15 * 128);
}

TEST(GologHostile, DeepNegationsAndImplicationsAreRejected) {
  // Each "!" opens a level, the first inside the formula's own level 1.
  expectFormulaTooDeep(repeat("!", 44000) + "true", kMaxNesting);
  // "true -> " is 8 columns; the right side of the k-th "->" is level k + 1.
  expectFormulaTooDeep(joined("true", " -> ", 45000), 1 + 8 * kMaxNesting);
}

TEST(GologHostile, LongChainsAreFlat) {
  Domain d = world(2, 2);
  State s = grounded(d);
  EXPECT_TRUE(parseFormula(joined("eeAt(l1)", " | ", 45000) + " | eeAt(l0)", d).holds(s));
  EXPECT_FALSE(parseFormula(joined("eeAt(l0)", " & ", 44000) + " & eeAt(l1)", d).holds(s));
  Sentence chain = parseFormula(joined("on(p1, l1)", " & ", 44000), d);
  EXPECT_EQ(chain.onAtoms().size(), 44000u);
  EXPECT_EQ(toString(chain.formula()).size(),
            44000 * std::string("on(p1, l1)").size() + 43999 * std::string("( & )").size());
  // In a library: the checks, the search and the printing all see one chain.
  Library lib = parseLibrary(kMain + "?(" + joined("eeAt(l1)", " | ", 45000) + " | eeAt(l0)); " +
                                 joined("nil", "; ", 80000) + "; goTo(l1) end",
                             d, "long.golog");
  EXPECT_EQ(lib.procs()[0].body->kids.size(), 80002u);
  EXPECT_EQ(toString(*lib.procs()[0].body).substr(0, 3), "(?(");
}

TEST(GologHostile, LongSequencesRunUpToTheNestingBound) {
  Domain d = world(2, 2);
  State s = grounded(d);
  // Shorter than the bound: it runs to its one trace.
  Traces fits = run(d, kMain + joined("nil", "; ", kMaxRunNesting / 2) + "; goTo(l1) end", s);
  EXPECT_EQ(texts(d, fits), plans(d, {"goTo(l1)"}));
  EXPECT_FALSE(fits.bounded.any());
  for (int n : {42000, 80000}) {
    Traces cut = run(d, kMain + joined("nil", "; ", n) + "; goTo(l1) end", s);
    EXPECT_TRUE(cut.traces.empty()) << n;
    EXPECT_TRUE(cut.bounded.nesting) << n;
    EXPECT_EQ(cut.bounded.describe(), "max_nesting") << n;
  }
}

// Ten nested `forall` over the nine places of world(4, 4): 9^10 bindings.
std::string tenForalls() {
  std::string f;
  for (int i = 0; i < 10; ++i) f += "forall x" + std::to_string(i) + " in Place: ";
  return f + "x0 = x0";
}

TEST(GologHostile, EvaluationBeyondTheBudgetIsBadInput) {
  Domain d = world(4, 4);
  State s = grounded(d);
  const std::string budget = "evaluation budget exceeded";
  try {
    parseFormula(tenForalls(), d).holds(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("column 1: " + budget, 0), 0u) << e.what();
  }
  // A test of a procedure names its file, line and column.
  try {
    run(d, "proc main()\n  ?(" + tenForalls() + "); goTo(l1) end", s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.golog");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 5);
    EXPECT_EQ(e.message().rfind(budget, 0), 0u) << e.what();
  }
  // A scenario's goal names the scenario.
  Scenario sc;
  sc.file = "x.yaml";
  sc.goal_formula = "on(p1, l1) & " + tenForalls();
  Goal g = Goal::fromScenario(d, sc);
  try {
    g.holds(towers(d, {{{"l1", {"p1"}}}, {"p2", "p3", "p4"}, "", "l0"}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "x.yaml");
    EXPECT_EQ(e.message().rfind("goal.formula: column 12: " + budget, 0), 0u) << e.what();
  }
  // Below the budget the same quantifiers evaluate: 9^4 bindings.
  EXPECT_TRUE(
      parseFormula("forall a in Place, b in Place, c in Place, e in Place: a = a", d).holds(s));
}

TEST(GologHostile, PredicateChainsBeyondTheEvaluationDepthAreBadInput) {
  // p0(x) := p1(x). ... : the body of p_i is level i + 1, so the chain from
  // p0 down to p_kMaxEvalDepth is one level too deep.
  std::string text;
  for (int i = 0; i < kMaxEvalDepth; ++i)
    text += "pred p" + std::to_string(i) + "(x) := p" + std::to_string(i + 1) + "(x).\n";
  text += "pred p" + std::to_string(kMaxEvalDepth) + "(x) := payload(x).\n";
  Domain d = world(2, 2);
  Library lib = parseLibrary(text, d, "chain.golog");
  Evaluator ev(d, &lib, nullptr);
  State s = grounded(d);
  ev.setState(s);
  PlaceId p1 = id(d, "p1");
  try {
    ev.callPred(lib.findPred("p0"), &p1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "chain.golog:1:6: evaluation nested deeper than " +
                                         std::to_string(kMaxEvalDepth) +
                                         " (subformulas, quantified variables and predicate "
                                         "calls)");
  }
  // The evaluator stays usable, and a call from the middle of the chain fits.
  EXPECT_TRUE(ev.callPred(lib.findPred("p" + std::to_string(kMaxEvalDepth / 2 + 1)), &p1));
}

}  // namespace
}  // namespace pegaso::golog
