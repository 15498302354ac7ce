// Events of the stochastic action theory (docs/theory.md, "Stochastic actions and
// the event tree"): steps <v,a> and exogenous actions (action_types.h), events,
// trans and sit, in the paper's notation "<1,goTo(p1)>", "<0,grasp(p1)>",
// "fall(p1)", "shift(p2,l3)", "slip".
#pragma once

#include <compare>
#include <string>
#include <string_view>
#include <vector>

#include "reasoning/action.h"

namespace pegaso {

// The effect of an exogenous action, in place (docs/theory.md, "Exogenous actions").
void applyExogenous(const Domain& d, State& s, const Exogenous& e);

// One step of an event: a control step <v,a> or an exogenous action.
struct Step {
  bool control = true;
  bool success = true;  // v, for a control step
  Action action;        // for a control step
  Exogenous exogenous;  // for an exogenous step
  static Step ok(const Action& a) { return {true, true, a, {}}; }
  static Step failed(const Action& a) { return {true, false, a, {}}; }
  static Step nature(const Exogenous& e) { return {false, true, {}, e}; }
  bool operator==(const Step&) const = default;
};

// A sequence of steps from E0.
using Event = std::vector<Step>;

std::string toString(const Domain& d, const Exogenous& e);  // "shift(p2,l3)"
std::string toString(const Domain& d, const Step& s);       // "<0,grasp(p1)>"
std::vector<std::string> toStrings(const Domain& d, const Event& e);
// Steps joined by "; ".
std::string toString(const Domain& d, const Event& e);

// Throws InputError on text that is not a step of this domain.
Step parseStep(const Domain& d, std::string_view text);
Event parseEvent(const Domain& d, const std::vector<std::string>& steps);
// Steps separated by ';'.
Event parseEvent(const Domain& d, std::string_view text);

// trans(e): e without its failed control steps.
Event trans(const Event& e);
// The number of exogenous steps, and of failed control steps, of e.
int exogenousCount(const Event& e);
int failureCount(const Event& e);

// A situation: an initial state and the history of actions done in it
// (successful control actions and exogenous actions).
struct Situation {
  State initial;
  Event history;
  // The state the history reaches; failed control steps, if any, do nothing.
  State state(const Domain& d) const;
};

// sit(trans(e)) from the initial state s0.
Situation explainedSituation(const State& s0, const Event& e);

// The state of sit(trans(e)) from s0: successes and exogenous actions take
// effect, failed actions have none. A success must be possible (not checked).
State stateAfter(const Domain& d, const State& s0, const Event& e);

// The deterministic tie order of docs/theory.md on steps and events: compare step
// by step; a control step before an exogenous one ("none" before any
// exogenous action); success before failure; slip, fall, shift; arguments by
// name. Events that agree on their common prefix: the shorter first.
std::strong_ordering compareSteps(const Domain& d, const Step& a, const Step& b);
std::strong_ordering compareTieOrder(const Domain& d, const Event& a, const Event& b);

}  // namespace pegaso
