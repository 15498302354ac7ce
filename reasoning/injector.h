// The failure injector: for each control action about to run, it samples
// the outcome <v,a> and nature's exogenous action from a failure model (the
// scenario's `injection`, its `model` by default) with the TRUE state for
// Could, from its own seeded stream, and records the true history in event
// notation. The probabilities are the reasoning library's own
// (FailureModel::outcomes), so the injected distribution is exactly the one
// docs/theory.md defines.
#pragma once

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "reasoning/event.h"
#include "reasoning/failure_model.h"

namespace pegaso {

class FailureInjector {
 public:
  FailureInjector(Domain d, FailureModel model, uint64_t seed);

  // Samples the outcome of a in the true state s (no record).
  Outcome sample(const State& s, const Action& a);
  // Appends the steps of an outcome of a (<v,a>, then the exogenous action
  // if any) to the true history.
  void record(const Action& a, const Outcome& o);
  // sample, then record.
  Outcome inject(const State& s, const Action& a);

  // The sampled event so far.
  const Event& history() const { return history_; }
  const Domain& domain() const { return domain_; }
  const FailureModel& model() const { return model_; }

 private:
  Domain domain_;
  FailureModel model_;
  std::mt19937_64 rng_;
  Event history_;
  std::vector<Outcome> outcomes_;
};

// One draw in [0, 1) from the raw 64-bit output: the same on every platform
// (std::uniform_real_distribution is not).
double uniform01(std::mt19937_64& rng);

// The outcome a uniform draw u in [0, 1) picks from outcomes (in their
// order, by cumulative probability).
const Outcome& pickOutcome(const std::vector<Outcome>& outcomes, double u);

// The central interval [lo, hi] of Binomial(n, p): each tail outside it
// holds at most (1 - mass) / 2. An injected count outside it (mass 0.99) is
// evidence that the injector does not follow its model.
std::pair<int, int> binomialInterval(int n, double p, double mass);

}  // namespace pegaso
