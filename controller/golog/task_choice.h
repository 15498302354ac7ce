// The monitor's chooseTask (docs/task-language.md): `?(!goal()); pi t in Tasks: t()`,
// where Tasks are the library's procedures without parameters, with every
// executable instance ranked by expected progress, then by safety.
#pragma once

#include <string>
#include <vector>

#include "controller/golog/ast.h"
#include "controller/golog/goal.h"
#include "controller/golog/interpreter.h"
#include "reasoning/belief.h"
#include "reasoning/failure_model.h"
#include "reasoning/scenario.h"

namespace pegaso::golog {

// One executable instance of a task: the task and one of its traces σ.
struct TaskInstance {
  std::string task;     // the procedure's name
  int task_order = 0;   // its place among the library's tasks (file order)
  int trace_order = 0;  // the place of σ among the task's traces (search order)
  Plan trace;
  State ideal;          // the believed state after σ when every action succeeds
  double progress = 0;  // Σ over the leaves e of σ of P(e)·(well-placed payloads in sit(trans(e)))
  double ep = 0;        // EP(ideal outcome of σ | σ)
  bool safe = true;     // ep >= min_safety
  // Its ideal outcome lies on a shortest sequence of tasks to the goal when
  // every action succeeds (reachability.h), as far as the search looked.
  bool toward_goal = false;
  // For an instance that brings a payload off the ground: the goal can still
  // be reached from its ideal outcome when every action succeeds (as far as
  // the search looked; true when it gave up).
  bool keeps_goal = true;
};

struct TaskChoice {
  bool goal_reached = false;            // goal() holds: ?(!goal()) fails, no task runs
  std::vector<TaskInstance> instances;  // ranked, best first
  golog::Bounds bounded;                // bounds hit by the search of any task
  // The best safe instance, or null when there is none.
  const TaskInstance* chosen() const;
};

struct TaskChoiceSettings {
  golog::Limits limits;
  double min_safety = 0;
  int max_tasks = 20;       // how deep the search toward the goal looks
  int reach_states = 2000;  // and over how many states at most
  static TaskChoiceSettings fromSpec(const ControllerSpec& c);
};

// Every executable instance of every task in the believed state (the most
// probable world of the belief, the first on ties), each evaluated by one
// forward pass of the DP over the whole belief, then ranked: expected
// progress, higher first; EP, higher first; task order; trace order (values
// within 1e-9 of each other count as equal). Instances below min_safety are
// kept, marked unsafe, and never chosen.
TaskChoice chooseTask(const golog::Library& lib, const golog::Goal& goal, const FailureModel& model,
                      const Belief& belief, const TaskChoiceSettings& settings,
                      const golog::FindPath& find_path = {});

// The number of payloads x for which goodTower(x) holds in s: the library's
// goodTower/1, or docs/task-language.md's definition when the library has none.
int wellPlaced(const golog::Library& lib, const golog::Goal& goal, const State& s);

// The believed state of a belief: its most probable world, the first on ties.
const State& believedState(const Belief& b);

}  // namespace pegaso::golog
