// The parser: grammar, precedence, scopes, and every error kind with its
// line and column (tests/controller/golog/data/*.golog).
#include "controller/golog/parser.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "controller/golog/goal.h"
#include "reasoning/error.h"
#include "tests/controller/golog/test_util.h"

namespace pegaso::golog {
namespace {

using testing::world;

const std::string kData = std::string(PEGASO_SOURCE_DIR) + "/tests/controller/golog/data/";

std::string bodyOf(const std::string& text, const std::string& proc = "main") {
  Library lib = parseLibrary(text, world(2, 2), "t.golog");
  return toString(*lib.procs()[lib.findProc(proc)].body);
}

std::string formulaOf(const std::string& text) {
  return toString(parseFormula(text, world(2, 2)).formula());
}

TEST(GologParser, SequenceBindsTighterThanChoice) {
  EXPECT_EQ(bodyOf("proc main() (goTo(p1); goTo(l1) | goTo(l2)) end"),
            "((goTo(p1); goTo(l1)) | goTo(l2))");
  EXPECT_EQ(bodyOf("proc main() goTo(p1); goTo(l1); goTo(l2) end"),
            "(goTo(p1); (goTo(l1); goTo(l2)))");
}

TEST(GologParser, PiScopeRunsToTheEndOfItsProgram) {
  EXPECT_EQ(bodyOf("proc main() goTo(l0); pi x in Payload: ?(clear(x)); goTo(x) end"),
            "(goTo(l0); (pi x in Payload: (?(clear(x)); goTo(x))))");
  EXPECT_EQ(bodyOf("proc main() (pi x in Land: goTo(x) | goTo(l0)); goTo(l1) end"),
            "(((pi x in Land: goTo(x)) | goTo(l0)); goTo(l1))");
}

TEST(GologParser, IfWhileStarAndGroups) {
  EXPECT_EQ(bodyOf("proc main() if eeAt(l0) then goTo(l1) else nil end end"),
            "(if eeAt(l0) then goTo(l1) else nil end)");
  EXPECT_EQ(bodyOf("proc main() while !eeAt(l1) do goTo(l1) end end"),
            "(while !eeAt(l1) do goTo(l1) end)");
  EXPECT_EQ(bodyOf("proc main() (goTo(l1) | goTo(l2))*; (goTo(l0)) end"),
            "(((goTo(l1) | goTo(l2)))*; goTo(l0))");
}

TEST(GologParser, FormulaPrecedence) {
  EXPECT_EQ(formulaOf("on(p1, l1) & clear(p1) | !clear(l2) -> eeAt(l0) -> true"),
            "(((on(p1, l1) & clear(p1)) | !clear(l2)) -> (eeAt(l0) -> true))");
  EXPECT_EQ(formulaOf("exists x in Payload: on(x, l1) & clear(x) | false"),
            "(exists x in Payload: ((on(x, l1) & clear(x)) | false))");
  EXPECT_EQ(formulaOf("forall x in Place, y in Land: x != y | (x = l0)"),
            "(forall x in Place, y in Land: ((x != y) | (x = l0)))");
}

TEST(GologParser, InnermostVariableWinsAndVariablesShadowObjects) {
  Library lib = parseLibrary(
      "proc main() pi x in Payload: pi x in Land: goTo(x) end\n"
      "proc other(p1) goTo(p1) end",
      world(2, 2), "t.golog");
  const Program& inner = *lib.procs()[0].body->kids[0]->kids[0];
  ASSERT_EQ(inner.kind, Program::Kind::kAction);
  EXPECT_TRUE(inner.args[0].is_var);
  EXPECT_EQ(inner.args[0].value, 1);  // the slot of the Land variable
  const Program& call = *lib.procs()[1].body;
  EXPECT_TRUE(call.args[0].is_var);
}

TEST(GologParser, CallsMayComeBeforeDefinitions) {
  Library lib = parseLibrary(
      "proc main() move(p1, l2) end\n"
      "proc move(x, y) ?(ready(x)); goTo(x); grasp(x); moveTo(x, y) end\n"
      "pred ready(x) := clear(x).",
      world(2, 2), "t.golog");
  EXPECT_EQ(lib.procs().size(), 2u);
  EXPECT_EQ(lib.preds().size(), 1u);
  EXPECT_EQ(lib.tasks(), std::vector<int>{0});
}

TEST(GologParser, CommentsAndNamesWithDashes) {
  Domain d({"box-1"}, {"slot-a"});
  Library lib =
      parseLibrary("# a comment\nproc main() # here too\n goTo(box-1); goTo(slot-a) end", d, "t");
  EXPECT_EQ(toString(*lib.procs()[0].body), "(goTo(box-1); goTo(slot-a))");
  EXPECT_EQ(formulaOf("on(p1, l1)->clear(p1)"), "(on(p1, l1) -> clear(p1))");
}

TEST(GologParser, ShippedLibraryParsesWithItsTasksInOrder) {
  Library lib = loadLibrary(
      std::string(PEGASO_SOURCE_DIR) + "/scenarios/tasks/express_pallet.golog", world(6, 5));
  std::vector<std::string> names;
  for (int t : lib.tasks()) names.push_back(lib.procs()[t].name);
  EXPECT_EQ(names, (std::vector<std::string>{"unstack", "found", "build", "putDown", "recover",
                                             "clearPlace", "clearWay", "pile", "stow", "shift"}));
  for (int t : lib.tasks())
    EXPECT_EQ(lib.procs()[t].fallback, lib.procs()[t].name == "shift") << lib.procs()[t].name;
  EXPECT_GE(lib.findPred("goodTower"), 0);
  EXPECT_GE(lib.findPred("goalBase"), 0);
}

struct BadFile {
  const char* file;
  int line;
  int column;
  const char* message;
};

class GologBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(GologBadFile, IsRejectedAtItsLineAndColumn) {
  const BadFile& b = GetParam();
  std::string path = kData + b.file;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  try {
    loadLibrary(path, world(3, 3));
    FAIL() << b.file << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), b.line) << e.what();
    EXPECT_EQ(e.column(), b.column) << e.what();
    EXPECT_NE(e.message().find(b.message), std::string::npos) << e.what();
    std::string prefix =
        path + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryErrorKind, GologBadFile,
    ::testing::Values(
        BadFile{"syntax.golog", 4, 11, "expected 'end' but found 'grasp'"},
        BadFile{"character.golog", 3, 12, "unexpected character '$'"},
        BadFile{"unknown_fluent.golog", 3, 33, "unknown fluent or predicate 'onTable'"},
        BadFile{"unknown_action.golog", 4, 22, "unknown action or procedure 'place'"},
        BadFile{"unknown_sort.golog", 3, 11, "unknown sort 'Block'"},
        BadFile{"unknown_procedure.golog", 4, 3, "unknown action or procedure 'tidyUp'"},
        BadFile{"unknown_object.golog", 3, 8, "unknown variable or object 'l9'"},
        BadFile{"arity.golog", 4, 22, "'moveTo' takes 2 arguments, not 1"},
        BadFile{"arity_pred.golog", 5, 22, "'high' takes 2 arguments, not 1"},
        BadFile{"recursion_proc.golog", 6, 6, "procedure 'forever' recurses without a base"},
        BadFile{"recursion_pred.golog", 2, 6, "predicate 'above' recurses without a base"},
        BadFile{"recursion_unguarded.golog", 4, 42, "recursive call to 'settled' is not guarded"},
        BadFile{"duplicate.golog", 6, 6, "procedure 'park' is defined twice (first at 2:6)"}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(0, n.size() - 6);  // <kind>.golog -> <kind>
    });

// An error in an inline text: the message, its line and column.
void expectError(const std::string& text, int line, int column, const std::string& message) {
  try {
    parseLibrary(text, world(2, 2), "inline.golog");
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
  }
}

TEST(GologParser, MoreErrors) {
  expectError("proc main() goTo(l0) end\nproc main2() graps(p1) end", 2, 14,
              "unknown action or procedure 'graps' (did you mean 'grasp'?)");
  expectError("proc main() ?(clear(p1)) end proc m() ?(unstack()) end\nproc unstack() nil end", 1,
              41, "'unstack' is a procedure, not a fluent or predicate");
  expectError("proc main() clear(p1) end", 1, 13, "'clear' is a fluent or predicate");
  expectError("proc main() goTo(l0); end", 1, 23, "expected a step but found 'end'");
  expectError("proc main() goTo(l0)", 1, 21, "expected 'end' but found end of file");
  expectError("pred on(x, y) := true.", 1, 6, "'on' is a built-in fluent");
  expectError("proc grasp(x) nil end", 1, 6, "'grasp' is an action");
  expectError("proc main(x, x) nil end", 1, 14, "parameter 'x' appears twice");
  expectError("pred p(x) := clear(x)", 1, 22, "expected '.' at the end of the predicate");
  expectError("proc main() ?(x = l1) end", 1, 15, "unknown variable or object 'x'");
  expectError("proc main() ?(clear(p1) & p1) end", 1, 29, "expected '(', '=' or '!='");
  expectError("proc main() pi x in Payload goTo(x) end", 1, 29,
              "expected ':' after the variables of pi");
  expectError("goTo(l0)", 1, 1, "expected 'proc' or 'pred' but found 'goTo'");
  expectError("pred p(x) := !p(x) | clear(x).", 1, 15, "under a negation");
  expectError("fallback pred p(x) := true.", 1, 10, "expected 'proc' after 'fallback'");
  expectError("fallback proc m(x) goTo(x) end", 1, 1,
              "procedure 'm' has parameters; only a task can be a fallback");
  expectError("proc fallback() nil end", 1, 6, "expected a procedure name but found 'fallback'");
  // Mutual recursion through procedures that have a base is fine.
  EXPECT_NO_THROW(parseLibrary("proc a() (goTo(l0) | b()) end proc b() a() end", world(1, 1), "t"));
  EXPECT_NO_THROW(parseLibrary("proc a() (b())* end proc b() a(); goTo(l0) end", world(1, 1), "t"));
}

TEST(GologParser, FormulaErrorsNameTheColumnOrTheFilePosition) {
  Domain d = world(2, 2);
  try {
    parseFormula("on(p1, l1) & goalOn(p1, l1)", d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "column 14: 'goalOn' cannot be used in a goal formula");
  }
  try {
    parseFormula("on(p1,\n  l7)", d, "s.yaml", Pos{12, 14});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.yaml:13:3: unknown variable or object 'l7'");
  }
  EXPECT_THROW(parseFormula("on(p1, l1) on(p2, l2)", d), InputError);
  EXPECT_THROW(parseFormula("goodTower(p1)", d), InputError);
  EXPECT_THROW(parseFormula("", d), InputError);
}

TEST(GologParser, UnreadableFileIsAnInputError) {
  EXPECT_THROW(loadLibrary(kData + "no_such_file.golog", world(1, 1)), InputError);
}

}  // namespace
}  // namespace pegaso::golog
