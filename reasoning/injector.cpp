#include "reasoning/injector.h"

#include <cmath>
#include <stdexcept>

namespace pegaso {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

const Outcome& pickOutcome(const std::vector<Outcome>& outcomes, double u) {
  if (outcomes.empty()) throw std::logic_error("pickOutcome: no outcome");
  double cumulative = 0;
  for (const Outcome& o : outcomes) {
    cumulative += o.p;
    if (u < cumulative) return o;
  }
  // Rounding left u above the sum: the last outcome with mass.
  for (auto it = outcomes.rbegin(); it != outcomes.rend(); ++it)
    if (it->p > 0) return *it;
  return outcomes.back();
}

std::pair<int, int> binomialInterval(int n, double p, double mass) {
  const double tail = (1 - mass) / 2;
  std::vector<double> pmf(n + 1);
  for (int k = 0; k <= n; ++k) {
    if (p <= 0 || p >= 1) {
      pmf[k] = (p <= 0 ? k == 0 : k == n) ? 1.0 : 0.0;
      continue;
    }
    pmf[k] = std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                      k * std::log(p) + (n - k) * std::log1p(-p));
  }
  int lo = 0, hi = n;
  for (double below = 0; lo < n && below + pmf[lo] <= tail; ++lo) below += pmf[lo];
  for (double above = 0; hi > 0 && above + pmf[hi] <= tail; --hi) above += pmf[hi];
  return {lo, hi};
}

FailureInjector::FailureInjector(Domain d, FailureModel model, uint64_t seed)
    : domain_(std::move(d)), model_(std::move(model)), rng_(seed) {}

Outcome FailureInjector::sample(const State& s, const Action& a) {
  model_.outcomes(domain_, s, a, &outcomes_);
  return pickOutcome(outcomes_, uniform01(rng_));
}

void FailureInjector::record(const Action& a, const Outcome& o) {
  history_.push_back(o.success ? Step::ok(a) : Step::failed(a));
  if (o.exogenous.type != ExogenousType::kNone) history_.push_back(Step::nature(o.exogenous));
}

Outcome FailureInjector::inject(const State& s, const Action& a) {
  Outcome o = sample(s, a);
  record(a, o);
  return o;
}

}  // namespace pegaso
