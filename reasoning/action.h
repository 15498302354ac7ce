// Control actions of the robot (docs/theory.md, "Control actions"): their Poss,
// their ideal effects, and the text form "goTo(p1); grasp(p1); moveTo(p1,l3)".
#pragma once

#include <string>
#include <string_view>

#include "reasoning/action_types.h"
#include "reasoning/state.h"

namespace pegaso {

const char* actionTypeName(ActionType t);
std::string toString(const Domain& d, const Action& a);  // "moveTo(p1,l3)"
std::string toString(const Domain& d, const Plan& p);    // "goTo(p1); grasp(p1)"

// Parses one action or a ';'-separated plan; throws InputError on an unknown
// action or object, a wrong arity or a wrong sort of argument.
Action parseAction(const Domain& d, std::string_view text);
Plan parsePlan(const Domain& d, std::string_view text);

// Poss(a, s).
bool poss(const Domain& d, const State& s, const Action& a);
// The successor state when a succeeds (a must be possible).
State progress(const Domain& d, const State& s, const Action& a);
// The same, in place: s becomes the successor state.
void progressInPlace(const Domain& d, State& s, const Action& a);

}  // namespace pegaso
