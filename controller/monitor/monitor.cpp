#include "controller/monitor/monitor.h"

#include <cstddef>
#include <memory>
#include <utility>

#include "controller/golog/task_choice_memo.h"
#include "reasoning/belief.h"
#include "reasoning/clock.h"
#include "reasoning/expected_probability.h"
#include "reasoning/memo.h"

namespace pegaso::monitor {
namespace {

// The chosen instance's rivals: the unsafe ones (refused) and the safe ones
// it outranked (beaten), each best first.
void splitRivals(const golog::TaskChoice& c, const golog::TaskInstance* chosen, TaskRecord& r) {
  for (const golog::TaskInstance& i : c.instances) {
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

}  // namespace

const golog::TaskInstance* pickTask(const Domain& d, const golog::TaskChoice& c,
                                    const State& believed) {
  const int bad = badPositions(d, believed);
  if (bad > 0)
    for (const golog::TaskInstance& i : c.instances)
      if (i.safe && i.keeps_goal && badPositions(d, i.ideal) < bad) return &i;
  for (const golog::TaskInstance& i : c.instances)
    if (i.safe && i.toward_goal) return &i;
  return c.chosen();
}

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
    case BeliefSource::kDoubted:
      return "doubted";
  }
  return "?";
}

bool lookedAgain(const TaskRecord& r) {
  for (const Look& l : r.looks)
    if (l.number > 1) return true;
  return false;
}

MonitorSettings MonitorSettings::fromSpec(const golog::ControllerSpec& c, const ModelSpec& model) {
  MonitorSettings s;
  s.choice = golog::TaskChoiceSettings::fromSpec(c);
  s.max_tasks = c.max_tasks;
  s.preference = parsePreference(model.preference);
  s.observe_each_action = c.observe == "after_action";
  s.look_again_below = c.look_again_below;
  s.max_looks = c.max_looks;
  s.doubt_ratio = c.doubt_ratio;
  return s;
}

class Monitor::Impl {
 public:
  Impl(const Domain& d, const golog::Library& lib, const golog::Goal& goal,
       const FailureModel& model, MonitorSettings settings);

  RunResult run(World& world, const State& initial,
                const std::function<void(const TaskRecord&)>& after_task) const;

 private:
  // Executes r's trace from the belief and looks (r.executed, observation,
  // looks, diagnosis).
  void actAndLook(World& world, const Belief& belief, TaskRecord& r) const;
  // Looks after `since` from `from` and diagnoses, looking again while the
  // settings ask for it (r.observation, looks, reasoning_seconds).
  Diagnosis lookAndDiagnose(World& world, const Belief& from, Plan since, TaskRecord& r) const;
  // Whether to look again after `looks` looks at one point gave g.
  bool lookAgain(const Diagnosis& g, int looks) const;
  // Whether vision alone supports the percepts of all looks at this point
  // (`seen`) far better than g's explained state (r.vision, r.doubted).
  void judge(const Diagnosis& g, const Percepts& seen, TaskRecord& r) const;
  // The diagnosis of k's percepts after its plan from its belief, remembered.
  Diagnosis diagnoseFrom(const BeliefPlanKey& k) const;
  // The belief after r (r.belief_source, belief_dropped).
  Belief believe(TaskRecord& r) const;

