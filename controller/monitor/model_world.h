// The model world: the theory's own loop, with no simulator. Each action's
// outcome is sampled by the failure injector (reasoning/injector.h) from a
// failure model (the scenario's `injection`) in the true state, the true
// state is progressed by it, and observing perceives the true state exactly
// (every atom of perceptsOf, confidence 1). The domain is borrowed.
#pragma once

#include <cstdint>

#include "controller/monitor/world.h"
#include "reasoning/domain.h"
#include "reasoning/failure_model.h"
#include "reasoning/injector.h"

namespace pegaso::monitor {

class ModelWorld : public World {
 public:
  ModelWorld(const Domain& d, FailureModel injected, const State& initial, uint64_t seed);
  void execute(const Action& a) override;
  Observation observe() override;
  Truth truth() const override;

 private:
  const Domain& domain_;
  FailureInjector injector_;
  State state_;
  double seconds_ = 0;  // sampling and progressing: the model world's "physics"
};

}  // namespace pegaso::monitor
