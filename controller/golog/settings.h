// What a scenario sets for the controller (its `controller` block).
#pragma once

#include <string>

namespace pegaso {

struct ControllerSpec {
  double min_safety = 0.0;
  int max_tasks = 20;
  int max_depth = 12;
  int max_traces = 10000;
  std::string observe = "after_task";
  bool operator==(const ControllerSpec&) const = default;
};

}  // namespace pegaso
