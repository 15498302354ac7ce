#include "controller/monitor/monitor.h"

#include <chrono>
#include <utility>

namespace pegaso::controller {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The chosen instance's rivals: the unsafe ones (refused) and the safe ones
// it outranked (beaten), each best first.
void splitRivals(const TaskChoice& c, const TaskInstance* chosen, TaskRecord& r) {
  for (const TaskInstance& i : c.instances) {
    if (&i == chosen) continue;
    (i.safe ? r.beaten : r.refused).push_back(i);
  }
}

// The payloads in a bad position (on the ground) in s.
int badPositions(const Domain& d, const State& s) {
  int n = 0;
  for (int x = 0; x < d.numPayloads(); ++x) n += s.badPosition(d, x);
  return n;
}

// Recovery first: while a payload is in a bad position, the best safe
// instance that brings one out of it (recover, or a task that takes it
// straight to its goal place); otherwise, or when none does, the best safe
// instance.
const TaskInstance* pick(const Domain& d, const TaskChoice& c, const State& believed) {
  const int bad = badPositions(d, believed);
  if (bad > 0)
    for (const TaskInstance& i : c.instances)
      if (i.safe && badPositions(d, i.ideal) < bad) return &i;
  return c.chosen();
}

}  // namespace

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::kGoal:
      return "goal";
    case StopReason::kNoTask:
      return "no_task";
    case StopReason::kNoSafeTask:
      return "no_safe_task";
    case StopReason::kMaxTasks:
      return "max_tasks";
    case StopReason::kSimFault:
      return "sim_fault";
  }
  return "?";
}

const char* beliefSourceName(BeliefSource b) {
  switch (b) {
    case BeliefSource::kExplained:
      return "explained";
    case BeliefSource::kPerceived:
      return "perceived";
    case BeliefSource::kExpected:
      return "expected";
  }
  return "?";
}

StageSeconds& StageSeconds::operator+=(const StageSeconds& o) {
  physics += o.physics;
  planning += o.planning;
  render += o.render;
  vision += o.vision;
  reasoning += o.reasoning;
  return *this;
}

MonitorSettings MonitorSettings::fromSpec(const ControllerSpec& c, const ModelSpec& model) {
  MonitorSettings s;
  s.choice = TaskChoiceSettings::fromSpec(c);
  s.max_tasks = c.max_tasks;
  s.preference = parsePreference(model.preference);
  return s;
}

Monitor::Monitor(const Domain& d, const golog::Library& lib, const golog::Goal& goal,
                 const FailureModel& model, MonitorSettings settings)
    : domain_(d), lib_(lib), goal_(goal), model_(model), settings_(std::move(settings)) {}

RunResult Monitor::run(World& world, const State& initial,
                       const std::function<void(const TaskRecord&)>& after_task) const {
  RunResult out;
  State believed = initial;
  for (;;) {
    if (goal_.holds(believed)) {
      out.stop = StopReason::kGoal;
      break;
    }
    if (static_cast<int>(out.tasks.size()) >= settings_.max_tasks) {
      out.stop = StopReason::kMaxTasks;
      break;
    }
    auto t0 = std::chrono::steady_clock::now();
    const Belief belief = Belief::known(believed);
    TaskChoice choice = chooseTask(lib_, goal_, model_, belief, settings_.choice);
    double reasoning = secondsSince(t0);
    const TaskInstance* chosen = pick(domain_, choice, believed);
    if (!chosen) {
      out.stop = choice.instances.empty() ? StopReason::kNoTask : StopReason::kNoSafeTask;
      out.refused = std::move(choice.instances);
      out.reasoning_seconds += reasoning;
      break;
    }
    TaskRecord r;
    r.index = static_cast<int>(out.tasks.size());
    r.chosen = *chosen;
    splitRivals(choice, chosen, r);
    r.believed_before = believed;
    try {
      for (const Action& a : r.chosen.trace) world.execute(a);
      r.observation = world.observe();
    } catch (const WorldFault& e) {
      out.stop = StopReason::kSimFault;
      out.fault = e.what();
      out.reasoning_seconds += reasoning;
      break;
    }
    t0 = std::chrono::steady_clock::now();
    r.diagnosis = diagnose(domain_, model_, belief, r.chosen.trace, r.observation.percepts,
                           settings_.preference, settings_.k_alternatives);
    reasoning += secondsSince(t0);
    if (r.diagnosis.consistent) {
      r.belief_source = BeliefSource::kExplained;
      believed = r.diagnosis.state;
    } else if (r.diagnosis.perceived) {
      r.belief_source = BeliefSource::kPerceived;
      believed = *r.diagnosis.perceived;
    } else {
      r.belief_source = BeliefSource::kExpected;
      believed = r.chosen.ideal;
    }
    r.believed_after = believed;
    r.reasoning_seconds = reasoning;
    out.reasoning_seconds += reasoning;
    out.tasks.push_back(std::move(r));
    if (after_task) after_task(out.tasks.back());
  }
  out.final_believed = believed;
  return out;
}

}  // namespace pegaso::controller
