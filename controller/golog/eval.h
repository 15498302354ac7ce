// Truth of formulas in one state of reasoning/ (docs/task-language.md).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "controller/golog/ast.h"
#include "reasoning/state.h"

namespace pegaso::golog {

class Goal;

// Evaluates formulas against one state at a time. Defined predicates are
// memoised per state; a call that re-enters itself while being evaluated
// (a cycle, impossible for predicates that pass check.h's guard rule)
// is false there, and results that relied on it are not memoised, so
// recursion is read as a least fixed point and always terminates.
class Evaluator {
 public:
  // `lib` gives the predicates (null for a lone formula); `goal` gives goal()
  // and goalOn (null: goal() and goalOn are false).
  Evaluator(const Domain& d, const Library* lib, const Goal* goal)
      : domain_(d), lib_(lib), goal_(goal) {}

  // The state to evaluate in; forgets what was memoised for the previous one.
  void setState(const State& s);
  const State& state() const { return *state_; }

  // `env` holds the values of the slots of the enclosing definition.
  bool holds(const Formula& f, PlaceId* env);
  bool callPred(int pred, const PlaceId* args);

  // How many times a predicate call met itself (0 for guarded libraries).
  int64_t cycles() const { return cycles_; }

 private:
  bool fluent(const Formula& f, const PlaceId* env) const;
  bool quantifier(const Formula& f, size_t binder, PlaceId* env);

  enum : int8_t { kFalse, kTrue, kBusy };
  const Domain& domain_;
  const Library* lib_;
  const Goal* goal_;
  const State* state_ = nullptr;
  std::unordered_map<std::string, int8_t> memo_;
  int64_t cycles_ = 0;
};

inline PlaceId valueOf(const Term& t, const PlaceId* env) {
  return t.is_var ? env[t.value] : t.value;
}

}  // namespace pegaso::golog
