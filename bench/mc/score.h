// One task scored against the world's truth (docs/design.md, "Monte Carlo",
// "Scoring"): its true history, whether the diagnosis found it, whether the
// belief after it is the true state. The Monte Carlo's records and the
// report of pegaso run score a task with it alike.
#pragma once

#include <nlohmann/json.hpp>

#include "controller/monitor/monitor.h"
#include "controller/monitor/world.h"
#include "reasoning/event.h"

namespace pegaso::mc {

struct TaskScore {
  Event truth;                   // the world's steps during the task
  bool history_correct = false;  // the diagnosis' preferred explanation is `truth`
  bool state_correct = false;    // the belief after the task is the true state
};

// Task `t`, between the world's truths `before` and `now` (after it).
TaskScore scoreTask(const monitor::TaskRecord& t, const monitor::Truth& before,
                    const monitor::Truth& now);

// The states of a belief that report.json and runs.jsonl show, most probable first.
constexpr int kBeliefShown = 3;

// The belief after t as report.json and runs.jsonl show it
// (docs/scenario-format.md): {"dropped", "states" (how many), "top" (the
// kBeliefShown most probable, each "p" and "state")}.
nlohmann::json beliefJson(const Domain& d, const monitor::TaskRecord& t);

}  // namespace pegaso::mc
