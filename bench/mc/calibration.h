// Calibration of the predicted EP (docs/design.md, "Monte Carlo"): executed
// tasks binned by the EP of the chosen instance, each bin's mean prediction
// beside how often the task's ideal outcome held in the true state after it.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace pegaso::mc {

class Calibration {
 public:
  static constexpr int kBins = 10;  // [0, 0.1), [0.1, 0.2), ..., [0.9, 1]
  // The bin of an EP: floor(10 ep), EP 1 in the last bin, outside [0, 1] clamped.
  static int binOf(double ep);

  void add(double ep, bool ideal_reached);
  // The non-empty bins, lowest first: {"from", "to", "n", "mean_ep",
  // "observed" (the Wilson interval of the ideal outcome's frequency)}.
  nlohmann::ordered_json toJson() const;

 private:
  struct Bin {
    int64_t n = 0, reached = 0;
    double ep_sum = 0;
  };
  std::array<Bin, kBins> bins_{};
};

}  // namespace pegaso::mc
