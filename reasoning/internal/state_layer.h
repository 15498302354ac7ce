// One depth of the event tree with its histories merged: the distinct
// states reached after the same number of plan steps, and the expansion of
// a layer by one plan action. The dynamic programs of expected probability
// and diagnosis run on these.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "reasoning/belief.h"
#include "reasoning/failure_model.h"
#include "reasoning/internal/effects.h"
#include "reasoning/percept.h"

namespace pegaso {

// The distinct states of one layer, packed in 64-bit words in one buffer
// and found by an open-addressing hash table; numbered in order of arrival.
class StateLayer {
 public:
  StateLayer() = default;
  // An empty layer for states shaped like `shape` (same domain).
  explicit StateLayer(const State& shape) { reset(shape, 0); }

  // The index of s in this layer, adding it when it is new.
  int intern(const State& s);
  // The same for a state already packed in width() words (State::pack,
  // padding bytes 0).
  int internPacked(const uint64_t* key);
  int width() const { return width_; }
  const uint64_t* words(int i) const { return &words_[static_cast<size_t>(i) * width_]; }
  int size() const { return size_; }
  // Writes state i into *s, a state of the same domain (no allocation).
  void load(int i, State* s) const {
    s->unpack(reinterpret_cast<const int8_t*>(&words_[static_cast<size_t>(i) * width_]));
  }
  State state(int i) const;
  const State& shape() const { return shape_; }
  // Empties the layer for states shaped like `shape`, with room for about
  // `expected` states before it grows; keeps its memory.
  void reset(const State& shape, int expected);
  // The memory it holds, in bytes.
  size_t capacityBytes() const {
    return (words_.capacity() + table_.capacity() + key_.capacity()) * sizeof(uint64_t);
  }

 private:
  void rehash(size_t slots);
  State shape_;
  int width_ = 0;  // words per state
  int size_ = 0;
  std::vector<uint64_t> words_;  // size_ states, width_ words each
  // Per slot: the high 32 bits of the hash and 1 + the state's index; 0 when empty.
  std::vector<uint64_t> table_;
  std::vector<uint64_t> key_;  // the packed state being looked up
};

// A state packed as State::pack lays it out, with the accessors of the
// effects (effects.h), so that a successor is computed on its packed form.
struct PackedState {
  int8_t* bytes;
  int payloads;
  PlaceId support(int x) const { return bytes[x]; }
  int holding() const { return bytes[payloads]; }
  PlaceId ee() const { return bytes[payloads + 1]; }
  void setOn(int x, PlaceId y) { bytes[x] = static_cast<int8_t>(y); }
  void setHolding(int x) { bytes[payloads] = static_cast<int8_t>(x); }
  void setEE(PlaceId y) { bytes[payloads + 1] = static_cast<int8_t>(y); }
  int numPayloads() const { return payloads; }
};

// A payload that no step of plan[t..] can move (no grasp or moveTo of it;
// fall and shift follow only their failures) keeps its support to the end.
// So a state at depth t where such a payload contradicts the literals of a
// matcher (percepts, or a goal) has no leaf below it that agrees with
// them: the dynamic programs drop it, exactly.
class SettledFilter {
 public:
  SettledFilter(const Domain& d, const Plan& plan, const PerceptMatcher& literals)
      : literals_(literals), settled_(settledPayloads(d, plan)) {}
  // Per depth 0 .. plan.size(), the payloads no step from there can move.
  static std::vector<std::vector<int>> settledPayloads(const Domain& d, const Plan& plan) {
    std::vector<std::vector<int>> settled(plan.size() + 1);
    std::vector<char> moved(d.numPayloads(), 0);
    for (size_t t = plan.size() + 1; t-- > 0;) {
      if (t < plan.size() && plan[t].type != ActionType::kGoTo && d.isPayload(plan[t].x))
        moved[plan[t].x] = 1;
      for (int x = 0; x < d.numPayloads(); ++x)
        if (!moved[x]) settled[t].push_back(x);
    }
    return settled;
  }
  // Whether s (a State or a PackedState) at `depth` may still agree.
  template <class S>
  bool viable(const S& s, size_t depth) const {
    for (int x : settled_[depth])
      if (!literals_.allowsSupport(x, s.support(x))) return false;
    return true;
  }

 private:
  const PerceptMatcher& literals_;
  std::vector<std::vector<int>> settled_;  // per depth
};

// Every branch of executing a from every state of `from`, with P > 0, in
// node order and, within a node, in the tie order of its outcomes:
// onBranch(from node, outcome index, outcome, successor state).
template <class F>
void forEachBranch(const Domain& d, const FailureModel& m, const StateLayer& from, const Action& a,
                   F&& onBranch) {
  if (from.size() == 0) return;
  std::vector<Outcome> outs(FailureModel::maxOutcomes(d));
  State current = from.shape(), next = current;
  for (int i = 0; i < from.size(); ++i) {
    from.load(i, &current);
    const int n = m.outcomes(d, current, a, outs.data());
    for (int j = 0; j < n; ++j) {
      // A failure with no exogenous action changes nothing.
      if (!outs[j].success && outs[j].exogenous.type == ExogenousType::kNone) {
        onBranch(i, j, outs[j], current);
        continue;
      }
      next = current;
      applyOutcome(d, next, a, outs[j]);
      onBranch(i, j, outs[j], next);
    }
  }
}

// The next layer (*to, emptied first) after executing a from every state of
// `from`, keeping the successors for which keep(PackedState&, from node,
// outcome) holds (keep may rewrite a successor it keeps into an equivalent
// one, which is interned instead):
// onBranch(from node, outcome index, outcome, to node) for every kept
// branch, in the order of forEachBranch. Successors are computed on the
// packed form, without building a State each.
template <class Keep, class F>
void expandLayer(const Domain& d, const FailureModel& m, const StateLayer& from, const Action& a,
                 StateLayer* to, Keep&& keep, F&& onBranch) {
  // Room for 1.5 times as many states; the table grows if need be.
  to->reset(from.shape(), from.size() + from.size() / 2);
  if (from.size() == 0) return;
  std::vector<Outcome> outs(FailureModel::maxOutcomes(d));
  State current = from.shape();
  const int width = from.width();
  std::vector<uint64_t> key(width);
  PackedState packed{reinterpret_cast<int8_t*>(key.data()), current.numPayloads()};
  for (int i = 0; i < from.size(); ++i) {
    from.load(i, &current);
    const int n = m.outcomes(d, current, a, outs.data());
    const uint64_t* parent = from.words(i);
    for (int j = 0; j < n; ++j) {
      const Outcome& o = outs[j];
      std::copy(parent, parent + width, key.begin());
      if (o.success) progressEffect(d, packed, a);
      exogenousEffect(d, packed, o.exogenous);
      if (keep(packed, i, o)) onBranch(i, j, o, to->internPacked(key.data()));
    }
  }
}

// The same, keeping every successor.
template <class F>
void expandLayer(const Domain& d, const FailureModel& m, const StateLayer& from, const Action& a,
                 StateLayer* to, F&& onBranch) {
  expandLayer(
      d, m, from, a, to, [](const PackedState&, int, const Outcome&) { return true; }, onBranch);
}

}  // namespace pegaso
