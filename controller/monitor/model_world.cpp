#include "controller/monitor/model_world.h"

#include <chrono>

namespace pegaso::controller {

ModelWorld::ModelWorld(const Domain& d, FailureModel injected, const State& initial, uint64_t seed)
    : domain_(d), injector_(d, std::move(injected), seed), state_(initial) {}

void ModelWorld::execute(const Action& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const Outcome o = injector_.inject(state_, a);
  applyOutcome(domain_, state_, a, o);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Observation ModelWorld::observe() { return {perceptsOf(domain_, state_), state_}; }

Truth ModelWorld::truth() const {
  Truth t;
  t.history = injector_.history();
  t.state = state_;
  t.seconds.physics = seconds_;
  return t;
}

}  // namespace pegaso::controller