  const Domain& domain_;
  const golog::Library& lib_;
  const golog::Goal& goal_;
  const FailureModel& model_;
  MonitorSettings settings_;
  bool exact_sensor_;
  // What the monitor remembers, each for this many keys at most.
  static constexpr size_t kRemembered = 4096;
  mutable golog::TaskChoiceMemo choices_;
  mutable Memo<BeliefPlanKey, Diagnosis, BeliefPlanKeyHash> diagnoses_;
};

Monitor::Monitor(const Domain& d, const golog::Library& lib, const golog::Goal& goal,
                 const FailureModel& model, MonitorSettings settings)
    : impl_(std::make_unique<Impl>(d, lib, goal, model, std::move(settings))) {}

Monitor::~Monitor() = default;

RunResult Monitor::run(World& world, const State& initial,
                       const std::function<void(const TaskRecord&)>& after_task) const {
  return impl_->run(world, initial, after_task);
}

Monitor::Impl::Impl(const Domain& d, const golog::Library& lib, const golog::Goal& goal,
                    const FailureModel& model, MonitorSettings settings)
    : domain_(d),
      lib_(lib),
      goal_(goal),
      model_(model),
      settings_(std::move(settings)),
      exact_sensor_(settings_.sensor.isExact()),
      choices_(lib, goal, model, settings_.choice),
      diagnoses_(kRemembered) {}

// Every step of the explained event a success, and no exogenous action.
bool ideal(const Diagnosis& g) {
  if (!g.consistent) return false;
  for (const Step& step : g.best.event)
    if (!step.control || !step.success) return false;
  return true;
}

void Monitor::Impl::actAndLook(World& world, const Belief& belief, TaskRecord& r) const {
  const Plan& trace = r.chosen.trace;
  // Each look explains the actions since the last one, from the posterior
  // the last one left; the task's explanation is their chain.
  Belief from = belief;
  size_t first = 0;
  Event chain;
  double p = 1;
  for (size_t i = 0; i < trace.size(); ++i) {
    world.execute(trace[i]);
    r.executed = static_cast<int>(i + 1);
    const bool last = i + 1 == trace.size();
    if (!last && !settings_.observe_each_action) continue;
    r.diagnosis =
        lookAndDiagnose(world, from, Plan(trace.begin() + first, trace.begin() + i + 1), r);
    if (!r.diagnosis.consistent || r.doubted) break;
    chain.insert(chain.end(), r.diagnosis.best.event.begin(), r.diagnosis.best.event.end());
    p *= r.diagnosis.best.probability;
    r.diagnosis.best.event = chain;
    r.diagnosis.best.probability = p;
    from = r.diagnosis.posterior;
    first = i + 1;
    // Looking after each action: what it sees is not the ideal progress,
    // so the rest of the trace is given up.
    if (!last && !ideal(r.diagnosis)) break;
  }
}

Diagnosis Monitor::Impl::lookAndDiagnose(World& world, const Belief& from, Plan since,
                                         TaskRecord& r) const {
  BeliefPlanKey key{from, std::move(since), {}};
  for (int n = 1;; ++n) {
    r.observation = world.observe();
    const Percepts& seen = r.observation.percepts;
    key.percepts.insert(key.percepts.end(), seen.begin(), seen.end());
    const auto t0 = Clock::now();
    Diagnosis g = diagnoseFrom(key);
    r.reasoning_seconds += secondsSince(t0);
    // Looks that disagree past explaining: believe what the last one
    // fixes, as after a single unexplained look.
    if (!g.consistent && n > 1) g.perceived = stateFromPercepts(domain_, seen);
    r.looks.push_back({r.observation, r.executed, n, g.consistent,
                       g.consistent ? g.state_posterior : 0, g.state});
    if (lookAgain(g, n)) continue;
    const auto t1 = Clock::now();
    judge(g, key.percepts, r);
    r.reasoning_seconds += secondsSince(t1);
    return g;
  }
}

void Monitor::Impl::judge(const Diagnosis& g, const Percepts& seen, TaskRecord& r) const {
  r.vision = {};
  r.doubted = false;
  if (!g.consistent || exact_sensor_ || !(settings_.doubt_ratio > 0)) return;
  r.vision = perceptsBelief(domain_, settings_.sensor, seen);
  const double explained = perceptLikelihood(domain_, settings_.sensor, g.state, seen);
  r.doubted =
      !r.vision.belief.worlds.empty() && r.vision.likelihood > settings_.doubt_ratio * explained;
}

// An unexplained diagnosis is not looked at again: every leaf has
// likelihood 0 under the looks so far, and a product with more looks'
// likelihoods stays 0 (docs/design.md, "The second look").
bool Monitor::Impl::lookAgain(const Diagnosis& g, int looks) const {
  return g.consistent && looks < settings_.max_looks &&
         g.state_posterior < settings_.look_again_below;
}

Diagnosis Monitor::Impl::diagnoseFrom(const BeliefPlanKey& k) const {
  return *diagnoses_.get(k, [&] {
    return diagnose(domain_, model_, k.from, k.plan, k.percepts, settings_.sensor,
                    settings_.preference, settings_.k_alternatives, true);
  });
}

Belief Monitor::Impl::believe(TaskRecord& r) const {
  if (r.diagnosis.consistent && !r.doubted) {
    r.belief_source = BeliefSource::kExplained;
    r.belief_dropped = r.diagnosis.posterior_dropped;
    return r.diagnosis.posterior;
  }
  if (r.doubted) {
    r.belief_source = BeliefSource::kDoubted;
    r.belief_dropped = r.vision.dropped;
    return r.vision.belief;
  }
  if (r.diagnosis.perceived) {
    r.belief_source = BeliefSource::kPerceived;
    return Belief::known(*r.diagnosis.perceived);
  }
  r.belief_source = BeliefSource::kExpected;
  return Belief::known(
      r.executed == static_cast<int>(r.chosen.trace.size())
          ? r.chosen.ideal
          : idealOutcome(domain_, r.believed_before,
                         Plan(r.chosen.trace.begin(), r.chosen.trace.begin() + r.executed)));
}

RunResult Monitor::Impl::run(World& world, const State& initial,
                             const std::function<void(const TaskRecord&)>& after_task) const {
  RunResult out;
  Belief belief = Belief::known(initial);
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
    const auto t0 = Clock::now();
    const std::shared_ptr<const golog::TaskChoice> choice = choices_.choose(belief);
    const golog::TaskInstance* chosen = pickTask(domain_, *choice, believed);
    TaskRecord r;
    r.reasoning_seconds = secondsSince(t0);
    out.reasoning_seconds += r.reasoning_seconds;
    if (!chosen) {
      out.stop = choice->instances.empty() ? StopReason::kNoTask : StopReason::kNoSafeTask;
      out.refused = choice->instances;
      break;
    }
    r.index = static_cast<int>(out.tasks.size());
    r.chosen = *chosen;
    splitRivals(*choice, chosen, r);
    r.believed_before = believed;
    const double choosing = r.reasoning_seconds;
    try {
      actAndLook(world, belief, r);
    } catch (const WorldFault& e) {
      out.stop = StopReason::kSimFault;
      out.fault = e.what();
      out.reasoning_seconds += r.reasoning_seconds - choosing;
      break;
    }
    out.reasoning_seconds += r.reasoning_seconds - choosing;
    belief = r.belief_after = believe(r);
    believed = r.believed_after = golog::believedState(belief);
    out.tasks.push_back(std::move(r));
    if (after_task) after_task(out.tasks.back());
  }
  out.final_believed = believed;
  return out;
}

}  // namespace pegaso::monitor
