// The actions as values: the robot's control actions and plans, and
// nature's exogenous actions (docs/theory.md, "Control actions" and
// "Exogenous actions"). What they do is in action.h and event.h.
#pragma once

#include <cstdint>
#include <vector>

#include "reasoning/state.h"

namespace pegaso {

enum class ActionType { kGoTo, kGrasp, kMoveTo };

struct Action {
  ActionType type = ActionType::kGoTo;
  PlaceId x = 0;   // goTo: the place; grasp, moveTo: the payload
  PlaceId y = -1;  // moveTo: the destination; else -1
  static Action goTo(PlaceId y) { return {ActionType::kGoTo, y, -1}; }
  static Action grasp(PlaceId x) { return {ActionType::kGrasp, x, -1}; }
  static Action moveTo(PlaceId x, PlaceId y) { return {ActionType::kMoveTo, x, y}; }
  bool operator==(const Action&) const = default;
  auto operator<=>(const Action&) const = default;
};

using Plan = std::vector<Action>;

// Nature's actions, in the tie order of docs/theory.md (kNone: no exogenous
// action; it never appears in an event, only in an Outcome).
enum class ExogenousType : int8_t { kNone, kSlip, kFall, kShift };

struct Exogenous {
  ExogenousType type = ExogenousType::kNone;
  PlaceId x = -1;  // fall, shift: the payload
  PlaceId y = -1;  // shift: the landmark
  static Exogenous none() { return {}; }
  static Exogenous slip() { return {ExogenousType::kSlip, -1, -1}; }
  static Exogenous fall(PlaceId x) { return {ExogenousType::kFall, x, -1}; }
  static Exogenous shift(PlaceId x, PlaceId l) { return {ExogenousType::kShift, x, l}; }
  bool operator==(const Exogenous&) const = default;
};

}  // namespace pegaso
