// The injected events of a stretch of true history against the injection
// model (docs/design.md, "Monte Carlo"): each control step's outcome
// probabilities in the true state before it (FailureModel::outcomes, the
// distribution the injector samples from), and what was sampled.
#pragma once

#include "bench/mc/record.h"
#include "reasoning/event.h"
#include "reasoning/failure_model.h"

namespace pegaso::mc {

// The tallies of `steps` (control steps, each followed by at most one
// exogenous step) executed from the true state `s`, progressing a copy of
// it by the steps. In physics `s` is the true state at the task's start and
// the later states are the history's (the same unless a realisation
// mismatch occurred).
Tallies tallyInjected(const Domain& d, const FailureModel& injection, State s, const Event& steps);

// The steps of `history` from index `from` on.
Event stepsFrom(const Event& history, size_t from);

}  // namespace pegaso::mc
