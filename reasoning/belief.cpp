#include "reasoning/belief.h"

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
