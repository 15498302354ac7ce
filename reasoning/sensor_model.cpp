#include "reasoning/sensor_model.h"

#include <algorithm>
#include <string>

#include "reasoning/error.h"

namespace pegaso {

bool SensorModel::isExact() const {
  for (const auto& kind : rates)
    for (const SensorRates& r : kind)
      if (r.says_true_if_true != 1 || r.says_true_if_false != 0) return false;
  return true;
}

int SensorModel::bin(double confidence) const {
  const auto it = std::lower_bound(bin_edges.begin(), bin_edges.end(), confidence);
  return it == bin_edges.end() ? static_cast<int>(bin_edges.size()) - 1
                               : static_cast<int>(it - bin_edges.begin());
}

double SensorModel::likelihood(const Percept& p, bool holds) const {
  const SensorRates& r = ratesOf(p);
  const double says_true = holds ? r.says_true_if_true : r.says_true_if_false;
  return p.value == PerceptValue::kTrue ? says_true : 1 - says_true;
}

void SensorModel::validate() const {
  if (bin_edges.empty() || bin_edges.back() != 1.0)
    throw InputError("sensor model: the last confidence bin must end at 1");
  for (size_t i = 0; i < bin_edges.size(); ++i)
    if (!(bin_edges[i] > (i == 0 ? 0.0 : bin_edges[i - 1])))
      throw InputError("sensor model: confidence bin edges must ascend from above 0");
  for (const auto& kind : rates) {
    if (kind.size() != bin_edges.size())
      throw InputError("sensor model: every percept kind needs one entry per confidence bin");
    for (const SensorRates& r : kind)
      if (!(r.says_true_if_true >= 0 && r.says_true_if_true <= 1 && r.says_true_if_false >= 0 &&
            r.says_true_if_false <= 1) ||
          r.count_true < 0 || r.count_false < 0)
        throw InputError("sensor model: rates must be in [0, 1] and counts non-negative");
  }
}

double perceptLikelihood(const Domain& d, const SensorModel& m, const State& s,
                         const Percepts& ps) {
  double l = 1;
  for (const Percept& p : ps)
    if (p.known()) l *= m.likelihood(p, atomHolds(d, s, p));
  return l;
}

LikelihoodTable::LikelihoodTable(const Domain& d, const SensorModel& m, const Percepts& soft)
    : places_(d.numPlaces()),
      on_(static_cast<size_t>(d.numPayloads()) * (places_ + 1), 1.0),
      holding_(d.numPayloads() + 1, 1.0),
      ee_(places_, 1.0) {
  for (const Percept& p : soft) {
    if (!p.known()) continue;
    const double yes = m.likelihood(p, true), no = m.likelihood(p, false);
    auto weigh = [&](double* row, int size, int holds_at) {
      for (int v = 0; v < size; ++v) row[v] *= v == holds_at ? yes : no;
    };
    switch (p.kind) {
      case PerceptKind::kIsOn:
        weigh(&on_[static_cast<size_t>(p.x) * (places_ + 1)], places_ + 1, p.y + 1);
        break;
      case PerceptKind::kIsHolding:
        weigh(holding_.data(), static_cast<int>(holding_.size()), p.x + 1);
        break;
      case PerceptKind::kIsEEAt:
        weigh(ee_.data(), places_, p.y);
        break;
      case PerceptKind::kIsClear: {
        if (p.y == d.ground()) {  // always clear: a constant factor
          for (double& v : holding_) v *= yes;
          break;
        }
        auto at = std::find(clear_places_.begin(), clear_places_.end(), p.y);
        if (at == clear_places_.end()) {
          clear_places_.push_back(p.y);
          clear_.push_back({1.0, 1.0});
          at = clear_places_.end() - 1;
        }
        auto& f = clear_[at - clear_places_.begin()];
        f[0] *= yes;
        f[1] *= no;
        break;
      }
    }
  }
}

double LikelihoodTable::maxOn(int x) const {
  const auto row = on_.begin() + static_cast<std::ptrdiff_t>(x) * (places_ + 1);
  return *std::max_element(row, row + places_ + 1);
}

std::array<double, 2> LikelihoodTable::clearFactors(PlaceId y) const {
  const auto at = std::find(clear_places_.begin(), clear_places_.end(), y);
  return at == clear_places_.end() ? std::array<double, 2>{1.0, 1.0}
                                   : clear_[at - clear_places_.begin()];
}

double LikelihoodTable::maxRest() const {
  double l = *std::max_element(holding_.begin(), holding_.end()) *
             *std::max_element(ee_.begin(), ee_.end());
  for (const auto& f : clear_) l *= std::max(f[0], f[1]);
  return l;
}

double LikelihoodTable::maxHoldingAndClear() const {
  double l = *std::max_element(holding_.begin(), holding_.end());
  for (const auto& f : clear_) l *= std::max(f[0], f[1]);
  return l;
}

SplitPercepts splitPercepts(const SensorModel& m, const Percepts& ps) {
  SplitPercepts out;
  auto certain = [](double l) { return l == 0 || l == 1; };
  for (const Percept& p : ps) {
    if (!p.known()) continue;
    const double if_holds = m.likelihood(p, true), if_not = m.likelihood(p, false);
    if (!certain(if_holds) || !certain(if_not)) out.soft.push_back(p);
    if (if_holds > 0 && if_not > 0) continue;
    Percept forced = p;
    forced.value = if_holds > 0 ? PerceptValue::kTrue : PerceptValue::kFalse;
    out.hard.push_back(forced);
    if (if_holds == 0 && if_not == 0) {  // no truth explains it: no state agrees
      forced.value = PerceptValue::kTrue;
      out.hard.push_back(forced);
    }
  }
  return out;
}

}  // namespace pegaso
