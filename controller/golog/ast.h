// The abstract syntax of the task language (docs/task-language.md, "Syntax"): formulas,
// programs, and the library of `proc` and `pred` definitions of one file.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controller/golog/lexer.h"
#include "reasoning/action.h"
#include "reasoning/domain.h"

namespace pegaso::golog {

enum class Sort { kPayload, kLand, kPlace };  // Place = Payload ∪ Land ∪ {l0}

const char* sortName(Sort s);
// The objects of a sort: a half-open range of place ids [first, second).
std::pair<PlaceId, PlaceId> sortRange(const Domain& d, Sort s);

// The fluents and built-in predicates a formula may name.
enum class Fluent {
  kOn,
  kHolding,
  kEEAt,
  kClear,
  kBottom,
  kOnPallet,
  kSameColor,
  kBadPosition,
  kPayload,
  kLand,
  kGoal,
  kGoalOn,
};
struct FluentInfo {
  const char* name;
  Fluent fluent;
  int arity;
};
std::optional<FluentInfo> findFluent(std::string_view name);
const FluentInfo& fluentInfo(Fluent f);

// The control actions a program may name (goTo/1, grasp/1, moveTo/2).
std::optional<ActionType> findAction(std::string_view name);
int actionArity(ActionType t);

// A term: a variable (a slot in the frame of its definition) or an object.
struct Term {
  bool is_var = false;
  int value = 0;     // slot when a variable, else the place id
  std::string text;  // as written
  Pos pos;
};

// A variable introduced by pi, exists or forall.
struct Binder {
  std::string name;
  int slot = 0;
  Sort sort = Sort::kPlace;
  Pos pos;
};

struct Formula {
  enum class Kind {
    kTrue,
    kFalse,
    kNot,
    kAnd,
    kOr,
    kImplies,
    kEq,
    kNeq,
    kExists,
    kForall,
    kFluent,
    kPred
  };
  Kind kind = Kind::kTrue;
  Pos pos;
  // kNot: a; kImplies: a -> b; a quantifier's body is `a`.
  std::unique_ptr<Formula> a, b;
  // kAnd, kOr: a chain `x & y & z` is one node of two or more operands, left
  // to right, so that a long chain does not nest.
  std::vector<std::unique_ptr<Formula>> ops;
  Fluent fluent = Fluent::kOn;  // kFluent
  int pred = -1;                // kPred: index in Library::preds()
  std::string name;             // kFluent, kPred: as written
  std::vector<Term> args;       // atoms; kEq/kNeq: the two sides
  std::vector<Binder> binders;  // quantifiers
};

struct Program {
  enum class Kind { kNil, kAction, kTest, kSeq, kChoice, kPi, kIf, kWhile, kStar, kCall };
  Kind kind = Kind::kNil;
  Pos pos;
  // kSeq: two or more steps, in order (a chain `a; b; c` is one node);
  // kChoice: two or more; kPi, kWhile, kStar: the body; kIf: then and,
  // optionally, else.
  std::vector<std::unique_ptr<Program>> kids;
  std::unique_ptr<Formula> cond;  // kTest, kIf, kWhile
  ActionType action = ActionType::kGoTo;
  int proc = -1;                // kCall: index in Library::procs()
  std::string name;             // kCall: as written
  std::vector<Term> args;       // kAction, kCall
  std::vector<Binder> binders;  // kPi
};

// `proc name(params) body end`. Parameters take slots 0..n-1 of the frame;
// every binder of the body has a slot of its own after them.
struct Proc {
  std::string name;
  Pos pos;
  std::vector<std::string> params;
  int frame_size = 0;
  std::unique_ptr<Program> body;
  // `fallback proc`: a task the monitor, and the search toward the goal, turn
  // to only when the other tasks alone cannot reach the goal.
  bool fallback = false;
};

// `pred name(params) := body.`, framed like a proc.
struct Pred {
  std::string name;
  Pos pos;
  std::vector<std::string> params;
  int frame_size = 0;
  std::unique_ptr<Formula> body;
};

// The definitions of one task file, resolved against the objects of a domain.
class Library {
 public:
  Library() = default;
  Library(Domain domain, std::string file) : domain_(std::move(domain)), file_(std::move(file)) {}

  const Domain& domain() const { return domain_; }
  const std::string& file() const { return file_; }
  const std::vector<Proc>& procs() const { return procs_; }
  const std::vector<Pred>& preds() const { return preds_; }
  std::vector<Proc>& procs() { return procs_; }
  std::vector<Pred>& preds() { return preds_; }

  // Index of a definition by name, or -1.
  int findProc(std::string_view name) const;
  int findPred(std::string_view name) const;
  // The tasks chooseTask ranges over: the procs without parameters, in file order.
  std::vector<int> tasks() const;
  // Whether any task is a `fallback proc`.
  bool hasFallbacks() const;

 private:
  Domain domain_;
  std::string file_;
  std::vector<Proc> procs_;
  std::vector<Pred> preds_;
};

// Fully bracketed text of a formula or program, to show how it parsed:
// "((a & b) | c)", "(goTo(x); (grasp(x) | nil))", "(pi x in Payload: ...)".
// Chains print as binary operators: `&` and `|` to the left, "((a & b) & c)",
// `;` to the right, "(a; (b; c))".
std::string toString(const Formula& f);
std::string toString(const Program& p);

}  // namespace pegaso::golog
