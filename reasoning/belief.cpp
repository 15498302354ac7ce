#include "reasoning/belief.h"

#include <algorithm>
#include <stdexcept>

#include "reasoning/error.h"

namespace pegaso {

Belief Belief::known(const State& s) { return Belief{{{s, 1.0}}}; }

Belief Belief::weighted(std::vector<std::pair<State, double>> worlds) {
  double total = 0;
  for (auto& [s, w] : worlds) {
    if (!(w >= 0)) throw InputError("belief: a negative weight");
    total += w;
  }
  if (!(total > 0)) throw InputError("belief: the weights sum to 0");
  for (auto& [s, w] : worlds) w /= total;
  return Belief{std::move(worlds)};
}

}  // namespace pegaso

namespace pegaso {

PrunedBelief pruneBelief(std::vector<std::pair<State, double>> states, const State* first) {
  PrunedBelief out;
  if (states.empty()) return out;
  double total = 0, top = 0;
  for (const auto& [s, w] : states) {
    if (!(w > 0)) throw std::invalid_argument("pruneBelief: a weight not above 0");
    total += w;
    top = std::max(top, w);
  }
  // `first` leads when it ties with the most probable (docs/theory.md, "Perception and diagnosis").
  auto leads = [&](const std::pair<State, double>& x) {
    return first && x.first == *first && top - x.second <= 1e-9 * top;
  };
  std::stable_sort(states.begin(), states.end(), [&](const auto& a, const auto& b) {
    if (leads(a) != leads(b)) return leads(a);
    return a.second > b.second;
  });
  // The least probable go while what goes stays negligible.
  size_t keep = states.size();
  double tail = 0;
  while (keep > 1 && tail + states[keep - 1].second <= kBeliefNegligible * total)
    tail += states[--keep].second;
  keep = std::min(keep, static_cast<size_t>(kMaxBeliefStates));
  double kept = 0, dropped = 0;
  for (size_t i = 0; i < states.size(); ++i) (i < keep ? kept : dropped) += states[i].second;
  states.resize(keep);
  for (auto& [s, w] : states) w /= kept;
  out.belief.worlds = std::move(states);
  out.dropped = dropped / total;
  return out;
}

}  // namespace pegaso
