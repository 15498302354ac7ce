// The world seam (docs/design.md): the one small interface through which the
// monitor acts and looks. Execute a primitive action blindly; observe the
// scene. The physics world (bench/physics/physics_world.h), the model world
// (model_world.h) and the tests' scripted worlds implement it.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/monitor/truth.h"
#include "reasoning/action.h"
#include "reasoning/percept.h"
#include "reasoning/state.h"

namespace pegaso::monitor {

// What one look at the scene gives the robot: percepts, and the state they
// fix when they fix all of it.
struct Observation {
  Percepts percepts;
  std::optional<State> state;
};

// The world can no longer be trusted (physics diverged, a motion found no
// path where one must exist): the monitor stops with `sim_fault`.
class WorldFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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

}  // namespace pegaso::monitor
