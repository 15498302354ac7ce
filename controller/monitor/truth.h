// What really happened in a world, kept for scoring: the true history and
// state, the realisation mismatches, and the seconds spent by stage. The
// monitor never reads a world's truth: the robot learns of the world only by
// observing.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "reasoning/domain.h"
#include "reasoning/event.h"
#include "reasoning/state.h"

namespace pegaso::monitor {

// Seconds by stage: a world's (physics, planning, render, vision) and the
// monitor's reasoning.
struct StageSeconds {
  double physics = 0, planning = 0, render = 0, vision = 0, reasoning = 0;
  double sum() const { return physics + planning + render + vision + reasoning; }
  StageSeconds& operator+=(const StageSeconds& o);
  // The seconds spent since `before`, stage by stage.
  StageSeconds operator-(const StageSeconds& before) const;
};

// A realisation mismatch: after action `index` (`action`, as text) the
// physical state is not the one the true history reaches, or payloads moved
// that the action's outcome does not name (`moved`, by name).
struct Mismatch {
  int index = 0;
  std::string action;
  State expected, physical;
  uint64_t seed = 0;  // the seed of the realisation
  std::vector<std::string> moved;

  // The payloads involved: those whose place differs, then those moved.
  std::vector<std::string> payloads(const Domain& d) const;
  // One line: what disagreed.
  std::string message(const Domain& d) const;
};

struct Truth {
  Event history;                     // the true history so far (steps as sampled)
  State state;                       // the true state now
  std::vector<Mismatch> mismatches;  // every mismatch so far
  StageSeconds seconds;              // the world's time so far
  // A physical world's payload poses now, by Domain index: position (m),
  // then the unit quaternion (w, x, y, z). Empty for a world without poses.
  std::vector<std::array<double, 7>> poses;
};

}  // namespace pegaso::monitor
