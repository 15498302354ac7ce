// The failure model of docs/theory.md: the success probability of each control
// action and nature's exogenous actions after a genuine failure. Executing
// `a` in a state has a small set of outcomes (v, exogenous) with their
// probabilities: the branches of the event tree below one node.
#pragma once

#include <array>
#include <vector>

#include "reasoning/event.h"
#include "reasoning/scenario.h"

namespace pegaso {

// One branch: the control outcome v and the exogenous action that follows
// (kNone for none), with P(<v,a>, exogenous | state).
struct Outcome {
  bool success = true;
  bool forced = false;  // a failure because Poss(a) did not hold
  Exogenous exogenous;
  double p = 1;
};

class FailureModel {
 public:
  FailureModel() = default;
  // Resolves the per-object success overrides against the domain. Throws
  // InputError on an unknown object, a probability outside [0, 1] or an
  // exogenous row whose masses sum above 1.
  static FailureModel fromSpec(const Domain& d, const ModelSpec& spec);

  // p_a: the success probability of a when it is possible.
  double successProbability(const Action& a) const { return success_[index(a.type)][a.x]; }
  // P(<1,a> | e) in state s: p_a when Poss(a, s), else 0.
  double successProbability(const Domain& d, const State& s, const Action& a) const;

  // The outcomes of executing a in s with P > 0, in the tie order of
  // docs/theory.md (success, failure then none, slip, fall, shift by landmark
  // name). Their probabilities sum to 1. Writes into *out (cleared first).
  void outcomes(const Domain& d, const State& s, const Action& a, std::vector<Outcome>* out) const;
  std::vector<Outcome> outcomes(const Domain& d, const State& s, const Action& a) const;
  // The same into out[0 .. n), returning n; out has room for maxOutcomes(d).
  int outcomes(const Domain& d, const State& s, const Action& a, Outcome* out) const;
  static int maxOutcomes(const Domain& d) { return 3 + d.numLandmarks(); }

  // Rows of the exogenous table (docs/theory.md), for reports.
  double fallAfterGrasp() const { return fall_grasp_; }
  double shiftAfterGrasp() const { return shift_grasp_; }
  double fallAfterMoveTo() const { return fall_move_; }
  double slipAfterMoveTo() const { return slip_move_; }
  double slipAfterGoTo() const { return slip_goto_; }

 private:
  static int index(ActionType t) { return static_cast<int>(t); }
  std::array<std::vector<double>, 3> success_;  // per action type, per first argument
  double fall_grasp_ = 0.6, shift_grasp_ = 0.1, fall_move_ = 0.4, slip_move_ = 0.2,
         slip_goto_ = 0.3;
  std::vector<PlaceId> landmarks_by_name_;  // the order of shift's branches
};

// The state after an outcome of a in s: a's effect when it succeeded, then
// the exogenous action's (in place).
void applyOutcome(const Domain& d, State& s, const Action& a, const Outcome& o);

// Could(step, e) where the event e has reached state s. For an exogenous
// step, `after` is the control step it follows: it must be a genuine failure
// and the row must be possible (docs/theory.md's table).
// A failure is always possible (forced when Poss does not hold).
bool could(const Domain& d, const State& s, const Step& step, const Step* after = nullptr);

// P(next | e) for an event e from s0: for a control step <v,a>, P(<1,a> | e)
// or its complement; for an exogenous step, its row's mass when e ends with
// a genuine failure whose row allows it, else 0. ("none" after a genuine
// failure has the rest of the mass: 1 minus the rows that apply.)
double stepProbability(const Domain& d, const FailureModel& m, const State& s0, const Event& e,
                       const Step& next);

// P(e) of a complete event e from s0 (a leaf: each control step followed by
// at most one exogenous step, "none" where there is none). 0 when e is no
// leaf with positive probability.
double leafProbability(const Domain& d, const FailureModel& m, const State& s0, const Event& e);

// The plan whose execution e records (its control actions, in order).
Plan planOf(const Event& e);

}  // namespace pegaso
