#include "bench/mc/trial.h"

#include <chrono>
#include <cmath>
#include <tuple>
#include <utility>

#include "bench/mc/score.h"
#include "bench/mc/tally.h"
#include "reasoning/clock.h"
#include "reasoning/expected_probability.h"

namespace pegaso::mc {
namespace {

using monitor::Truth;

void addTallies(Tallies& to, const Tallies& from) {
  for (int k = 0; k < kKinds; ++k) to[k] += from[k];
}

// {payload: [x, y, z, qw, qx, qy, qz]}, each number rounded to 1e-6: a
// micrometre, and a few microradians of turn.
nlohmann::json posesJson(const Domain& d, const std::vector<std::array<double, 7>>& poses) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t x = 0; x < poses.size(); ++x) {
    auto& pose = j[d.name(static_cast<PlaceId>(x))] = nlohmann::json::array();
    for (double v : poses[x]) pose.push_back(std::round(v * 1e6) / 1e6);
  }
  return j;
}

// The world's stages between two truths.
void addStages(RunSeconds& to, const monitor::StageSeconds& now,
               const monitor::StageSeconds& before) {
  to += now - before;
}

}  // namespace

Trial::Trial(const ScenarioFile& s, WorldFactory factory)
    : loop_(s, std::move(factory)), monitor_(loop_.monitor()) {}

std::pair<double, double> Trial::optimal(const monitor::TaskRecord& t) const {
  const Belief belief = Belief::known(t.believed_before);
  const double optimal = optimalHistoryAccuracy(loop_.d, loop_.model, belief, t.chosen.trace);
  // What a diagnoser that knew the true model would get: the injection
  // model as the prior and in the diagnosis (docs/design.md, "Monte Carlo").
  return {optimal, loop_.injects_model
                       ? optimal
                       : optimalHistoryAccuracy(loop_.d, loop_.injection, belief, t.chosen.trace)};
}

TaskResult Trial::score(const monitor::TaskRecord& t, const Truth& before, const Truth& now) const {
  const TaskScore scored = scoreTask(t, before, now);
  TaskResult r;
  r.task = t.chosen.task;
  r.ep = t.chosen.ep;
  r.true_history = toStrings(loop_.d, scored.truth);
  if (t.diagnosis.consistent) r.diagnosed_history = toStrings(loop_.d, t.diagnosis.best.event);
  r.history_correct = scored.history_correct;
  r.state_correct = scored.state_correct;
  r.ideal_reached = idealGoal(loop_.d, t.chosen.ideal)(now.state);
  std::tie(r.optimal, r.optimal_true) =
      *optimal_.get(PlanKey{t.believed_before, t.chosen.trace, {}}, [&] { return optimal(t); });
  r.mismatches = static_cast<int>(now.mismatches.size() - before.mismatches.size());
  if (monitor::lookedAgain(t)) r.looks = static_cast<int>(t.looks.size());
  if (t.belief_after.worlds.size() > 1) r.belief = beliefJson(loop_.d, t);
  return r;
}

// The closed loop of one run into r; throws what the world or monitor throws.
void Trial::runLoop(RunRecord& r, uint64_t seed) const {
  const std::unique_ptr<monitor::World> world = loop_.world(seed);
  const Truth start = world->truth();
  Truth before = start;
  const monitor::RunResult result =
      monitor_.run(*world, loop_.initial, [&](const monitor::TaskRecord& t) {
        Truth now = world->truth();
        r.tasks.push_back(score(t, before, now));
        // Kept should the run throw later; the normal end sets both in full.
        r.seconds.reasoning += t.reasoning_seconds;
        r.mismatches += r.tasks.back().mismatches;
        addTallies(r.injected, tallyInjected(loop_.d, loop_.injection, before.state,
                                             stepsFrom(now.history, before.history.size())));
        before = std::move(now);
      });
  const Truth final = world->truth();
  // A fault ends a task midway: its steps so far follow the last whole task's.
  addTallies(r.injected, tallyInjected(loop_.d, loop_.injection, before.state,
                                       stepsFrom(final.history, before.history.size())));
  r.goal_reached = result.stop == monitor::StopReason::kGoal;
  r.goal_true = loop_.goal.holds(final.state);
  r.stop_reason = monitor::stopReasonName(result.stop);
  if (result.stop == monitor::StopReason::kSimFault) r.sim_fault = result.fault;
  r.mismatches = static_cast<int>(final.mismatches.size() - start.mismatches.size());
  if (!final.poses.empty()) r.final_poses = posesJson(loop_.d, final.poses);
  r.seconds.reasoning = result.reasoning_seconds;  // the tasks' and the last choice's
  addStages(r.seconds, final.seconds, start.seconds);
}

RunRecord Trial::run(int64_t index, uint64_t seed) const {
  const auto t0 = Clock::now();
  RunRecord r;
  r.run = index;
  r.seed = seed;
  try {
    runLoop(r, seed);
  } catch (const std::exception& e) {
    r.goal_reached = r.goal_true = false;
    r.stop_reason = monitor::stopReasonName(monitor::StopReason::kSimFault);
    r.sim_fault = e.what();
  }
  r.seconds.total = secondsSince(t0);
  return r;
}

}  // namespace pegaso::mc
