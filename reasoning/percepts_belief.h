// What vision alone says of the state (docs/theory.md, "Doubt"): the
// posterior over the valid states under a prior that weighs each alike,
// with no history behind it. P(s | percepts) is P(percepts | s) under the
// sensor model, normalised over the valid states: every payload in a tower
// on a landmark within its stack limit, alone on the ground or held, at
// most one held, nothing on a payload that is held or on the ground,
// nothing on a payload without a flat top, and the end effector anywhere
// but the ground. The most likely states are found by a branch and bound
// over the payloads' supports, never by listing the valid states.
#pragma once

#include <cstdint>

#include "reasoning/belief.h"
#include "reasoning/domain.h"
#include "reasoning/percept.h"
#include "reasoning/sensor_model.h"

namespace pegaso {

struct PerceptsBelief {
  // The kMaxBeliefStates most likely valid states, pruned as pruneBelief
  // prunes; empty when no valid state has a positive likelihood.
  Belief belief;
  // P(percepts | s) of its first state (0 when empty).
  double likelihood = 0;
  // A bound on the share of the posterior the belief leaves out: 1 minus
  // the kept states' likelihood over a bound on the sum over every valid
  // state (each payload's factors summed over the supports it may have,
  // times the end effector's summed, times the largest of the rest).
  double dropped = 0;
  // Whether the search ended within kPerceptsSearchNodes: the first state
  // is then the most likely valid state of all (else the best found).
  bool complete = true;
};

// The search's budget, in partial assignments visited.
constexpr int64_t kPerceptsSearchNodes = 1'000'000;

// The belief the known percepts support under `m` (unknown percepts are
// ignored). Under the exact model: the valid states that agree with every
// known percept, alike; the one state they fix, when they fix one.
PerceptsBelief perceptsBelief(const Domain& d, const SensorModel& m, const Percepts& ps);

}  // namespace pegaso
