// The forward and backward passes of diagnosis (docs/theory.md,
// "Perception and diagnosis"): the distinct states of each depth that may
// lead to a leaf agreeing with the percepts, their mass and the branches
// between them, then those from which an agreeing leaf is reachable. The
// Viterbi (viterbi.h) runs over what they leave. Internal to diagnosis
// (reasoning/diagnosis.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "reasoning/belief.h"
#include "reasoning/failure_model.h"
#include "reasoning/internal/lumping.h"
#include "reasoning/internal/soft_bound.h"
#include "reasoning/internal/state_layer.h"
#include "reasoning/internal/viterbi.h"
#include "reasoning/percept.h"

namespace pegaso::viterbi {

// The forward pass of diagnosis: the distinct states of each depth, up to
// a permutation of their dead payloads (lumping.h), with their mass and the
// branches between them (the states themselves are not kept: a history is
// replayed from its outcome indices). States from which no leaf can agree
// with the percepts are dropped; of the last depth only the states that
// agree are kept.
struct Forward {
  StateLayer last;           // the agreeing states after the plan
  std::vector<double> mass;  // of each of them (of its class)
  // Per state of the last depth: whether some history reaching it was
  // relabeled on the way (else its mass is that of the state alone).
  std::vector<char> mixed;
  std::vector<char> drop;          // of the layer being expanded (soft_bound.h)
  std::vector<Entry> worlds;       // the initial worlds kept, as depth-0 prefixes
  std::vector<int> sizes;          // distinct states per depth
  std::vector<Transitions> moves;  // per step (the first plan.size() are this pass's)
  Probabilities probs;             // of the branches
  // The layer being built.
  StateLayer next;
  std::vector<double> next_mass;
  std::vector<char> next_mixed;
  size_t capacityBytes() const {
    size_t bytes = last.capacityBytes() + next.capacityBytes() +
                   (mass.capacity() + next_mass.capacity()) * sizeof(double) + mixed.capacity() +
                   next_mixed.capacity() + worlds.capacity() * sizeof(Entry);
    for (auto& mv : moves)
      bytes += mv.offsets.capacity() * sizeof(int) + mv.branches.capacity() * sizeof(Branch);
    return bytes;
  }
};

// Fills f for the plan from the belief's worlds (at least one): the
// percepts' hard literals in `matcher`, lumping the dead payloads from the
// first layer of lump_from states on, dropping states by `bound` if set.
void forwardPass(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                 const PerceptMatcher& matcher, const DeadPayloads& dead, int lump_from,
                 SoftBound* bound, Forward& f);

// The backward pass: the states from which an agreeing leaf is reachable
// (the states of the last depth with a positive likelihood). A useful state
// gets a number in its depth, the others -1; *useful counts them per depth.
void usefulStates(const Forward& f, const std::vector<double>& likelihood,
                  std::vector<std::vector<int32_t>>& slot_of, std::vector<int>* useful);

}  // namespace pegaso::viterbi
