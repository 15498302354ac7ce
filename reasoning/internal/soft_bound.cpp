#include "reasoning/internal/soft_bound.h"

#include <algorithm>

namespace pegaso {

SoftBound::SoftBound(const Domain& d, const Plan& plan, const LikelihoodTable& table)
    : table_(table), settled_(SettledFilter::settledPayloads(d, plan)) {
  rest_.resize(settled_.size());
  for (size_t t = 0; t < settled_.size(); ++t) {
    double r = table.maxRest();
    for (int x = 0; x < d.numPayloads(); ++x)
      if (!std::binary_search(settled_[t].begin(), settled_[t].end(), x)) r *= table.maxOn(x);
    rest_[t] = r;
  }
}

double SoftBound::bound(const State& s, size_t depth) const {
  double b = rest_[depth];
  for (int x : settled_[depth]) b *= table_.on(x, s.support(x));
  return b;
}

void SoftBound::mark(const StateLayer& layer, const std::vector<double>& mass, size_t depth,
                     std::vector<char>* drop) {
  drop->assign(layer.size(), 0);
  bound_.resize(layer.size());
  State s = layer.shape();
  double heaviest = 0;
  for (int i = 0; i < layer.size(); ++i) {
    layer.load(i, &s);
    bound_[i] = mass[i] * bound(s, depth);
    heaviest = std::max(heaviest, bound_[i]);
  }
  for (int i = 0; i < layer.size(); ++i)
    if (bound_[i] < 1e-20 * heaviest) {
      (*drop)[i] = 1;
      dropped_ += bound_[i];
    }
}

}  // namespace pegaso
