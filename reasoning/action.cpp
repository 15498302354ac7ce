#include "reasoning/action.h"

#include "reasoning/error.h"
#include "reasoning/internal/effects.h"
#include "reasoning/term.h"

namespace pegaso {

const char* actionTypeName(ActionType t) {
  switch (t) {
    case ActionType::kGoTo:
      return "goTo";
    case ActionType::kGrasp:
      return "grasp";
    case ActionType::kMoveTo:
      return "moveTo";
  }
  return "goTo";
}

std::string toString(const Domain& d, const Action& a) {
  std::string s = std::string(actionTypeName(a.type)) + "(" + d.name(a.x);
  if (a.type == ActionType::kMoveTo) s += "," + d.name(a.y);
  return s + ")";
}

std::string toString(const Domain& d, const Plan& p) {
  std::string s;
  for (size_t i = 0; i < p.size(); ++i) s += (i ? "; " : "") + toString(d, p[i]);
  return s;
}

Action parseAction(const Domain& d, std::string_view text) {
  const std::string what = "action '" + std::string(trimBlanks(text)) + "'";
  Term t = parseTerm(text, what);
  auto arity = [&](size_t n) {
    if (t.args.size() != n)
      throw InputError(what + ": " + t.name + " takes " + std::to_string(n) + " argument" +
                       (n == 1 ? "" : "s") + ", not " + std::to_string(t.args.size()));
  };
  auto arg = [&](size_t i) { return resolveName(d, t.args[i], what); };
  auto sortError = [&](size_t i, const char* sort) {
    return InputError(what + ": '" + t.args[i] + "' is not " + sort);
  };
  if (t.name == "goTo") {
    arity(1);
    PlaceId y = arg(0);
    if (!d.isPayload(y) && !d.isLandmark(y) && y != d.l0())
      throw sortError(0, "a payload, a landmark or l0");
    return Action::goTo(y);
  }
  if (t.name == "grasp") {
    arity(1);
    PlaceId x = arg(0);
    if (!d.isPayload(x)) throw sortError(0, "a payload");
    return Action::grasp(x);
  }
  if (t.name == "moveTo") {
    arity(2);
    PlaceId x = arg(0), y = arg(1);
    if (!d.isPayload(x)) throw sortError(0, "a payload");
    if (!d.isPayload(y) && !d.isLandmark(y)) throw sortError(1, "a payload or a landmark");
    return Action::moveTo(x, y);
  }
  throw InputError(what + ": unknown action '" + t.name + "' (goTo, grasp, moveTo)");
}

Plan parsePlan(const Domain& d, std::string_view text) {
  Plan plan;
  auto steps = splitTrimmed(text, ';');
  for (size_t i = 0; i < steps.size(); ++i) {
    if (steps[i].empty())
      throw InputError("plan: step " + std::to_string(i + 1) + " is empty in '" +
                       std::string(trimBlanks(text)) + "'");
    try {
      plan.push_back(parseAction(d, steps[i]));
    } catch (const InputError& e) {
      throw InputError("plan step " + std::to_string(i + 1) + ": " + e.message());
    }
  }
  return plan;
}

namespace {

// Whether x put on y (a landmark, or a payload on the pallet) makes a stack
// the arm builds there.
bool stackFits(const Domain& d, const State& s, int x, PlaceId y) {
  double stack = d.height(x);
  PlaceId p = y;
  for (int guard = 0; d.isPayload(p) && guard <= d.numPayloads(); ++guard) {
    stack += d.height(p);
    p = s.support(p);
  }
  return d.stackFits(p, stack);
}

}  // namespace

bool poss(const Domain& d, const State& s, const Action& a) {
  const bool empty_hand = s.holding() == State::kNone;
  switch (a.type) {
    case ActionType::kGoTo:
      // A payload under another, or a landmark with a tower on it, cannot be
      // reached (docs/theory.md, "Control actions").
      if (!empty_hand) return false;
      if (a.x == d.l0()) return true;
      return (d.isPayload(a.x) || d.isLandmark(a.x)) && s.clear(a.x);
    case ActionType::kGrasp:
      return empty_hand && d.isPayload(a.x) && s.ee() == a.x && s.clear(a.x);
    case ActionType::kMoveTo:
      if (!d.isPayload(a.x) || s.holding() != a.x || a.y == a.x) return false;
      if (!d.isLandmark(a.y) && !(d.isPayload(a.y) && s.onPallet(d, a.y))) return false;
      // Nothing rests on a sphere or an ellipsoid, and no stack grows past
      // what the arm builds where it stands.
      if (!d.flatTop(a.y) || !s.clear(a.y)) return false;
      return stackFits(d, s, a.x, a.y);
  }
  return false;
}

void progressInPlace(const Domain& d, State& s, const Action& a) { progressEffect(d, s, a); }

State progress(const Domain& d, const State& s, const Action& a) {
  State next = s;
  progressInPlace(d, next, a);
  return next;
}

}  // namespace pegaso
