#include "bench/mc/tally.h"

#include <vector>

namespace pegaso::mc {
namespace {

Kind failureKind(ActionType t) {
  switch (t) {
    case ActionType::kGoTo:
      return Kind::kGoToFailure;
    case ActionType::kGrasp:
      return Kind::kGraspFailure;
    case ActionType::kMoveTo:
      return Kind::kMoveToFailure;
  }
  return Kind::kGoToFailure;
}

// The kind of an exogenous action (none for kNone).
int exogenousKind(ExogenousType t) {
  switch (t) {
    case ExogenousType::kSlip:
      return static_cast<int>(Kind::kSlip);
    case ExogenousType::kFall:
      return static_cast<int>(Kind::kFall);
    case ExogenousType::kShift:
      return static_cast<int>(Kind::kShift);
    case ExogenousType::kNone:
      break;
  }
  return -1;
}

// Adds the expectation and variance of each kind's count for one execution
// of `a` in `s`: every kind is one Bernoulli trial per action.
void addExpected(const std::vector<Outcome>& outcomes, const Action& a, Tallies& out) {
  std::array<double, kKinds> p{};
  for (const Outcome& o : outcomes) {
    if (!o.success) p[static_cast<int>(failureKind(a.type))] += o.p;
    const int k = exogenousKind(o.exogenous.type);
    if (k >= 0) p[k] += o.p;
  }
  for (int k = 0; k < kKinds; ++k) {
    out[k].expected += p[k];
    out[k].variance += p[k] * (1 - p[k]);
  }
}

}  // namespace

Event stepsFrom(const Event& history, size_t from) {
  return from < history.size() ? Event(history.begin() + static_cast<long>(from), history.end())
                               : Event{};
}

Tallies tallyInjected(const Domain& d, const FailureModel& injection, State s, const Event& steps) {
  Tallies out{};
  std::vector<Outcome> outcomes;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (!steps[i].control) continue;  // never first: each follows its control step
    const Action& a = steps[i].action;
    injection.outcomes(d, s, a, &outcomes);
    addExpected(outcomes, a, out);
    Outcome sampled;
    sampled.success = steps[i].success;
    if (i + 1 < steps.size() && !steps[i + 1].control) sampled.exogenous = steps[i + 1].exogenous;
    if (!sampled.success) ++out[static_cast<int>(failureKind(a.type))].observed;
    const int k = exogenousKind(sampled.exogenous.type);
    if (k >= 0) ++out[k].observed;
    // A success the history's state does not allow (after a mismatch) changes nothing.
    if (sampled.success && !poss(d, s, a)) sampled.success = false;
    applyOutcome(d, s, a, sampled);
  }
  return out;
}

}  // namespace pegaso::mc
