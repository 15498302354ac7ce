// Can a task library reach a goal at all? A breadth-first search over the
// states the library's tasks lead to when every action succeeds
// (docs/task-language.md, "Reaching the goal"): what `pegaso check`, and every
// command that loads a scenario, proves before anything runs.
#pragma once

#include <string>
#include <vector>

#include "controller/golog/ast.h"
#include "controller/golog/goal.h"
#include "controller/golog/interpreter.h"
#include "reasoning/state.h"

namespace pegaso::golog {

struct ReachLimits {
  int max_tasks = 20;      // the closed loop's controller.max_tasks: the longest sequence
  int max_states = 20000;  // distinct states the search may meet before it gives up
  Limits limits;           // each task's own search (interpreter.h)
  bool fallbacks = true;   // whether the library's fallback tasks may be used
};

// One task of an ideal sequence: the task, its trace and the state after it.
struct IdealTask {
  std::string task;
  Plan trace;
  State after;
  bool operator==(const IdealTask&) const = default;
};

enum class Reach {
  kReached,      // `tasks` is a shortest sequence to the goal (empty: the goal holds at the start)
  kUnreachable,  // every state the library reaches was searched: none satisfies the goal
  kTooLong,      // the goal needs more than max_tasks tasks (or none reaches it within them)
  kUnproven,     // the search met max_states states first
};

struct Reachability {
  Reach verdict = Reach::kUnproven;
  std::vector<IdealTask> tasks;  // kReached: the shortest ideal sequence, first task first
  int states = 0;                // distinct states met
  // kUnreachable, kTooLong: the state met nearest the goal (most payloads in
  // their goal towers, the first met on ties), and why the library goes no
  // further from it, one clause ("no clear landmark that no goal tower needs,
  // to park on").
  State nearest;
  std::string why;
  // Whether the search turned to the fallback tasks (the others alone did not
  // reach the goal).
  bool with_fallbacks = false;
  bool operator==(const Reachability&) const = default;
};

// The search from `initial`, over the tasks of `lib` (its procedures without
// parameters), every action succeeding; states are memoised, so each is
// expanded once, at its least depth. The fallback tasks join only when the
// others alone do not reach the goal (and limits.fallbacks allows them): the
// sequence found is then a shortest one with them.
Reachability searchGoal(const Library& lib, const Goal& goal, const State& initial,
                        const ReachLimits& limits);

// The states one task from `initial` that lie on a shortest ideal sequence of
// tasks to the goal (the fallback tasks among them if limits.fallbacks);
// empty when the goal holds there or no sequence is found within the limits
// (*gave_up, when given, says whether the search met max_states first).
std::vector<State> shortestFirstSteps(const Library& lib, const Goal& goal, const State& initial,
                                      const ReachLimits& limits, bool* gave_up = nullptr);

// Where the tasks that are not fallbacks cannot go on toward the goal: the
// state one task (of any) from `initial` on a shortest sequence to the first
// state met from which they can (their shortestFirstSteps finds a step) or
// where the goal holds; empty when none is met within the limits.
// Following such steps, every action succeeding, a run never meets a state
// twice: each step brings the nearest such state one task nearer.
std::vector<State> stepsOutOfTheFallbacks(const Library& lib, const Goal& goal,
                                          const State& initial, const ReachLimits& limits);

// "l1: [p2], l2: [p5, p3], ground: [p4]": a state as a scenario writes towers.
std::string towersText(const Domain& d, const State& s);

}  // namespace pegaso::golog
