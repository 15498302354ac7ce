// The loader's proof that the task library can reach the goal (docs/scenario-format.md,
// "Reaching the goal").

#include "bench/scenario/yaml.h"
#include "controller/golog/reachability.h"
#include "controller/golog/task_choice.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso {

void validateGoalReachable(ScenarioFile& s, const golog::Library& lib, int goal_line) {
  const Domain& d = lib.domain();
  const golog::Goal goal = golog::Goal::fromScenario(d, s);
  golog::ReachLimits limits;
  limits.max_tasks = s.controller.max_tasks;
  limits.limits = golog::Limits::fromSpec(s.controller);
  s.reach = golog::searchGoal(lib, goal, State::initial(d, s), limits);
  const golog::Reachability& r = s.reach;
  if (r.verdict == golog::Reach::kReached) return;
  if (r.verdict == golog::Reach::kUnproven) {
    s.reach_warning = s.file + ":" + std::to_string(goal_line) +
                      ": warning: reaching the goal is unproven: the search of the tasks of " +
                      s.tasks + " gave up after " + counted(limits.max_states, "state");
    return;
  }
  if (r.verdict == golog::Reach::kTooLong) {
    s.reach_warning = s.file + ":" + std::to_string(goal_line) + ": warning: the tasks of " +
                      s.tasks + " reach the goal in no sequence of at most " +
                      counted(limits.max_tasks, "task") +
                      " (controller.max_tasks): a run stops at max_tasks first";
    return;
  }
  int goal_payloads = 0;
  for (int x = 0; x < d.numPayloads(); ++x)
    for (PlaceId y = 0; y < d.numPlaces(); ++y) goal_payloads += goal.goalOn(x, y);
  throw InputError("the tasks of " + s.tasks + " cannot reach the goal: " + r.why + " (at " +
                       golog::towersText(d, r.nearest) + ", the state nearest the goal of the " +
                       counted(r.states, "state") + " they reach, " +
                       std::to_string(golog::wellPlaced(lib, goal, r.nearest)) + " of " +
                       counted(goal_payloads, "goal payload") + " in place)",
                   s.file, goal_line);
}

}  // namespace pegaso
