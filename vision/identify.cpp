#include "vision/identify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace pegaso::vision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kUnknown = -2;  // a fluent vision cannot tell

// The fluents a naming gives: per payload its support (a place, State::kHeld
// or kUnknown) with its confidence, and the effector's place.
struct Fluents {
  std::vector<int> support;
  std::vector<double> confidence;
  int ee = kUnknown;
  double ee_confidence = 0;
  bool holding_known = false;  // whether what the tool holds is known
  double holding_confidence = 0;
};

Fluents fluentsOf(const Detections& d, const Relations& r, const SceneSpec& spec,
                  const Naming& naming) {
  const Domain& dom = spec.domain;
  const int np = dom.numPayloads();
  Fluents f;
  f.support.assign(np, kUnknown);
  f.confidence.assign(np, 0);
  auto placeOf = [&](const Place& p) -> int {
    switch (p.kind) {
      case Place::Kind::kLandmark:
        return dom.landmark(p.index);
      case Place::Kind::kGround:
        return dom.ground();
      case Place::Kind::kDetection:
        return naming[p.index] >= 0 ? naming[p.index] : kUnknown;
      case Place::Kind::kHome:
        return dom.l0();
      case Place::Kind::kLost:
        return dom.lost();
      case Place::Kind::kHeld:
        return State::kHeld;
      case Place::Kind::kUnknown:
        return kUnknown;
    }
    return kUnknown;
  };
  for (size_t k = 0; k < naming.size(); ++k) {
    if (naming[k] < 0) continue;
    const Place& p = r.support[k];
    f.support[naming[k]] = p.confidence > 0 ? placeOf(p) : kUnknown;
    f.confidence[naming[k]] = p.confidence;
  }
  if (r.effector.confidence > 0) {
    f.ee = placeOf(r.effector);
    f.ee_confidence = r.effector.confidence;
  }
  // What the tool holds is known when the held detection is named, or when
  // the tool is seen (or home) with nothing under it.
  if (r.held >= 0) {
    f.holding_known = naming[r.held] >= 0 && r.support[r.held].confidence > 0;
    f.holding_confidence = r.support[r.held].confidence;
  } else if (d.effector.seen || r.effector.kind == Place::Kind::kHome) {
    f.holding_known = true;
    f.holding_confidence = d.effector.seen ? 1.0 : r.effector.confidence;
  }
  (void)d;
  return f;
}

// How many known fluents of f contradict the belief.
int distance(const Fluents& f, const State& belief) {
  int n = 0;
  for (size_t x = 0; x < f.support.size(); ++x)
    if (f.support[x] != kUnknown && f.support[x] != belief.support(static_cast<int>(x))) ++n;
  if (f.ee != kUnknown && f.ee != belief.ee()) ++n;
  return n;
}

// Every naming of one colour's detections within `tie` of the cheapest.
class ClassNamer {
 public:
  ClassNamer(const std::vector<std::vector<double>>& cost, double unnamed, size_t cap)
      : cost_(cost), unnamed_(unnamed), cap_(cap) {}

  std::vector<std::vector<int>> namings(double tie) {
    const size_t nd = cost_.size(), np = nd ? cost_[0].size() : 0;
    cur_.assign(nd, -1);
    used_.assign(np, 0);
    bound_ = kInf;
    collect_ = false;
    search(0, 0);
    bound_ = best_ + tie;
    collect_ = true;
    search(0, 0);
    return found_;
  }

 private:
  void search(size_t k, double c) {
    if (c > bound_ || found_.size() >= cap_) return;
    if (k == cur_.size()) {
      if (collect_)
        found_.push_back(cur_);
      else
        best_ = bound_ = c;
      return;
    }
    for (size_t x = 0; x < used_.size(); ++x) {
      if (used_[x] || !std::isfinite(cost_[k][x])) continue;
      used_[x] = 1;
      cur_[k] = static_cast<int>(x);
      search(k + 1, c + cost_[k][x]);
      used_[x] = 0;
    }
    cur_[k] = -1;
    search(k + 1, c + unnamed_);
  }

  const std::vector<std::vector<double>>& cost_;
  double unnamed_;
  size_t cap_;
  std::vector<int> cur_;
  std::vector<char> used_;
  double bound_ = kInf, best_ = kInf;
  bool collect_ = false;
  std::vector<std::vector<int>> found_;
};

Percept with(Percept p, bool truth, double confidence) {
  p.value = truth ? PerceptValue::kTrue : PerceptValue::kFalse;
  p.confidence = confidence;
  return p;
}

}  // namespace

