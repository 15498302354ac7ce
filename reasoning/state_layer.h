// One depth of the event tree with its histories merged: the distinct
// states reached after the same number of plan steps, and the expansion of
// a layer by one plan action. The dynamic programs of expected probability
// and diagnosis run on these.
#pragma once

#include <unordered_map>
#include <vector>

#include "reasoning/belief.h"
#include "reasoning/failure_model.h"

namespace pegaso {

class StateLayer {
 public:
  // The index of s in this layer, adding a copy when it is new.
  int intern(const State& s) {
    auto [it, added] = index_.try_emplace(s, static_cast<int>(states_.size()));
    if (added) states_.push_back(&it->first);
    return it->second;
  }
  const State& state(int i) const { return *states_[i]; }
  int size() const { return static_cast<int>(states_.size()); }

 private:
  std::unordered_map<State, int, StateHash> index_;
  std::vector<const State*> states_;  // keys of index_, stable
};

// Layer 0: the worlds of the belief with P(W) > 0. Calls
// onWorld(world index, node index) for each.
template <class F>
StateLayer initialLayer(const Belief& b, F&& onWorld) {
  StateLayer layer;
  for (int w = 0; w < static_cast<int>(b.worlds.size()); ++w)
    if (b.worlds[w].second > 0) onWorld(w, layer.intern(b.worlds[w].first));
  return layer;
}

// The next layer after executing a from every state of `from`. Calls
// onBranch(from node, outcome index, outcome, to node) for every branch with
// P > 0, in node order and, within a node, in the tie order of its outcomes.
template <class F>
StateLayer expandLayer(const Domain& d, const FailureModel& m, const StateLayer& from,
                       const Action& a, F&& onBranch) {
  StateLayer to;
  std::vector<Outcome> outs;
  State scratch;
  for (int i = 0; i < from.size(); ++i) {
    m.outcomes(d, from.state(i), a, &outs);
    for (int j = 0; j < static_cast<int>(outs.size()); ++j) {
      scratch = from.state(i);
      applyOutcome(d, scratch, a, outs[j]);
      onBranch(i, j, outs[j], to.intern(scratch));
    }
  }
  return to;
}

}  // namespace pegaso
