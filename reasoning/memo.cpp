#include "reasoning/memo.h"

namespace pegaso {

// The confidence is left out: equal percepts must hash alike, and 0.0 and
// -0.0 are equal.
size_t PlanKeyHash::operator()(const PlanKey& k) const {
  size_t h = k.from.hash();
  auto mix = [&](uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  for (const Action& a : k.plan)
    mix(static_cast<uint64_t>(a.type) | uint64_t(uint8_t(a.x)) << 8 | uint64_t(uint8_t(a.y)) << 16);
  for (const Percept& p : k.percepts) {
    mix(static_cast<uint64_t>(p.kind) | uint64_t(uint8_t(p.x)) << 8 | uint64_t(uint8_t(p.y)) << 16 |
        uint64_t(uint8_t(p.value)) << 24);
  }
  return h;
}

}  // namespace pegaso
