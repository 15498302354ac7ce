#include "bench/mc/interval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pegaso::mc {

Interval wilson(double k, int64_t n) {
  Interval i;
  i.n = n;
  if (n <= 0) return i;
  constexpr double z = 1.959963984540054;
  const double nn = static_cast<double>(n), p = k / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  i.value = p;
  i.lo = std::clamp(centre - half, 0.0, 1.0);
  i.hi = std::clamp(centre + half, 0.0, 1.0);
  if (k <= 0) i.lo = 0;  // exactly, not within rounding
  if (k >= nn) i.hi = 1;
  return i;
}

nlohmann::ordered_json toJson(const Interval& i) {
  nlohmann::ordered_json j;
  j["value"] = i.value ? nlohmann::ordered_json(*i.value) : nlohmann::ordered_json(nullptr);
  j["lo"] = i.lo;
  j["hi"] = i.hi;
  j["n"] = i.n;
  return j;
}

Interval intervalFromJson(const nlohmann::ordered_json& j) {
  Interval i;
  if (!j.at("value").is_null()) i.value = j.at("value").get<double>();
  i.lo = j.at("lo").get<double>();
  i.hi = j.at("hi").get<double>();
  i.n = j.at("n").get<int64_t>();
  return i;
}

std::string toText(const Interval& i) {
  if (!i.value) return "- (none)";
  char text[64];
  std::snprintf(text, sizeof text, "%.4f [%.4f, %.4f]", *i.value, i.lo, i.hi);
  return text;
}

}  // namespace pegaso::mc
