// Acting in the MuJoCo world: the local planner (controller/) plugged into
// the world (sim/), with failure injection and the truth check. The planner
// plans the executor's own motions (sim::ArmMotion).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "bench/physics/action_report.h"
#include "controller/monitor/truth.h"
#include "controller/planner/planner.h"
#include "controller/planner/sim_world.h"
#include "reasoning/event.h"
#include "reasoning/injector.h"
#include "sim/executor.h"
#include "sim/world.h"

namespace pegaso::physics {

// The watch: a payload whose centre moved more than kWatchDistance (m), or
// that turned more than kWatchAngle (rad), during an action whose outcome
// names it nowhere (the grasped or moved payload, the fallen or shifted one)
// is a realisation mismatch, whatever the state read from physics says.
constexpr double kWatchDistance = 0.004;
constexpr double kWatchAngle = 4 * M_PI / 180;

// A payload body's pose in the world frame.
struct PayloadPose {
  std::array<double, 3> position{};
  std::array<double, 4> quat{1, 0, 0, 0};
  double distance(const PayloadPose& o) const;
  double angle(const PayloadPose& o) const;  // of the rotation between the two (rad)
};

// Every payload's pose now (Domain order).
std::vector<PayloadPose> payloadPoses(const sim::World& w);
// The payloads an outcome of a may move: a's payload unless a is a goTo or
// its failure is forced, and the payload of a fall or shift.
std::vector<int> explainedMovers(const Action& a, const Outcome& o);
// The payloads that moved from `before` to `after` beyond the watch's
// tolerance, but for `explained`.
std::vector<int> unexplainedMoves(const std::vector<PayloadPose>& before,
                                  const std::vector<PayloadPose>& after,
                                  const std::vector<int>& explained);

// Executes control actions in a world with injected failures. The world
// must be at rest in its initial state; the Actor borrows it.
class Actor {
 public:
  // Injects the scenario's `injection` model (its `model` by default).
  Actor(const Scenario& s, sim::World& w, uint64_t seed);
  Actor(const Scenario& s, sim::World& w, uint64_t seed, FailureModel injected);

  // Samples a's outcome in the true state, realises it, checks the truth.
  ActionReport execute(const Action& a);
  // Realises the given outcome instead of a sampled one (tests); the
  // outcome is recorded in the true history as if it had been sampled.
  ActionReport realise(const Action& a, const Outcome& o);

  const Event& history() const { return injector_.history(); }
  const std::vector<monitor::Mismatch>& mismatches() const { return mismatches_; }
  const State& initial() const { return initial_; }
  planner::Planner& planner() { return planner_; }
  sim::World& world() { return world_; }

 private:
  ActionReport run(const Action& a, const Outcome& o, const State& before);
  // Tracks motions, adding their steps to r.
  void track(const std::vector<sim::ArmMotion>& motions, ActionReport& r);
  // Moves the end effector to no place (a slip, or after its payload went).
  void goLost(const State& now, ActionReport& r);

  sim::World& world_;
  Domain domain_;
  planner::Planner planner_;
  FailureInjector injector_;
  std::mt19937_64 rng_;  // the realisation's own stream
  uint64_t seed_;
  State initial_;
  std::vector<monitor::Mismatch> mismatches_;
};

}  // namespace pegaso::physics
