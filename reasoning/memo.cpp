#include "reasoning/memo.h"

namespace pegaso {

namespace {

void mix(size_t& h, uint64_t v) { h = (h ^ v) * 1099511628211ull; }

// h with the plan and the percepts mixed in. The confidence is left out:
// equal percepts must hash alike, and 0.0 and -0.0 are equal.
size_t mixPlan(size_t h, const Plan& plan, const Percepts& percepts) {
  for (const Action& a : plan)
    mix(h,
        static_cast<uint64_t>(a.type) | uint64_t(uint8_t(a.x)) << 8 | uint64_t(uint8_t(a.y)) << 16);
  for (const Percept& p : percepts) {
    mix(h, static_cast<uint64_t>(p.kind) | uint64_t(uint8_t(p.x)) << 8 |
               uint64_t(uint8_t(p.y)) << 16 | uint64_t(uint8_t(p.value)) << 24);
  }
  return h;
}

}  // namespace

size_t PlanKeyHash::operator()(const PlanKey& k) const {
  return mixPlan(k.from.hash(), k.plan, k.percepts);
}

// The weights are left out as the confidences are: equal beliefs hash alike.
size_t BeliefPlanKeyHash::operator()(const BeliefPlanKey& k) const {
  size_t h = 14695981039346656037ull;
  for (const auto& [s, w] : k.from.worlds) mix(h, s.hash());
  return mixPlan(h, k.plan, k.percepts);
}

}  // namespace pegaso
