// Diagnosis (docs/theory.md, "Perception and diagnosis"): the preferred leaf of
// the event tree that explains the percepts, by a Viterbi pass over the
// distinct states of each depth (the preference as a lexicographic additive
// cost, back-pointers to recover the history), never leaf by leaf.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reasoning/belief.h"
#include "reasoning/failure_model.h"
#include "reasoning/percept.h"
#include "reasoning/preference.h"
#include "reasoning/sensor_model.h"

namespace pegaso {

// A consistent leaf: an initial world and an event of the plan from it.
struct Explanation {
  int world = 0;  // index in the belief
  Event event;    // the leaf w, failed steps included
  // P(W) * P(w), times P(percepts | its state) under a sensor model
  double probability = 0;
  double posterior = 0;  // probability / P(percepts)
};

struct Diagnosis {
  // False when no leaf agrees with the percepts (unexplained: the
  // completeness assumption was broken).
  bool consistent = false;
  Explanation best;            // the preferred consistent leaf
  Situation explained;         // sit(trans(best.event)) from its world
  State state;                 // the state of the explained situation
  double state_posterior = 0;  // P(state | percepts)
  double evidence = 0;         // P(percepts): the mass of the consistent leaves (by likelihood)
  // The k most probable consistent leaves other than `best`, in the order
  // of `map`.
  std::vector<Explanation> alternatives;
  // Under soft percepts and `map`: the bound on the weight of the leaves
  // below the states dropped as negligible (soft_bound.h), at most 1e-13
  // of the evidence; 0 when none were.
  double dropped = 0;
  // When unexplained: the state the percepts describe, if they fix one
  // (the belief is reset to it).
  std::optional<State> perceived;
  // When consistent and asked for: the posterior over the states after the
  // plan, pruned (pruneBelief, the explained state first when it ties with
  // the most probable), and the share of P(percepts) it leaves out: what
  // the pruning dropped plus `dropped` over the evidence.
  Belief posterior;
  double posterior_dropped = 0;
};

// At most this many alternatives are kept (each costs a Viterbi entry per state).
constexpr int kMaxAlternatives = 64;

// Unknown percepts are ignored; a leaf is consistent when every known
// percept agrees with its state (likelihood 0/1). k_alternatives is
// clamped to [0, kMaxAlternatives].
Diagnosis diagnose(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                   const Percepts& percepts, Preference preference = Preference::kMap,
                   int k_alternatives = 0);

// The same under a sensor model (sensor_model.h): the preference's
// probability is P(W) * P(w) * P(percepts | sit(trans(w))), the posteriors
// and the evidence weigh each leaf by that likelihood, and an observation is
// unexplained when no leaf has a positive one. The likelihood enters once
// per final state. With SensorModel::exact() this is the 0/1 diagnosis,
// bit for bit. With `posterior`, the result has the posterior over the
// states after the plan (a pass of its own when a lumped state of the last
// depth merged relabeled histories).
Diagnosis diagnose(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                   const Percepts& percepts, const SensorModel& sensor,
                   Preference preference = Preference::kMap, int k_alternatives = 0,
                   bool posterior = false);

// diagnose lumps (lumping.h) from the first layer of this many states or more (smaller
// ones gain too little to pay for the walks).
constexpr int kLumpFromStates = 1024;

// diagnose, lumping from the first layer of at least lump_from states (0:
// from the initial worlds on), dropping negligible states under soft
// percepts unless drop_states is false, with the posterior if asked: for
// the tests, which need the lumped passes on trees small enough to
// enumerate, and the full pass.
Diagnosis diagnoseLumping(const Domain& d, const FailureModel& m, const Belief& b, const Plan& plan,
                          const Percepts& percepts, Preference preference, int k_alternatives,
                          int lump_from, const SensorModel& sensor = SensorModel::exact(),
                          bool drop_states = true, bool posterior = false);

}  // namespace pegaso
