#include "bench/physics/sensor_tally.h"

#include <utility>

namespace pegaso::physics {

double smoothedRate(int64_t k, int64_t n, double prior) {
  return (static_cast<double>(k) + 2 * prior) / (static_cast<double>(n) + 2);
}

SensorTally::SensorTally(std::vector<double> bin_edges) {
  bins_.bin_edges = std::move(bin_edges);
  for (auto& kind : bins_.rates) kind.assign(bins_.bin_edges.size(), SensorRates{});
  bins_.validate();
  for (auto& kind : counts_) kind.assign(bins_.bin_edges.size(), Counts{});
}

void SensorTally::add(PerceptKind kind, double confidence, bool holds, bool says_true) {
  Counts& c = counts_[static_cast<int>(kind)][bins_.bin(confidence)];
  if (holds) {
    ++c.held;
    c.held_said_true += says_true;
  } else {
    ++c.not_held;
    c.not_held_said_true += says_true;
  }
}

void SensorTally::add(const Domain& d, const State& truth, const Percepts& perceived) {
  for (const Percept& p : perceived)
    if (p.known())
      add(p.kind, p.confidence, atomHolds(d, truth, p), p.value == PerceptValue::kTrue);
    else
      ++unknown_[static_cast<int>(p.kind)];
}

SensorModel SensorTally::estimate() const {
  SensorModel m = bins_;
  for (int k = 0; k < kPerceptKinds; ++k) {
    Counts all;  // the kind over every bin: the prior of its thin bins
    for (const Counts& c : counts_[k]) {
      all.held += c.held, all.held_said_true += c.held_said_true;
      all.not_held += c.not_held, all.not_held_said_true += c.not_held_said_true;
    }
    const double if_true = smoothedRate(all.held_said_true, all.held, 0.5);
    const double if_false = smoothedRate(all.not_held_said_true, all.not_held, 0.5);
    for (size_t b = 0; b < counts_[k].size(); ++b) {
      const Counts& c = counts_[k][b];
      m.rates[k][b] = {smoothedRate(c.held_said_true, c.held, if_true),
                       smoothedRate(c.not_held_said_true, c.not_held, if_false), c.held,
                       c.not_held};
    }
  }
  return m;
}

}  // namespace pegaso::physics