Identification identify(const Detections& d, const Relations& r, const SceneSpec& spec,
                        const ColorClasses& classes, const State* belief,
                        const IdentifyOptions& o) {
  const int np = spec.domain.numPayloads();
  std::vector<int> geometry_of(np);
  for (int x = 0; x < np; ++x) {
    Geon g = Geon::of(spec.payloads[x]);
    geometry_of[x] = static_cast<int>(std::find(d.geometries.begin(), d.geometries.end(), g) -
                                      d.geometries.begin());
  }
  // Per colour, every good naming of its detections; then all their combinations.
  std::vector<Naming> namings{Naming(d.objects.size(), -1)};
  for (int c = 0; c < classes.numColors(); ++c) {
    std::vector<int> dets, payloads;
    for (size_t k = 0; k < d.objects.size(); ++k)
      if (d.objects[k].color == c) dets.push_back(static_cast<int>(k));
    for (int x = 0; x < np; ++x)
      if (classes.ofPayload(x) == c) payloads.push_back(x);
    if (dets.empty()) continue;
    std::vector<std::vector<double>> cost(dets.size(), std::vector<double>(payloads.size()));
    for (size_t i = 0; i < dets.size(); ++i)
      for (size_t j = 0; j < payloads.size(); ++j)
        cost[i][j] = d.objects[dets[i]].cost[geometry_of[payloads[j]]];
    ClassNamer namer(cost, o.unnamed, o.max_namings);
    auto local = namer.namings(o.tie_cost);
    std::vector<Naming> next;
    for (const Naming& base : namings)
      for (const auto& l : local) {
        if (next.size() >= o.max_namings) break;
        Naming n = base;
        for (size_t i = 0; i < dets.size(); ++i) n[dets[i]] = l[i] < 0 ? -1 : payloads[l[i]];
        next.push_back(std::move(n));
      }
    namings = std::move(next);
  }
  // Nearest the belief: the fewest contradicted fluents.
  if (belief && namings.size() > 1) {
    std::vector<int> dist;
    for (const Naming& n : namings) dist.push_back(distance(fluentsOf(d, r, spec, n), *belief));
    const int best = *std::min_element(dist.begin(), dist.end());
    std::vector<Naming> kept;
    for (size_t i = 0; i < namings.size(); ++i)
      if (dist[i] == best) kept.push_back(namings[i]);
    namings = std::move(kept);
  }
  Identification id;
  id.namings = namings;
  std::set<int> ambiguous;
  for (const Naming& n : namings)
    for (size_t k = 0; k < n.size(); ++k)
      if (n[k] != namings[0][k]) {
        if (n[k] >= 0) ambiguous.insert(n[k]);
        if (namings[0][k] >= 0) ambiguous.insert(namings[0][k]);
      }
  id.ambiguous.assign(ambiguous.begin(), ambiguous.end());
  return id;
}

Percepts perceptsOf(const Detections& d, const Relations& r, const SceneSpec& spec,
                    const Naming& naming) {
  const Domain& dom = spec.domain;
  const int np = dom.numPayloads();
  const Fluents f = fluentsOf(d, r, spec, naming);
  std::vector<int> detection_of(np, -1);
  for (size_t k = 0; k < naming.size(); ++k)
    if (naming[k] >= 0) detection_of[naming[k]] = static_cast<int>(k);
  bool all_known = true;
  double least = 1;
  for (int x = 0; x < np; ++x) {
    all_known = all_known && f.support[x] != kUnknown;
    least = std::min(least, f.confidence[x]);
  }
  const int held = r.held >= 0 ? naming[r.held] : State::kNone;

  Percepts out = pegaso::perceptsOf(dom, State(dom));
  for (Percept& p : out) {
    p.value = PerceptValue::kUnknown;
    p.confidence = 0;
    switch (p.kind) {
      case PerceptKind::kIsOn:
        if (f.support[p.x] != kUnknown) p = with(p, f.support[p.x] == p.y, f.confidence[p.x]);
        break;
      case PerceptKind::kIsHolding:
        if (f.holding_known) p = with(p, held == p.x, f.holding_confidence);
        break;
      case PerceptKind::kIsEEAt:
        if (f.ee != kUnknown) p = with(p, f.ee == p.y, f.ee_confidence);
        break;
      case PerceptKind::kIsClear: {
        bool covered = false;
        double conf = 1;
        for (int x = 0; x < np; ++x)
          if (f.support[x] == p.y) covered = true, conf = f.confidence[x];
        if (covered) {
          p = with(p, false, conf);
        } else if (all_known) {
          p = with(p, true, least);
        } else if (dom.isPayload(p.y) && detection_of[p.y] >= 0 &&
                   d.objects[detection_of[p.y]].top_seen) {
          p = with(p, true, 0.9);
        } else if (dom.isLandmark(p.y) && r.landmark_seen_free[p.y - dom.numPayloads()]) {
          p = with(p, true, 0.9);
        }
        break;
      }
    }
  }
  return out;
}

Percepts agreed(const std::vector<Percepts>& each) {
  if (each.empty()) return {};
  Percepts out = each[0];
  for (size_t i = 1; i < each.size(); ++i)
    for (size_t k = 0; k < out.size(); ++k) {
      if (out[k].value != each[i][k].value) {
        out[k].value = PerceptValue::kUnknown;
        out[k].confidence = 0;
      } else {
        out[k].confidence = std::min(out[k].confidence, each[i][k].confidence);
      }
    }
  return out;
}

}  // namespace pegaso::vision
