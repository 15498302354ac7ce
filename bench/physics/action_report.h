// What executing one action in physics gave: the outcome injected, the
// work it cost, and the truth check (bench/physics/acting.h executes).
#pragma once

#include <vector>

#include "reasoning/action.h"
#include "reasoning/event.h"
#include "reasoning/failure_model.h"
#include "reasoning/state.h"

namespace pegaso::physics {

// One executed action: what was injected, what it cost, and the truth check.
struct ActionReport {
  Action action;
  Outcome outcome;
  // False when something that had to move found no path (the action's own
  // motion, or the arm's way to `lost`): the realisation is then incomplete.
  bool planned = true;
  int physics_steps = 0;
  // Of those, the steps of the control action's motion, before nature's
  // action (a fall, a shift, the arm's way to `lost`) is realised.
  int control_steps = 0;
  double sim_seconds = 0;
  double planner_seconds = 0;
  double wall_seconds = 0;
  // sit(trans(true history)) computed by reasoning, and the state read from physics.
  State expected, physical;
  // Payloads the watch saw move unexplained (Domain order).
  std::vector<int> moved;
  bool mismatch() const { return !(expected == physical) || !moved.empty(); }
  // The true history's steps of this action: its control step, then
  // nature's when one followed (as the injector records them).
  Event steps() const {
    Event e{outcome.success ? Step::ok(action) : Step::failed(action)};
    if (outcome.exogenous.type != ExogenousType::kNone)
      e.push_back(Step::nature(outcome.exogenous));
    return e;
  }
};
}  // namespace pegaso::physics
