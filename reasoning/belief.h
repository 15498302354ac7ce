// An initial belief: the prior P(W) over initial worlds (docs/theory.md,
// "Expected probability and safety").
#pragma once

#include <utility>
#include <vector>

#include "reasoning/state.h"

namespace pegaso {

// Weighted states whose probabilities sum to 1.
struct Belief {
  std::vector<std::pair<State, double>> worlds;
  // One known state, probability 1.
  static Belief known(const State& s);
  // Weights scaled to sum to 1; throws InputError on a negative weight or a
  // zero total.
  static Belief weighted(std::vector<std::pair<State, double>> worlds);
};

}  // namespace pegaso
