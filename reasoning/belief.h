// A belief: the prior P(W) over initial worlds (docs/theory.md,
// "Expected probability and safety"), and the posterior over the states
// after a diagnosis, pruned, that the monitor carries to the next task
// (docs/theory.md, "The closed loop").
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
  bool operator==(const Belief&) const = default;
};

// The mass a pruned belief may drop for being negligible, and the most
// states it keeps.
constexpr double kBeliefNegligible = 1e-9;
constexpr int kMaxBeliefStates = 16;

// A belief pruned from weighted states (positive weights, each state once):
// the most probable first (`first`, when its weight is within a relative
// 1e-9 of the largest, ahead of every other; then by weight, ties in the
// given order), the least probable dropped while their total is at most
// kBeliefNegligible of the whole, then all but the kMaxBeliefStates most
// probable, the rest scaled to sum to 1. `dropped` gets the share of the
// whole left out.
struct PrunedBelief {
  Belief belief;
  double dropped = 0;
};
PrunedBelief pruneBelief(std::vector<std::pair<State, double>> states,
                         const State* first = nullptr);

}  // namespace pegaso
