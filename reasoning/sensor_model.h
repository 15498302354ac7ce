// The sensor model of docs/theory.md ("Percept likelihoods"): per percept
// kind and confidence bin, how often vision says 1 when the atom holds and
// when it does not. P(percepts | state) is the product of the known
// percepts' likelihoods; unknown percepts are ignored. The exact model
// (every rate 1 or 0) is the 0/1 likelihood: consistency.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reasoning/percept.h"

namespace pegaso {

// The rates of one kind in one confidence bin, with the counts behind them.
struct SensorRates {
  double says_true_if_true = 1;   // P(says 1 | atom holds)
  double says_true_if_false = 0;  // P(says 1 | atom does not hold)
  int64_t count_true = 0;         // samples where the atom held
  int64_t count_false = 0;        // samples where it did not
  bool operator==(const SensorRates&) const = default;
};

constexpr int kPerceptKinds = 4;  // PerceptKind's values

struct SensorModel {
  // The upper edges of the confidence bins, ascending, the last 1: a
  // confidence c falls in the first bin whose edge is >= c.
  std::vector<double> bin_edges{1.0};
  // Per kind (PerceptKind's value), one entry per bin.
  std::array<std::vector<SensorRates>, kPerceptKinds> rates{
      std::vector<SensorRates>(1), std::vector<SensorRates>(1), std::vector<SensorRates>(1),
      std::vector<SensorRates>(1)};

  // Every rate 1 or 0, one bin: the 0/1 likelihood.
  static SensorModel exact() { return {}; }
  // Whether every rate is 1 or 0 (diagnosis is then exactly the 0/1 one).
  bool isExact() const;
  int bin(double confidence) const;
  const SensorRates& ratesOf(const Percept& p) const {
    return rates[static_cast<int>(p.kind)][bin(p.confidence)];
  }
  // P(p's value | the atom holds == holds), for a known percept.
  double likelihood(const Percept& p, bool holds) const;
  // Throws InputError unless the edges ascend to 1, each kind has one entry
  // per bin and every rate is in [0, 1].
  void validate() const;
  bool operator==(const SensorModel&) const = default;
};

// P(percepts | s): the product of the known percepts' likelihoods.
double perceptLikelihood(const Domain& d, const SensorModel& m, const State& s, const Percepts& ps);

// The known percepts by what the model makes of them. A percept with
// likelihood 0 under one truth of its atom is hard: rewritten to the value
// its atom must have (to both values when it has likelihood 0 under both),
// the 0/1 machinery prunes with it. A percept with a likelihood other than
// 0 or 1 is soft: it weighs the states that remain (a percept may be both).
// P(ps | s) is 0 unless s agrees with every hard percept, else the product
// of the soft ones' likelihoods.
struct SplitPercepts {
  Percepts hard;
  Percepts soft;
};
SplitPercepts splitPercepts(const SensorModel& m, const Percepts& ps);

// P(soft | s) of many states fast, factored by the fluent each percept
// reads: per payload a factor for each support, one for each held payload,
// one for each place of the end effector, and per place a factor for clear
// and one for occupied. operator() equals perceptLikelihood(d, m, s, soft)
// up to the order of the products.
class LikelihoodTable {
 public:
  LikelihoodTable(const Domain& d, const SensorModel& m, const Percepts& soft);
  // S: a State, or any type with its support, holding, ee and numPayloads.
  template <class S>
  double operator()(const S& s) const;
  // The factor of payload x standing on `support` (kHeld: held), and the
  // largest over its supports.
  double on(int x, int support) const {
    return on_[static_cast<size_t>(x) * (places_ + 1) + support + 1];
  }
  double maxOn(int x) const;
  // The factor of the end effector at y.
  double ee(PlaceId y) const { return ee_[y]; }
  // Place y's isClear factors when clear and when occupied (1, 1 when no
  // percept reads it).
  std::array<double, 2> clearFactors(PlaceId y) const;
  // The largest product of the holding, end effector and clear factors.
  double maxRest() const;
  // The largest product of the holding and clear factors.
  double maxHoldingAndClear() const;

 private:
  int places_ = 0;
  std::vector<double> on_;       // [x * (places + 1) + support + 1] (0: held)
  std::vector<double> holding_;  // [holding() + 1]
  std::vector<double> ee_;       // [ee()]
  // The places some isClear percept reads, with their factor when clear
  // and when occupied.
  std::vector<PlaceId> clear_places_;
  std::vector<std::array<double, 2>> clear_;
};

template <class S>
double LikelihoodTable::operator()(const S& s) const {
  double l = holding_[s.holding() + 1] * ee_[s.ee()];
  uint64_t occupied[2] = {0, 0};  // places are below 128 (state.h)
  for (int x = 0; x < s.numPayloads(); ++x) {
    const int y = s.support(x);
    l *= on(x, y);
    if (y >= 0) occupied[y >> 6] |= uint64_t{1} << (y & 63);
  }
  for (size_t i = 0; i < clear_places_.size(); ++i) {
    const int y = clear_places_[i];
    l *= clear_[i][(occupied[y >> 6] >> (y & 63)) & 1];
  }
  return l;
}

}  // namespace pegaso
