// The Actor: injection, physical realisation of each outcome, truth check.
#include <chrono>

#include "bench/physics/acting.h"
#include "reasoning/clock.h"
#include "sim/realise.h"

namespace pegaso::physics {

namespace {

// Distance kept beyond the edges of every place's band when slipping (m).
constexpr double kLostMargin = 0.02;

}  // namespace

Actor::Actor(const Scenario& s, sim::World& w, uint64_t seed)
    : Actor(s, w, seed, FailureModel::fromSpec(Domain::fromScenario(s), s.injected())) {}

Actor::Actor(const Scenario& s, sim::World& w, uint64_t seed, FailureModel injected)
    : world_(w),
      domain_(Domain::fromScenario(s)),
      planner_(w.model(), s, planner::plannerOptionsFor(w)),
      injector_(domain_, std::move(injected), seed),
      rng_(seed ^ 0x9e3779b97f4a7c15ull),
      seed_(seed),
      initial_(w.trueState()) {}

ActionReport Actor::execute(const Action& a) {
  const State before = world_.trueState();
  const Outcome o = injector_.sample(before, a);
  return run(a, o, before);
}

ActionReport Actor::realise(const Action& a, const Outcome& o) {
  return run(a, o, world_.trueState());
}

void Actor::track(const std::vector<sim::ArmMotion>& motions, ActionReport& r) {
  for (const auto& m : motions) r.physics_steps += sim::track(world_, m).steps;
}

void Actor::goLost(const State& now, ActionReport& r) {
  auto t0 = Clock::now();
  auto path = planner_.findLostPath(now, planner::planningScene(world_), kLostMargin, rng_);
  r.planner_seconds += secondsSince(t0);
  if (!path) {
    r.planned = false;
    return;
  }
  track(path->motions, r);
}

ActionReport Actor::run(const Action& a, const Outcome& o, const State& before) {
  const auto t0 = Clock::now();
  ActionReport r;
  r.action = a;
  r.outcome = o;
  injector_.record(a, o);
  const std::vector<PayloadPose> poses = payloadPoses(world_);
  // The control action: done, or stopped short and undone; a forced failure does nothing.
  if (!o.forced) {
    auto tp = Clock::now();
    auto path = planner_.findPath(a, before, planner::planningScene(world_));
    r.planner_seconds += secondsSince(tp);
    if (!path) {
      r.planned = false;
    } else if (o.success) {
      track(path->motions, r);
    } else {
      // A failed grasp goes down and up without engaging; goTo and moveTo
      // turn back somewhere along their way.
      const double fraction = a.type == ActionType::kGrasp ? 1.0 : 0.3 + 0.4 * uniform01(rng_);
      track(
          {planner::stopShortAndReturn(path->motions.front(), fraction, planner_.options().timing)},
          r);
    }
  }
  r.control_steps = r.physics_steps;
  // Nature's action.
  State after = before;
  if (o.success) progressInPlace(domain_, after, a);
  const Exogenous& e = o.exogenous;
  if (e.type == ExogenousType::kSlip) goLost(after, r);
  if (e.type == ExogenousType::kFall) r.physics_steps += sim::realiseFall(world_, e.x, rng_);
  if (e.type == ExogenousType::kShift) r.physics_steps += sim::realiseShift(world_, e.x, e.y);
  if ((e.type == ExogenousType::kFall || e.type == ExogenousType::kShift) && after.ee() == e.x) {
    applyExogenous(domain_, after, e);
    goLost(after, r);
  }
  // The truth check.
  r.expected = stateAfter(domain_, initial_, history());
  r.physical = world_.trueState();
  r.moved = unexplainedMoves(poses, payloadPoses(world_), explainedMovers(a, o));
  r.sim_seconds = r.physics_steps * world_.timestep();
  r.wall_seconds = secondsSince(t0);
  if (r.mismatch()) {
    int index = 0;
    for (const Step& s : history()) index += s.control;
    std::vector<std::string> moved;
    for (int x : r.moved) moved.push_back(domain_.name(x));
    mismatches_.push_back({index - 1, toString(domain_, a), r.expected, r.physical, seed_, moved});
  }
  return r;
}

}  // namespace pegaso::physics
