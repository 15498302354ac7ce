#include "reasoning/percepts_belief.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace pegaso {

namespace {

// The branch and bound: payloads in index order, each over its supports
// best factor first. A support's factor is the payload's own times, for a
// place some isClear percept reads, its factor when occupied over the
// larger of its two (a place holds one payload at most, so that ratio
// enters once); a partial assignment's bound is its factors times the best
// factor of every payload left and the largest of the rest (the clear
// factors each at their larger).
class Search {
 public:
  Search(const Domain& d, const LikelihoodTable& t) : d_(d), t_(t), s_(d) {
    const int n = d.numPayloads();
    options_.resize(n);
    for (int x = 0; x < n; ++x) {
      auto consider = [&](PlaceId y) {
        double f = t.on(x, y);
        if (y >= 0 && y != d.ground()) {
          const auto [clear, occupied] = t.clearFactors(y);
          f *= occupied == 0 ? 0.0 : occupied / std::max(clear, occupied);
        }
        if (f > 0) options_[x].emplace_back(f, y);
      };
      // Among equal factors, the shallowest first: the first leaves found
      // are then valid ones (deep towers break stack limits).
      for (int j = 0; j < d.numLandmarks(); ++j) consider(d.landmark(j));
      consider(d.ground());
      for (PlaceId y = 0; y < n; ++y)
        if (y != x && d.flatTop(y)) consider(y);
      consider(State::kHeld);
      std::stable_sort(options_[x].begin(), options_[x].end(),
                       [](const auto& a, const auto& b) { return a.first > b.first; });
    }
    suffix_.assign(n + 1, t.maxRest());
    for (int x = n - 1; x >= 0; --x)
      suffix_[x] = suffix_[x + 1] * (options_[x].empty() ? 0.0 : options_[x].front().first);
    taken_.assign(d.numPlaces(), false);
    for (PlaceId y = 0; y < d.numPlaces(); ++y)
      if (d.isPayload(y) || d.isLandmark(y) || y == d.l0() || y == d.lost()) ee_.push_back(y);
  }

  void run() { assign(0, 1.0); }

  // The best states found, most likely first, ties in the order found.
  const std::vector<std::pair<State, double>>& found() const { return found_; }
  bool complete() const { return nodes_ <= kPerceptsSearchNodes; }
  // A bound on the sum of the likelihoods of every valid state: each
  // payload's factors summed over the supports it may have, times the
  // end effector's summed, times the largest of the rest.
  double bound() const {
    double b = t_.maxHoldingAndClear(), ee = 0;
    for (const auto& options : options_) {
      double sum = 0;
      for (const auto& [f, y] : options) sum += f;
      b *= sum;
    }
    for (PlaceId e : ee_) ee += t_.ee(e);
    return b * ee;
  }

 private:
  // The weakest likelihood still worth a state.
  double floor() const {
    return found_.size() < static_cast<size_t>(kMaxBeliefStates) ? 0 : found_.back().second;
  }

  void assign(int x, double partial) {
    if (++nodes_ > kPerceptsSearchNodes) return;
    if (!(partial * suffix_[x] > floor())) return;
    if (x == d_.numPayloads()) return leaf();
    for (const auto& [f, y] : options_[x]) {
      if (!fits(x, y)) continue;
      s_.setOn(x, y);
      if (y == State::kHeld) s_.setHolding(x);
      if (y >= 0 && y != d_.ground()) taken_[y] = true;
      assign(x + 1, partial * f);
      if (y >= 0 && y != d_.ground()) taken_[y] = false;
      if (y == State::kHeld) s_.setHolding(State::kNone);
      if (nodes_ > kPerceptsSearchNodes) return;
    }
  }

  // Whether x may stand on y given the payloads before it: y's top free,
  // one payload held, nothing on a payload held or on the ground.
  bool fits(int x, PlaceId y) const {
    if (y == State::kHeld) return s_.holding() == State::kNone && !taken_[x];
    if (y == d_.ground()) return !taken_[x];
    if (taken_[y]) return false;
    return !(d_.isPayload(y) && y < x &&
             (s_.support(y) == State::kHeld || s_.support(y) == d_.ground()));
  }

  // Towers stand on landmarks (no cycle) within their limits.
  bool standing() const {
    const int n = d_.numPayloads();
    std::vector<double> stack(d_.numPlaces(), 0.0);
    for (int x = 0; x < n; ++x) {
      PlaceId y = s_.support(x);
      for (int hops = 0; d_.isPayload(y); ++hops) {
        if (hops == n) return false;
        y = s_.support(y);
      }
      if (d_.isLandmark(y)) stack[y] += d_.height(x);
    }
    for (int j = 0; j < d_.numLandmarks(); ++j)
      if (!d_.stackFits(d_.landmark(j), stack[d_.landmark(j)])) return false;
    return true;
  }

  void leaf() {
    if (!standing()) return;
    for (PlaceId e : ee_) {
      if (!(t_.ee(e) > 0)) continue;
      State s = s_;
      s.setEE(e);
      const double l = t_(s);
      if (!(l > floor())) continue;
      auto at = std::upper_bound(found_.begin(), found_.end(), l,
                                 [](double v, const auto& item) { return v > item.second; });
      found_.emplace(at, std::move(s), l);
      if (found_.size() > static_cast<size_t>(kMaxBeliefStates)) found_.pop_back();
    }
  }

  const Domain& d_;
  const LikelihoodTable& t_;
  std::vector<std::vector<std::pair<double, PlaceId>>> options_;
  std::vector<double> suffix_;  // [x]: the best of payloads x.. and of the rest
  std::vector<bool> taken_;     // a payload or landmark with a payload on it
  std::vector<PlaceId> ee_;     // where the end effector may be
  State s_;
  std::vector<std::pair<State, double>> found_;
  int64_t nodes_ = 0;
};

}  // namespace

PerceptsBelief perceptsBelief(const Domain& d, const SensorModel& m, const Percepts& ps) {
  Percepts known;
  for (const Percept& p : ps)
    if (p.known()) known.push_back(p);
  const LikelihoodTable t(d, m, known);
  Search search(d, t);
  search.run();
  PerceptsBelief out;
  out.complete = search.complete();
  if (search.found().empty()) {
    out.dropped = 1;
    return out;
  }
  out.likelihood = search.found().front().second;
  PrunedBelief pruned = pruneBelief(search.found());
  double kept = 0;
  for (const auto& [s, w] : search.found())
    for (const auto& [k, v] : pruned.belief.worlds)
      if (k == s) kept += w;
  out.belief = std::move(pruned.belief);
  out.dropped = std::clamp(1 - kept / search.bound(), 0.0, 1.0);
  return out;
}

}  // namespace pegaso
