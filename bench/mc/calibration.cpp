#include "bench/mc/calibration.h"

#include <algorithm>
#include <cmath>

#include "bench/mc/interval.h"

namespace pegaso::mc {

int Calibration::binOf(double ep) {
  const int b = static_cast<int>(std::floor(std::clamp(ep, 0.0, 1.0) * kBins));
  return std::min(b, kBins - 1);
}

void Calibration::add(double ep, bool ideal_reached) {
  Bin& b = bins_[binOf(ep)];
  ++b.n;
  b.reached += ideal_reached;
  b.ep_sum += ep;
}

nlohmann::ordered_json Calibration::toJson() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < kBins; ++i) {
    const Bin& b = bins_[i];
    if (b.n == 0) continue;
    nlohmann::ordered_json j;
    j["from"] = static_cast<double>(i) / kBins;
    j["to"] = static_cast<double>(i + 1) / kBins;
    j["n"] = b.n;
    j["mean_ep"] = b.ep_sum / static_cast<double>(b.n);
    j["observed"] = mc::toJson(wilson(static_cast<double>(b.reached), b.n));
    out.push_back(j);
  }
  return out;
}

}  // namespace pegaso::mc
