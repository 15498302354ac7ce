#include "bench/mc/interval.h"

#include <algorithm>
#include <cmath>

#include "bench/mc/json_io.h"
#include "reasoning/text.h"

namespace pegaso::mc {
namespace {

// The keys of an interval's object, in the order written.
constexpr std::tuple kKeys{Key{"value", &Interval::value}, Key{"lo", &Interval::lo},
                           Key{"hi", &Interval::hi}, Key{"n", &Interval::n}};

}  // namespace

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
  writeKeys(j, i, kKeys);
  return j;
}

Interval intervalFromJson(const nlohmann::ordered_json& j) {
  Interval i;
  readKeys(j, i, kKeys);
  return i;
}

std::string toText(const Interval& i) {
  if (!i.value) return "- (none)";
  return fixed(*i.value, 4) + " [" + fixed(i.lo, 4) + ", " + fixed(i.hi, 4) + "]";
}

}  // namespace pegaso::mc
