// The monitor (docs/theory.md, "The closed loop"): the paper's cycle. While
// the believed state does not satisfy the goal, choose the best safe
// executable task instance (recovery first: while a payload is in a bad
// position, the best safe instance that brings one out of it), execute its
// trace blindly, observe, diagnose, replace the belief by the diagnosis's
// posterior over the states after the trace (by the perceived state when the
// observation is unexplained, by what the percepts alone support when the
// diagnosis is doubted: docs/theory.md, "Doubt"), up to max_tasks tasks.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller/golog/goal.h"
#include "controller/golog/settings.h"
#include "controller/golog/task_choice.h"
#include "controller/monitor/world.h"
#include "reasoning/diagnosis.h"
#include "reasoning/domain.h"
#include "reasoning/failure_model.h"
#include "reasoning/percepts_belief.h"
#include "reasoning/scenario.h"
#include "reasoning/sensor_model.h"

namespace pegaso::monitor {

enum class StopReason { kGoal, kNoTask, kNoSafeTask, kMaxTasks, kSimFault };
// "goal", "no_task", "no_safe_task", "max_tasks", "sim_fault".
const char* stopReasonName(StopReason r);

// Where the belief after a task came from.
enum class BeliefSource {
  kExplained,  // the diagnosis's posterior, led by its explained state
  kPerceived,  // unexplained: the state the percepts fix
  kExpected,   // unexplained and the percepts fix no state: the trace's ideal outcome
  kDoubted,    // explained far less well than vision alone explains it: the percepts' posterior
};
// "explained", "perceived", "expected", "doubted"
const char* beliefSourceName(BeliefSource b);

// One look at the scene and the diagnosis it took part in. Of the looks at
// one point of the trace (docs/design.md, "The second look"), the n-th is
// diagnosed with the percepts of the first n concatenated.
struct Look {
  Observation observation;
  int executed = 0;            // the trace's actions executed before it
  int number = 1;              // 1 for the first look at that point, 2 for the next, ...
  bool consistent = false;     // whether that diagnosis explained the looks so far
  double state_posterior = 0;  // its explained state's posterior (0 when unexplained)
  State explained;             // its explained state (when consistent)
};

// One task of a run, as the controller saw it.
struct TaskRecord {
  int index = 0;                             // 0, 1, ...
  golog::TaskInstance chosen;                // the task, its trace, EP and expected progress
  std::vector<golog::TaskInstance> refused;  // instances under min_safety, best first
  std::vector<golog::TaskInstance> beaten;   // the other safe instances, best first
  State believed_before;    // the most probable state of the belief the task was chosen in
  int executed = 0;         // the actions of the trace executed (all, unless given up)
  Observation observation;  // the last look
  Diagnosis diagnosis;      // of the last look, against the executed actions
  // Every look, in order (the last is `observation`); the last one's number
  // is how many looks `diagnosis` used.
  std::vector<Look> looks;
  BeliefSource belief_source = BeliefSource::kExplained;
  // What the percepts alone support (docs/theory.md, "Doubt"): computed when
  // the observation was explained under a soft sensor model with
  // doubt_ratio above 0 (empty otherwise); `doubted` when the diagnosis was
  // set aside for it.
  PerceptsBelief vision;
  bool doubted = false;
  // The belief after the task, most probable state first, and the share of
  // the posterior its pruning left out (Diagnosis::posterior_dropped).
  Belief belief_after;
  double belief_dropped = 0;
  State believed_after;          // its most probable state
  double reasoning_seconds = 0;  // choosing and diagnosing
};

// Whether r looked again somewhere: a look numbered 2 or more.
bool lookedAgain(const TaskRecord& r);

// The monitor's choice among ranked instances. Recovery first: while a payload
// is in a bad position, the best safe instance that brings one out of it
// (recover, or a task that takes it straight to its goal place); otherwise, or
// when none does, the best safe instance; null when there is none.
const golog::TaskInstance* pickTask(const Domain& d, const golog::TaskChoice& c,
                                    const State& believed);

struct RunResult {
  StopReason stop = StopReason::kGoal;
  std::string fault;  // the WorldFault's message, for kSimFault
  std::vector<TaskRecord> tasks;
  State final_believed;
  // For kNoSafeTask: every instance, all under min_safety, best first.
  std::vector<golog::TaskInstance> refused;
  double reasoning_seconds = 0;
};

struct MonitorSettings {
  golog::TaskChoiceSettings choice;
  int max_tasks = 20;
  Preference preference = Preference::kMap;
  int k_alternatives = 3;
  // controller.observe: after_action looks after every action and gives up
  // the rest of the trace as soon as what it sees is not the ideal progress;
  // after_task looks once, after the whole trace.
  bool observe_each_action = false;
  // vision.sensor_model: the percepts' likelihoods (exact: the 0/1 one).
  SensorModel sensor = SensorModel::exact();
  // controller.look_again_below: while the explained state's posterior is
  // under this, the monitor looks again, at most max_looks looks in all,
  // and diagnoses with every look's percepts (0: one look).
  double look_again_below = 0;
  int max_looks = 1;
  // controller.doubt_ratio: a consistent diagnosis is doubted, and the
  // belief becomes the percepts' own (percepts_belief.h), when the best
  // state vision alone supports makes the percepts more than this many
  // times likelier than the explained state does (0, the default: never;
  // docs/results.md, "Doubt"). Under the exact model it never is: the
  // explained state agrees with every percept.
  double doubt_ratio = 0;
  // The scenario's controller block and its model's diagnosis preference.
  static MonitorSettings fromSpec(const golog::ControllerSpec& c, const ModelSpec& model);
};

class Monitor {
 public:
  // The library, goal and model are borrowed and must outlive the monitor.
  Monitor(const Domain& d, const golog::Library& lib, const golog::Goal& goal,
          const FailureModel& model, MonitorSettings settings);
  ~Monitor();

  // Runs the loop from the believed initial state. `after_task`, if set, is
  // called after each task's diagnosis (the bench reads the world's truth
  // there). A WorldFault ends the run with kSimFault; other exceptions pass.
  // The monitor remembers its choices by believed state, and its diagnoses
  // by state, actions and percepts, for this run and the next (memo.h):
  // runs of a Monte Carlo meet the same ones again and again.
  RunResult run(World& world, const State& initial,
                const std::function<void(const TaskRecord&)>& after_task = {}) const;

 private:
  // The borrowed library, goal and model, the settings, what the monitor
  // remembers, and the steps of the loop (monitor.cpp).
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pegaso::monitor
