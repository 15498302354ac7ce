// The Viterbi table of diagnosis (docs/theory.md, "Perception and
// diagnosis"): the branches of the forward pass in compact form, and the
// best prefixes per distinct state of each depth under a preference.
// Internal to diagnosis (reasoning/diagnosis.cpp and forward_pass.h).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "reasoning/preference.h"

namespace pegaso::viterbi {

// A surviving history prefix of one depth: its cost (P, exogenous and
// failed counts) and where it comes from. A depth keeps its prefixes in the
// tie order, so an index there is a rank.
struct Entry {
  double p = 0;
  int32_t parent = 0;  // index in the previous depth; the world at depth 0
  int32_t node = 0;    // its state in the layer
  int16_t exo = 0, fail = 0;
  int16_t outcome = 0;  // the outcome index of this step
};

// One branch of the layer being expanded, in 8 bytes (the transitions of
// every depth are kept until the Viterbi: their memory is much of the cost).
struct Branch {
  int32_t to;
  uint16_t p;  // its probability, an index in Probabilities
  int8_t outcome;
  bool fail : 1, exo : 1;
};

// The branches of one layer: those of node i are offsets[i] .. offsets[i+1].
struct Transitions {
  std::vector<int> offsets;
  std::vector<Branch> branches;
};

// The distinct probabilities of the outcomes of a plan: for each success
// probability of an action (at most 3 per place) a handful (success,
// failure without or with each row, a shift's share for each number of
// clear landmarks), below the 65536 an index can tell apart.
struct Probabilities {
  std::vector<double> values;
  // The index last given to the outcome of each index: the same one, most
  // of the time, for the nodes of one step.
  std::array<uint16_t, 128> last{};  // outcome indices are below 3 + 125 landmarks
  void clear() {
    values.clear();
    last.fill(0);
  }
  uint16_t index(double p, int outcome) {
    uint16_t& hint = last[outcome];
    if (hint < values.size() && values[hint] == p) return hint;
    for (size_t i = values.size(); i-- > 0;)
      if (values[i] == p) return hint = static_cast<uint16_t>(i);
    values.push_back(p);
    return hint = static_cast<uint16_t>(values.size() - 1);
  }
};

inline bool sameP(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

// Whether a costs strictly less than b under the preference (equal costs
// are decided by the tie order, elsewhere).
inline bool better(Preference pref, const Entry& a, const Entry& b) {
  const bool same_p = sameP(a.p, b.p);
  if (pref == Preference::kMap && !same_p) return a.p > b.p;
  if (a.exo != b.exo) return a.exo < b.exo;
  if (a.fail != b.fail) return a.fail < b.fail;
  return pref == Preference::kPaper && !same_p && a.p > b.p;
}

// The Viterbi table of one preference: per depth, up to `capacity` best
// prefixes per distinct state, in the tie order. Extending the prefixes of
// a depth in rank order, each by its outcomes in their tie order, makes the
// candidates arrive in the tie order of the next depth (the tie order is
// lexicographic, and the prefixes of one depth are distinct sequences), so
// a candidate only displaces an earlier one when it costs strictly less.
class Track {
 public:
  // Empties the table for a new pass, keeping its memory.
  void reset(Preference pref, int capacity) {
    pref_ = pref;
    cap_ = capacity;
    used_ = 0;
  }

  // A depth of `nodes` useful states (numbered 0 .. nodes-1 in `slot_of`).
  void begin(int nodes) {
    slots_.resize(static_cast<size_t>(nodes) * cap_);
    ids_.resize(slots_.size());
    counts_.assign(nodes, 0);
    candidates_ = 0;
  }
  // Offers a prefix ending in the useful state numbered c.
  void offer(const Entry& e, int c) {
    const size_t base = static_cast<size_t>(c) * cap_;
    const int id = candidates_++;
    int n = counts_[c], at = n;
    while (at > 0 && better(pref_, e, slots_[base + at - 1])) --at;
    if (at >= cap_) return;
    for (int i = std::min(n, cap_ - 1); i > at; --i) {
      slots_[base + i] = slots_[base + i - 1];
      ids_[base + i] = ids_[base + i - 1];
    }
    slots_[base + at] = e;
    ids_[base + at] = id;
    counts_[c] = std::min(n + 1, cap_);
  }
  // Keeps the survivors as the new depth, in the order they arrived.
  void end() {
    where_.assign(candidates_, -1);
    size_t survivors = 0;
    for (size_t node = 0; node < counts_.size(); ++node) {
      for (int i = 0; i < counts_[node]; ++i) where_[ids_[node * cap_ + i]] = node * cap_ + i;
      survivors += counts_[node];
    }
    if (used_ == depths_.size()) depths_.emplace_back();
    auto& depth = depths_[used_++];
    depth.clear();
    depth.reserve(survivors);
    for (int32_t slot : where_)
      if (slot >= 0) depth.push_back(slots_[slot]);
  }
  // The next depth from the branches of each node of the last one, into
  // the useful states only (slot_of: a useful state's number, else -1).
  void step(const Transitions& t, const Probabilities& probs, const std::vector<int32_t>& slot_of,
            int useful) {
    begin(useful);
    const auto& prev = depths_[used_ - 1];
    for (int r = 0; r < static_cast<int>(prev.size()); ++r) {
      const Entry& pe = prev[r];
      for (int k = t.offsets[pe.node]; k < t.offsets[pe.node + 1]; ++k) {
        const Branch& b = t.branches[k];
        const int c = slot_of[b.to];
        if (c < 0) continue;
        offer({pe.p * probs.values[b.p], r, b.to, static_cast<int16_t>(pe.exo + b.exo),
               static_cast<int16_t>(pe.fail + b.fail), b.outcome},
              c);
      }
    }
    end();
  }
  // Multiplies each complete prefix's P by the likelihood of its final
  // state (the same for every prefix of a state: their order stays).
  void weigh(const std::vector<double>& likelihood) {
    for (Entry& e : depths_[used_ - 1]) e.p *= likelihood[e.node];
  }
  // The `count` best complete prefixes, best first.
  std::vector<int> best(size_t count) const {
    const auto& last = depths_[used_ - 1];
    std::vector<int> pool(last.size()), out;
    for (size_t r = 0; r < pool.size(); ++r) pool[r] = static_cast<int>(r);
    while (out.size() < count && !pool.empty()) {
      size_t b = 0;  // ranks ascend in the pool: the first of equal costs wins
      for (size_t i = 1; i < pool.size(); ++i)
        if (better(pref_, last[pool[i]], last[pool[b]])) b = i;
      out.push_back(pool[b]);
      pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(b));
    }
    return out;
  }
  const Entry& final(int r) const { return depths_[used_ - 1][r]; }
  // The world and the outcome index of each step of a complete prefix.
  std::pair<int, std::vector<int>> path(int r) const {
    std::vector<int> outcomes(used_ - 1);
    for (size_t depth = used_ - 1; depth > 0; --depth) {
      const Entry& e = depths_[depth][r];
      outcomes[depth - 1] = e.outcome;
      r = e.parent;
    }
    return {depths_[0][r].parent, outcomes};
  }

  size_t capacityBytes() const {
    size_t entries = slots_.capacity();
    for (auto& depth : depths_) entries += depth.capacity();
    return entries * sizeof(Entry) +
           (ids_.capacity() + counts_.capacity() + where_.capacity()) * sizeof(int);
  }

 private:
  Preference pref_ = Preference::kMap;
  int cap_ = 1;
  std::vector<std::vector<Entry>> depths_;  // the first used_ are this pass's
  size_t used_ = 0;
  // The depth being built: slots per node, the arrival number of each.
  std::vector<Entry> slots_;
  std::vector<int> ids_, counts_;
  std::vector<int32_t> where_;
  int candidates_ = 0;
};

}  // namespace pegaso::viterbi
