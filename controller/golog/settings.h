// What a scenario sets for the controller (its `controller` block).
#pragma once

#include <string>

namespace pegaso::golog {

struct ControllerSpec {
  double min_safety = 0.0;
  int max_tasks = 20;
  int max_depth = 12;
  int max_traces = 10000;
  std::string observe = "after_task";
  double look_again_below = 0;  // look again while the state posterior is under this
  int max_looks = 1;            // looks per observation, the first included
  // Doubt a consistent diagnosis when the best state vision alone supports
  // makes the percepts this many times likelier than the explained state
  // does (0: never).
  double doubt_ratio = 0;
  bool operator==(const ControllerSpec&) const = default;
};

}  // namespace pegaso::golog
