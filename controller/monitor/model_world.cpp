#include "controller/monitor/model_world.h"

#include <chrono>

#include "reasoning/clock.h"

namespace pegaso::monitor {

ModelWorld::ModelWorld(const Domain& d, FailureModel injected, const State& initial, uint64_t seed)
    : domain_(d), injector_(d, std::move(injected), seed), state_(initial) {}

void ModelWorld::execute(const Action& a) {
  const auto t0 = Clock::now();
  const Outcome o = injector_.inject(state_, a);
  applyOutcome(domain_, state_, a, o);
  seconds_ += secondsSince(t0);
}

Observation ModelWorld::observe() { return {perceptsOf(domain_, state_), state_}; }

Truth ModelWorld::truth() const {
  Truth t;
  t.history = injector_.history();
  t.state = state_;
  t.seconds.physics = seconds_;
  return t;
}

}  // namespace pegaso::monitor
