// Expected probability and safety (docs/theory.md, "Expected probability and
// safety"): one forward dynamic program over the distinct states of the
// event tree, never leaf by leaf.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reasoning/belief.h"
#include "reasoning/failure_model.h"
#include "reasoning/percept.h"

namespace pegaso {

struct PlanEvaluation {
  double ep = 0;              // EP(G | plan)
  double expected_value = 0;  // E[value(sit(trans(e)))] over the leaves, when a value is given
  double leaves = 0;  // the number of leaves with P > 0 (a count, double to survive long plans)
};

// One forward DP pass over distinct states: EP of `goal`, and the
// expectation of `value` (when given) over the leaves.
PlanEvaluation evaluatePlan(const Domain& d, const FailureModel& m, const Belief& b,
                            const Plan& plan, const std::function<bool(const State&)>& goal,
                            const std::function<double(const State&)>& value = {});

// The memory a pass of `ep` may use for its tables of distinct states: a
// plan whose layers need more is answered "beyond the memory budget".
constexpr size_t kPassBudgetBytes = size_t{32} << 20;

// evaluatePlan, giving up (nullopt) as soon as the tables of distinct states
// hold more than `budget_bytes`, instead of growing without bound.
std::optional<PlanEvaluation> evaluatePlanWithin(const Domain& d, const FailureModel& m,
                                                 const Belief& b, const Plan& plan,
                                                 const std::function<bool(const State&)>& goal,
                                                 const std::function<double(const State&)>& value,
                                                 size_t budget_bytes);

// EP(G | plan) for a goal G that is a conjunction of fluent literals,
// written as percepts (isOn, isHolding, isEEAt, isClear with value 0 or 1;
// unknown ones are ignored): the number evaluatePlan gives for that goal,
// from a forward pass that drops every state in which a payload no later
// step moves contradicts a literal about its support (no leaf below it
// satisfies G). Only EP: no leaf count, no expected value.
double literalGoalProbability(const Domain& d, const FailureModel& m, const Belief& b,
                              const Plan& plan, const Percepts& goal);
// The same within a memory budget, as evaluatePlanWithin.
std::optional<double> literalGoalProbabilityWithin(const Domain& d, const FailureModel& m,
                                                   const Belief& b, const Plan& plan,
                                                   const Percepts& goal, size_t budget_bytes);
// The literals of idealGoal(d, ideal): the On atoms of the ideal outcome,
// and isHolding(x) true for the payload it holds, false for the others.
Percepts idealGoalLiterals(const Domain& d, const State& ideal);

// The distribution of sit(trans(e)) over the leaves: each distinct final
// state with its probability, in order of first arrival.
std::vector<std::pair<State, double>> finalStates(const Domain& d, const FailureModel& m,
                                                  const Belief& b, const Plan& plan);

// The state reached when every step succeeds (an impossible step is a
// forced failure: no effect).
State idealOutcome(const Domain& d, const State& s, const Plan& plan);

// The default goal of a plan: the On atoms and Holding of its ideal outcome
// (EEAt is not part of it).
std::function<bool(const State&)> idealGoal(const Domain& d, const State& ideal);

// On atoms (payload, support): a goal that holds when all of them do.
using OnAtoms = std::vector<std::pair<int, PlaceId>>;
std::function<bool(const State&)> onAtomsGoal(OnAtoms atoms);
// The On atoms of a state, by payload (held payloads have none).
OnAtoms onAtomsOf(const Domain& d, const State& s);
// The goal as a formula of the task language: "on(p1,l3) & on(p2,p1)", with
// "holding(x)" when the ideal outcome holds x ("true" when empty).
std::string goalText(const Domain& d, const OnAtoms& atoms, int holding = State::kNone);

// σ1 is at least as safe as σ2: EP(G1 | σ1) >= EP(G2 | σ2).
inline bool saferThan(const PlanEvaluation& a, const PlanEvaluation& b) { return a.ep >= b.ep; }

// The Bayes-optimal history accuracy of a plan from a belief: the sum over
// final states of the largest leaf probability reaching it, what a perfect
// diagnosis with perfect vision gets right on average. A history here is the
// pair (initial world, event).
double optimalHistoryAccuracy(const Domain& d, const FailureModel& m, const Belief& b,
                              const Plan& plan);

}  // namespace pegaso
