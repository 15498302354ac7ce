// The world seam (docs/design.md): the one small interface through which the
// monitor acts and looks. Execute a primitive action blindly; observe the
// scene. The physics world (bench/physics_world.h), the model world
// (model_world.h) and the tests' scripted worlds implement it.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "reasoning/action.h"
#include "reasoning/event.h"
#include "reasoning/percept.h"
#include "reasoning/state.h"

namespace pegaso::controller {

// What one look at the scene gives the robot: percepts, and the state they
// fix when they fix all of it.
struct Observation {
  Percepts percepts;
  std::optional<State> state;
};

// Seconds a world spent, by stage. The monitor adds its own reasoning time.
struct StageSeconds {
  double physics = 0, planning = 0, render = 0, vision = 0, reasoning = 0;
  double total() const { return physics + planning + render + vision + reasoning; }
  StageSeconds& operator+=(const StageSeconds& o);
};

// A realisation mismatch: after `action` the world's state is not the one its
// true history reaches, or payloads moved that no step names.
struct Mismatch {
  std::string action;                 // the action, as text
  std::vector<std::string> payloads;  // the payloads involved (may be empty)
  std::string message;                // one line: what disagreed
};

// The world can no longer be trusted (physics diverged, a motion found no
// path where one must exist): the monitor stops with `sim_fault`.
class WorldFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What really happened, kept by the world for scoring. The monitor never
// reads it: the robot learns of the world only by observing.
struct Truth {
  Event history;                     // the true history so far (steps as sampled)
  State state;                       // the true state now
  std::vector<Mismatch> mismatches;  // every mismatch so far
  StageSeconds seconds;              // the world's time so far
};

class World {
 public:
  virtual ~World() = default;
  // Executes a primitive action, blindly: its outcome is the world's
  // business. Throws WorldFault when the world can no longer be trusted.
  virtual void execute(const Action& a) = 0;
  // Looks at the scene now. Each call is a look of its own: called again
  // with no action between, a world with noise draws it afresh (the
  // monitor's second look, docs/design.md).
  virtual Observation observe() = 0;
  // What really happened so far (for the bench's record, never the monitor's).
  virtual Truth truth() const = 0;
};

}  // namespace pegaso::controller
