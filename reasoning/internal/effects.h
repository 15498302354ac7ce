// The successor-state effects of control and exogenous actions
// (docs/theory.md), written once for any state-like type S with support(x),
// holding(), ee() and setOn, setHolding, setEE: the State itself, or a
// packed view of it in the tables of the dynamic programs.
#pragma once

#include "reasoning/action_types.h"
#include "reasoning/domain.h"
#include "reasoning/state.h"

namespace pegaso {

// The ideal effect of a control action (the action must be possible).
template <class S>
void progressEffect(const Domain& d, S& s, const Action& a) {
  (void)d;
  switch (a.type) {
    case ActionType::kGoTo:
      s.setEE(a.x);
      return;
    case ActionType::kGrasp:
      s.setOn(a.x, State::kHeld);
      s.setHolding(a.x);
      return;
    case ActionType::kMoveTo:
      s.setOn(a.x, a.y);
      s.setHolding(State::kNone);
      s.setEE(a.x);
      return;
  }
}

// The effect of an exogenous action: slip loses the end effector (a held
// payload stays held); fall and shift displace x, release it if held, and
// lose the end effector if it was at x.
template <class S>
void exogenousEffect(const Domain& d, S& s, const Exogenous& e) {
  auto displace = [&](PlaceId to) {
    s.setOn(e.x, to);
    if (s.holding() == e.x) s.setHolding(State::kNone);
    if (s.ee() == e.x) s.setEE(d.lost());
  };
  switch (e.type) {
    case ExogenousType::kNone:
      return;
    case ExogenousType::kSlip:
      s.setEE(d.lost());
      return;
    case ExogenousType::kFall:
      displace(d.ground());
      return;
    case ExogenousType::kShift:
      displace(e.y);
      return;
  }
}

}  // namespace pegaso
