// The percept vocabulary of docs/theory.md ("Perception and diagnosis"):
// Percept(isOn(x,y), pr), Percept(isHolding(x), pr), Percept(isEEAt(y), pr),
// Percept(isClear(y), pr), pr in {0, 1} or unknown, with a confidence.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reasoning/state.h"

namespace pegaso {

enum class PerceptKind : int8_t { kIsOn, kIsHolding, kIsEEAt, kIsClear };
enum class PerceptValue : int8_t { kFalse = 0, kTrue = 1, kUnknown = -1 };

struct Percept {
  PerceptKind kind = PerceptKind::kIsOn;
  PlaceId x = -1;  // isOn, isHolding: the payload
  PlaceId y = -1;  // isOn: the support; isEEAt, isClear: the place
  PerceptValue value = PerceptValue::kUnknown;
  double confidence = 1.0;  // how sure vision is, in [0, 1]; unused by the 0/1 likelihood

  // x a payload; y a payload, a landmark or ground.
  static Percept isOn(PlaceId x, PlaceId y, PerceptValue v, double confidence = 1.0);
  // x a payload.
  static Percept isHolding(PlaceId x, PerceptValue v, double confidence = 1.0);
  // y a payload, a landmark, l0 or lost.
  static Percept isEEAt(PlaceId y, PerceptValue v, double confidence = 1.0);
  // y a payload, a landmark or ground (always clear).
  static Percept isClear(PlaceId y, PerceptValue v, double confidence = 1.0);

  bool known() const { return value != PerceptValue::kUnknown; }
  bool operator==(const Percept&) const = default;
};

using Percepts = std::vector<Percept>;

// The atom alone: "isOn(p2,p1)", "isHolding(p1)", "isEEAt(l0)", "isClear(l3)".
std::string toString(const Domain& d, const Percept& p);
// Parses the atom (value and confidence are the caller's); throws InputError
// on an unknown predicate or object, a wrong arity or a wrong sort.
Percept parsePercept(const Domain& d, std::string_view atom, PerceptValue value,
                     double confidence = 1.0);

// Whether the percept's atom is true in s (its value is not looked at).
bool atomHolds(const Domain& d, const State& s, const Percept& p);
// Whether every known percept agrees with s: the 0/1 likelihood of docs/theory.md.
bool consistent(const Domain& d, const State& s, const Percepts& ps);
// The known percepts compiled into bit masks, to test many states fast;
// matches(s) == consistent(d, s, percepts).
class PerceptMatcher {
 public:
  PerceptMatcher(const Domain& d, const Percepts& ps);
  // S: a State, or any type with its support, holding, ee and numPayloads.
  template <class S>
  bool matches(const S& s) const;
  // Whether the percepts allow payload x on support y (kHeld: held).
  bool allowsSupport(int x, PlaceId y) const { return has(support_[x], y + 1); }

 private:
  using Mask = std::array<uint64_t, 2>;  // a set of values 0..127
  static void add(Mask& m, int v) { m[v >> 6] |= uint64_t{1} << (v & 63); }
  static void remove(Mask& m, int v) { m[v >> 6] &= ~(uint64_t{1} << (v & 63)); }
  static bool has(const Mask& m, int v) { return (m[v >> 6] >> (v & 63)) & 1; }
  bool never_ = false;         // a percept no state satisfies
  std::vector<Mask> support_;  // per payload: the allowed support + 1 (0: held)
  Mask holding_, ee_;          // allowed holding() + 1, allowed ee()
  Mask clear_{}, occupied_{};  // places that must be clear, must hold a payload
};

template <class S>
bool PerceptMatcher::matches(const S& s) const {
  if (never_ || !has(holding_, s.holding() + 1) || !has(ee_, s.ee())) return false;
  Mask occupied{};
  for (int x = 0; x < s.numPayloads(); ++x) {
    const int y = s.support(x);
    if (!has(support_[x], y + 1)) return false;
    if (y >= 0) add(occupied, y);
  }
  return (clear_[0] & occupied[0]) == 0 && (clear_[1] & occupied[1]) == 0 &&
         (occupied_[0] & ~occupied[0]) == 0 && (occupied_[1] & ~occupied[1]) == 0;
}

// The known percepts that contradict s: Mistaken(p) against a believed state.
Percepts mistaken(const Domain& d, const State& s, const Percepts& ps);

// Every percept a fully known state implies (value 0 or 1, confidence 1):
// isOn(x,y) for each payload x and each other payload, landmark or ground y;
// isHolding(x) for each payload; isEEAt(y) for each payload, landmark, l0
// and lost; isClear(y) for each payload and landmark.
Percepts perceptsOf(const Domain& d, const State& s);

// The one state the known percepts describe, when they fix every payload's
// support (or that it is held) and where the end effector is, and agree
// with it; else nullopt.
std::optional<State> stateFromPercepts(const Domain& d, const Percepts& ps);

}  // namespace pegaso
