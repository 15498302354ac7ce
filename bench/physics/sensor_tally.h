// Calibrating a sensor model (docs/scenario-format.md, "Sensor model
// files"): every known percept of an observation scored against the truth
// of its atom, counted per kind and confidence bin, and the counts made
// rates. Pure: `pegaso calibrate` feeds it rendered scenes, tests feed it
// synthetic ones.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reasoning/domain.h"
#include "reasoning/percept.h"
#include "reasoning/sensor_model.h"
#include "reasoning/state.h"

namespace pegaso::physics {

// The bins `pegaso calibrate` uses by default (upper edges).
inline const std::vector<double> kDefaultSensorBins{0.5, 0.8, 0.95, 1.0};

// A rate from k of n, smoothed towards `prior` (in (0, 1)) so that it is
// never 0 or 1: (k + 2 prior) / (n + 2), the mean of a Beta prior of mean
// `prior` worth two samples.
double smoothedRate(int64_t k, int64_t n, double prior);

class SensorTally {
 public:
  // Throws InputError unless the edges ascend in (0, 1] to 1.
  explicit SensorTally(std::vector<double> bin_edges = kDefaultSensorBins);

  // One percept whose atom holds or not, saying 1 or not, at `confidence`.
  void add(PerceptKind kind, double confidence, bool holds, bool says_true);
  // Every known percept of `perceived`, its atom scored by atomHolds on
  // `truth`; unknown ones are counted apart (unknown()).
  void add(const Domain& d, const State& truth, const Percepts& perceived);

  // The rates, smoothed, with their counts: count_true (count_false) the
  // percepts whose atom held (did not), says_true_if_true (_if_false) the
  // share of them that said 1, smoothed towards the kind's share over all
  // bins (itself smoothed towards 1/2): a bin few percepts fell in reads
  // close to its kind, an empty one as its kind.
  SensorModel estimate() const;
  // The unknown percepts of a kind that add() was given.
  int64_t unknown(PerceptKind kind) const { return unknown_[static_cast<int>(kind)]; }

 private:
  struct Counts {
    int64_t held = 0, held_said_true = 0, not_held = 0, not_held_said_true = 0;
  };
  SensorModel bins_;  // for its bin lookup
  std::array<std::vector<Counts>, kPerceptKinds> counts_;
  std::array<int64_t, kPerceptKinds> unknown_{};
};

}  // namespace pegaso::physics
