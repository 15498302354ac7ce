// 95% Wilson score intervals (docs/design.md, "Monte Carlo"), the one kind
// of interval every figure of an MC summary carries.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace pegaso::mc {

struct Interval {
  std::optional<double> value;  // k / n; none when n = 0
  double lo = 0, hi = 1;        // [0, 1] when n = 0
  int64_t n = 0;
};

// The Wilson score interval of k successes in n trials at 95% (z =
// 1.959964). k may be fractional: for a mean of probabilities, k is their
// sum (the interval is then conservative, as the variance of a sum of
// independent trials is at most the binomial's of their mean).
Interval wilson(double k, int64_t n);

// {"value", "lo", "hi", "n"}; value null when n = 0.
nlohmann::ordered_json toJson(const Interval& i);
// The interval toJson wrote; throws nlohmann's exceptions for another object.
Interval intervalFromJson(const nlohmann::ordered_json& j);
// "0.9812 [0.9793, 0.9830]", or "- (none)" when n = 0.
std::string toText(const Interval& i);

// A running proportion (or mean of values in [0, 1]).
struct Proportion {
  double k = 0;
  int64_t n = 0;
  void add(double x) {
    k += x;
    ++n;
  }
  Interval interval() const { return wilson(k, n); }
};

}  // namespace pegaso::mc
