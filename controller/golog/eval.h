// Truth of formulas in one state of reasoning/ (docs/task-language.md).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "controller/golog/ast.h"
#include "reasoning/state.h"

namespace pegaso::golog {

// The evaluation budget: one evaluation of a formula (a test, a condition, a
// goal, one predicate asked from outside) may take this many steps, a step
// being a subformula or a binding of a quantified variable, the predicates it
// calls included. Nested quantifiers cost the product of their sorts, so ten
// nested `forall x in Place` cannot finish; an evaluation that needs more is
// an InputError "file:line:column: evaluation budget exceeded ..." at the
// formula. The shipped library takes under 200 steps on the shipped scenarios.
constexpr int64_t kEvalBudget = 1'000'000;

// The deepest one evaluation may nest, subformulas, quantified variables and
// predicate calls together (a recursive predicate nests a few levels per
// payload of a tower); deeper is an InputError "evaluation nested deeper
// than 2048".
constexpr int kMaxEvalDepth = 2048;

// What goal() and goalOn mean where formulas are evaluated (goal.h's Goal).
class GoalFacts {
 public:
  virtual ~GoalFacts() = default;
  virtual bool holds(const State& s) const = 0;
  virtual bool goalOn(PlaceId x, PlaceId y) const = 0;
};

// Evaluates formulas against one state at a time. Defined predicates are
// memoised per state; a call that re-enters itself while being evaluated
// (a cycle, impossible for predicates that pass check.h's guard rule)
// is false there, and results that relied on it are not memoised, so
// recursion is read as a least fixed point and always terminates.
class Evaluator {
 public:
  // `lib` gives the predicates (null for a lone formula); `goal` gives goal()
  // and goalOn (null: goal() and goalOn are false). `file` names a lone
  // formula's file in errors (a library names its own).
  Evaluator(const Domain& d, const Library* lib, const GoalFacts* goal, std::string file = "")
      : domain_(d), lib_(lib), goal_(goal), file_(lib ? lib->file() : std::move(file)) {}

  // The state to evaluate in; forgets what was memoised for the previous one.
  void setState(const State& s);
  const State& state() const { return *state_; }

  // One evaluation each, within kEvalBudget and kMaxEvalDepth (InputError
  // beyond them). `env` holds the values of the slots of the enclosing
  // definition.
  bool holds(const Formula& f, PlaceId* env);
  bool callPred(int pred, const PlaceId* args);

  // How many times a predicate call met itself (0 for guarded libraries).
  int64_t cycles() const { return cycles_; }

 private:
  // Thrown inside an evaluation that goes beyond a bound; the public calls
  // turn it into an InputError at the formula they evaluate.
  struct Exceeded {
    std::string why;
  };
  template <class Run>
  bool evaluation(Pos at, Run run);
  bool eval(const Formula& f, PlaceId* env);
  bool node(const Formula& f, PlaceId* env);
  bool call(int pred, const PlaceId* args);
  void spend();  // one step of the budget
  void enter();  // one level deeper; the caller leaves it (--depth_)
  bool fluent(const Formula& f, const PlaceId* env) const;
  bool quantifier(const Formula& f, size_t binder, PlaceId* env);

  enum : int8_t { kFalse, kTrue, kBusy };
  const Domain& domain_;
  const Library* lib_;
  const GoalFacts* goal_;
  std::string file_;
  const State* state_ = nullptr;
  std::unordered_map<std::string, int8_t> memo_;
  int64_t cycles_ = 0;
  int64_t steps_ = 0;  // of the evaluation running now
  int depth_ = 0;
};

inline PlaceId valueOf(const Term& t, const PlaceId* env) {
  return t.is_var ? env[t.value] : t.value;
}

}  // namespace pegaso::golog
