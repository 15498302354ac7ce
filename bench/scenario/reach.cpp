// The loader's proof that the task library can reach the goal (docs/scenario-format.md,
// "Reaching the goal").
#include <iostream>

#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "controller/golog/reachability.h"
#include "controller/golog/task_choice.h"
#include "reasoning/error.h"

namespace pegaso {

namespace {

std::string count(int n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

void validateGoalReachable(ScenarioFile& s, int goal_line) {
  const Domain d = Domain::fromScenario(s);
  const golog::Library lib = golog::loadLibrary(s.tasks_path, d);
  const golog::Goal goal = golog::Goal::fromScenario(d, s);
  golog::ReachLimits limits;
  limits.max_tasks = s.controller.max_tasks;
  limits.limits = golog::Limits::fromSpec(s.controller);
  s.reach = golog::searchGoal(lib, goal, State::initial(d, s), limits);
  const golog::Reachability& r = s.reach;
  if (r.verdict == golog::Reach::kReached) return;
  if (r.verdict == golog::Reach::kUnproven) {
    std::cerr << s.file << ":" << goal_line
              << ": warning: reaching the goal is unproven: the search of the tasks of " << s.tasks
              << " gave up after " << count(limits.max_states, "state") << "\n";
    return;
  }
  if (r.verdict == golog::Reach::kTooLong) {
    std::cerr << s.file << ":" << goal_line << ": warning: the tasks of " << s.tasks
              << " reach the goal in no sequence of at most " << count(limits.max_tasks, "task")
              << " (controller.max_tasks): a run stops at max_tasks first\n";
    return;
  }
  int goal_payloads = 0;
  for (int x = 0; x < d.numPayloads(); ++x)
    for (PlaceId y = 0; y < d.numPlaces(); ++y) goal_payloads += goal.goalOn(x, y);
  throw InputError("the tasks of " + s.tasks + " cannot reach the goal: " + r.why + " (at " +
                       golog::towersText(d, r.nearest) + ", the state nearest the goal of the " +
                       count(r.states, "state") + " they reach, " +
                       std::to_string(golog::wellPlaced(lib, goal, r.nearest)) + " of " +
                       count(goal_payloads, "goal payload") + " in place)",
                   s.file, goal_line);
}

}  // namespace pegaso
