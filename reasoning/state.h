// The state of the express-pallet world: On, Holding, EEAt, and what
// derives from them (docs/theory.md, "Fluents").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "reasoning/domain.h"

namespace pegaso {

// The state as towers, by name: the exchange form of docs/scenario-format.md ("States").
struct Towers {
  std::vector<std::pair<std::string, std::vector<std::string>>> towers;  // landmark, bottom first
  std::vector<std::string> ground;
  std::string holding;  // empty: holding nothing
  std::string ee = "l0";
  bool operator==(const Towers&) const = default;
};

class State {
 public:
  static constexpr int8_t kHeld = -1;
  static constexpr int8_t kNone = -1;

  State() = default;
  // Every payload on ground, nothing held, EE at l0: fill in with the setters.
  explicit State(const Domain& d);
  // Throws InputError when the towers name unknown objects, a payload twice
  // or not at all, or a support that is not a landmark.
  static State fromTowers(const Domain& d, const Towers& t);
  // The initial state of a scenario: its towers and ground payloads, the arm
  // at l0 holding nothing. Throws InputError as fromTowers does.
  static State initial(const Domain& d, const Scenario& s);
  Towers toTowers(const Domain& d) const;
  // {"towers": {...}, "ground": [...], "holding": null, "ee": "l0"}
  std::string toString(const Domain& d) const;

  // Fluents. `support(x)` is x's support place, or kHeld.
  PlaceId support(int x) const { return on_[x]; }
  bool on(int x, PlaceId y) const { return on_[x] == y; }
  int holding() const { return holding_; }  // payload, or kNone
  PlaceId ee() const { return ee_; }

  // Derived fluents.
  bool clear(PlaceId y) const;  // y a payload or landmark (ground is always clear: callers)
  PlaceId bottom(const Domain& d, int x) const;  // landmark or ground under x; kHeld if held
  bool onPallet(const Domain& d, int x) const { return d.isLandmark(bottom(d, x)); }
  bool badPosition(const Domain& d, int x) const { return on_[x] == d.ground(); }

  void setOn(int x, PlaceId y) { on_[x] = static_cast<int8_t>(y); }
  void setHolding(int x) { holding_ = static_cast<int8_t>(x); }
  void setEE(PlaceId y) { ee_ = static_cast<int8_t>(y); }

  int numPayloads() const { return static_cast<int>(on_.size()); }
  // The packed form for tables of states: each payload's support, then
  // holding and ee (packedSize() bytes). unpack needs a state of the same
  // domain and does not allocate.
  int packedSize() const { return numPayloads() + 2; }
  void pack(int8_t* out) const;
  void unpack(const int8_t* in);
  bool operator==(const State&) const = default;
  auto operator<=>(const State&) const = default;
  size_t hash() const;

 private:
  std::vector<int8_t> on_;
  int8_t holding_ = kNone;
  int8_t ee_ = 0;
};

struct StateHash {
  size_t operator()(const State& s) const { return s.hash(); }
};

}  // namespace pegaso
