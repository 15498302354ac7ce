#include "reasoning/percept.h"

#include "reasoning/error.h"
#include "reasoning/term.h"

namespace pegaso {

Percept Percept::isOn(PlaceId x, PlaceId y, PerceptValue v, double confidence) {
  return {PerceptKind::kIsOn, x, y, v, confidence};
}
Percept Percept::isHolding(PlaceId x, PerceptValue v, double confidence) {
  return {PerceptKind::kIsHolding, x, -1, v, confidence};
}
Percept Percept::isEEAt(PlaceId y, PerceptValue v, double confidence) {
  return {PerceptKind::kIsEEAt, -1, y, v, confidence};
}
Percept Percept::isClear(PlaceId y, PerceptValue v, double confidence) {
  return {PerceptKind::kIsClear, -1, y, v, confidence};
}

std::string toString(const Domain& d, const Percept& p) {
  switch (p.kind) {
    case PerceptKind::kIsOn:
      return "isOn(" + d.name(p.x) + "," + d.name(p.y) + ")";
    case PerceptKind::kIsHolding:
      return "isHolding(" + d.name(p.x) + ")";
    case PerceptKind::kIsEEAt:
      return "isEEAt(" + d.name(p.y) + ")";
    case PerceptKind::kIsClear:
      return "isClear(" + d.name(p.y) + ")";
  }
  return "";
}

Percept parsePercept(const Domain& d, std::string_view atom, PerceptValue value,
                     double confidence) {
  const std::string what = "percept '" + std::string(trimBlanks(atom)) + "'";
  Term t = parseTerm(atom, what);
  auto arity = [&](size_t n) {
    if (t.args.size() != n)
      throw InputError(what + ": " + t.name + " takes " + std::to_string(n) + " argument" +
                       (n == 1 ? "" : "s"));
  };
  auto arg = [&](size_t i, bool ok_payload, bool ok_land, bool ok_ground, bool ok_ee,
                 const char* sort) {
    PlaceId p = resolveName(d, t.args[i], what);
    bool ok = (ok_payload && d.isPayload(p)) || (ok_land && d.isLandmark(p)) ||
              (ok_ground && p == d.ground()) || (ok_ee && (p == d.l0() || p == d.lost()));
    if (!ok) throw InputError(what + ": '" + t.args[i] + "' is not " + sort);
    return p;
  };
  if (t.name == "isOn") {
    arity(2);
    PlaceId x = arg(0, true, false, false, false, "a payload");
    PlaceId y = arg(1, true, true, true, false, "a payload, a landmark or ground");
    return Percept::isOn(x, y, value, confidence);
  }
  if (t.name == "isHolding") {
    arity(1);
    return Percept::isHolding(arg(0, true, false, false, false, "a payload"), value, confidence);
  }
  if (t.name == "isEEAt") {
    arity(1);
    return Percept::isEEAt(arg(0, true, true, false, true, "a payload, a landmark, l0 or lost"),
                           value, confidence);
  }
  if (t.name == "isClear") {
    arity(1);
    return Percept::isClear(arg(0, true, true, true, false, "a payload, a landmark or ground"),
                            value, confidence);
  }
  throw InputError(what + ": unknown percept '" + t.name + "' (isOn, isHolding, isEEAt, isClear)");
}

bool atomHolds(const Domain& d, const State& s, const Percept& p) {
  switch (p.kind) {
    case PerceptKind::kIsOn:
      return s.support(p.x) == p.y;
    case PerceptKind::kIsHolding:
      return s.holding() == p.x;
    case PerceptKind::kIsEEAt:
      return s.ee() == p.y;
    case PerceptKind::kIsClear:
      return p.y == d.ground() || s.clear(p.y);
  }
  return false;
}

bool consistent(const Domain& d, const State& s, const Percepts& ps) {
  for (auto& p : ps)
    if (p.known() && atomHolds(d, s, p) != (p.value == PerceptValue::kTrue)) return false;
  return true;
}

PerceptMatcher::PerceptMatcher(const Domain& d, const Percepts& ps) {
  const Mask all{~uint64_t{0}, ~uint64_t{0}};
  support_.assign(d.numPayloads(), all);
  holding_ = ee_ = all;
  for (auto& p : ps) {
    if (!p.known()) continue;
    const bool yes = p.value == PerceptValue::kTrue;
    switch (p.kind) {
      case PerceptKind::kIsOn: {
        Mask only{};
        add(only, p.y + 1);
        if (yes) {
          support_[p.x][0] &= only[0];
          support_[p.x][1] &= only[1];
        } else {
          remove(support_[p.x], p.y + 1);
        }
        break;
      }
      case PerceptKind::kIsHolding: {
        Mask only{};
        add(only, p.x + 1);
        if (yes) {
          holding_[0] &= only[0];
          holding_[1] &= only[1];
        } else {
          remove(holding_, p.x + 1);
        }
        break;
      }
      case PerceptKind::kIsEEAt: {
        Mask only{};
        add(only, p.y);
        if (yes) {
          ee_[0] &= only[0];
          ee_[1] &= only[1];
        } else {
          remove(ee_, p.y);
        }
        break;
      }
      case PerceptKind::kIsClear:
        if (p.y == d.ground())
          never_ = never_ || !yes;  // ground is always clear
        else
          add(yes ? clear_ : occupied_, p.y);
        break;
    }
  }
}

Percepts mistaken(const Domain& d, const State& s, const Percepts& ps) {
  Percepts out;
  for (auto& p : ps)
    if (p.known() && atomHolds(d, s, p) != (p.value == PerceptValue::kTrue)) out.push_back(p);
  return out;
}

Percepts perceptsOf(const Domain& d, const State& s) {
  Percepts out;
  auto add = [&](Percept p) {
    p.value = atomHolds(d, s, p) ? PerceptValue::kTrue : PerceptValue::kFalse;
    out.push_back(p);
  };
  const PerceptValue u = PerceptValue::kUnknown;
  for (int x = 0; x < d.numPayloads(); ++x) {
    for (PlaceId y = 0; y < d.l0(); ++y)
      if (y != x) add(Percept::isOn(x, y, u));
    add(Percept::isOn(x, d.ground(), u));
  }
  for (int x = 0; x < d.numPayloads(); ++x) add(Percept::isHolding(x, u));
  for (PlaceId y = 0; y <= d.l0(); ++y) add(Percept::isEEAt(y, u));
  add(Percept::isEEAt(d.lost(), u));
  for (PlaceId y = 0; y < d.l0(); ++y) add(Percept::isClear(y, u));
  return out;
}

std::optional<State> stateFromPercepts(const Domain& d, const Percepts& ps) {
  State s(d);
  std::vector<int> fixed(d.numPayloads(), 0);
  int ee_fixed = 0;
  for (auto& p : ps) {
    if (p.value != PerceptValue::kTrue) continue;
    if (p.kind == PerceptKind::kIsOn) {
      s.setOn(p.x, p.y);
      ++fixed[p.x];
    } else if (p.kind == PerceptKind::kIsHolding) {
      s.setOn(p.x, State::kHeld);
      s.setHolding(p.x);
      ++fixed[p.x];
    } else if (p.kind == PerceptKind::kIsEEAt) {
      s.setEE(p.y);
      ++ee_fixed;
    }
  }
  if (ee_fixed != 1) return std::nullopt;
  int held = 0;
  for (int x = 0; x < d.numPayloads(); ++x) {
    if (fixed[x] != 1) return std::nullopt;
    if (s.support(x) == State::kHeld) {
      ++held;
      continue;
    }
    // No cycle: every tower stands on a landmark or on ground.
    PlaceId b = s.bottom(d, x);
    if (!d.isLandmark(b) && b != d.ground()) return std::nullopt;
    for (int z = x + 1; z < d.numPayloads(); ++z)
      if (s.support(z) == s.support(x) && s.support(x) != d.ground()) return std::nullopt;
  }
  if (held > 1 || !consistent(d, s, ps)) return std::nullopt;
  return s;
}

}  // namespace pegaso
