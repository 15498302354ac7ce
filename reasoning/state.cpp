#include "reasoning/state.h"

#include <algorithm>
#include <cstring>

#include "reasoning/error.h"

namespace pegaso {

State::State(const Domain& d)
    : on_(d.numPayloads(), static_cast<int8_t>(d.ground())),
      holding_(kNone),
      ee_(static_cast<int8_t>(d.l0())) {
  if (d.numPlaces() > 127) throw std::logic_error("State: at most 124 objects");
}

State State::fromTowers(const Domain& d, const Towers& t) {
  State s(d);
  std::vector<int> seen(d.numPayloads(), 0);
  auto payload = [&](const std::string& n) {
    auto id = d.find(n);
    if (!id || !d.isPayload(*id)) throw InputError("state: '" + n + "' is not a payload");
    if (seen[*id]++) throw InputError("state: payload '" + n + "' appears twice");
    return *id;
  };
  for (auto& [l, stack] : t.towers) {
    auto base = d.find(l);
    if (!base || !d.isLandmark(*base)) throw InputError("state: '" + l + "' is not a landmark");
    PlaceId below = *base;
    for (auto& n : stack) {
      int x = payload(n);
      s.setOn(x, below);
      below = x;
    }
  }
  for (auto& n : t.ground) s.setOn(payload(n), d.ground());
  if (!t.holding.empty()) {
    int x = payload(t.holding);
    s.setOn(x, kHeld);
    s.setHolding(x);
  }
  for (int x = 0; x < d.numPayloads(); ++x)
    if (!seen[x]) throw InputError("state: payload '" + d.name(x) + "' is missing");
  auto ee = d.find(t.ee);
  if (!ee || *ee == d.ground())
    throw InputError("state: ee '" + t.ee + "' is not a payload, landmark, l0 or lost");
  s.setEE(*ee);
  // Two payloads directly on one support (other than ground) is no state.
  for (int x = 0; x < d.numPayloads(); ++x)
    for (int y = x + 1; y < d.numPayloads(); ++y)
      if (s.on_[x] == s.on_[y] && s.on_[x] != d.ground() && s.on_[x] != kHeld)
        throw InputError("state: '" + d.name(x) + "' and '" + d.name(y) + "' on one support");
  return s;
}

State State::initial(const Domain& d, const Scenario& s) {
  Towers t;
  t.towers = s.initial_towers;
  t.ground = s.initial_ground;
  return fromTowers(d, t);
}

Towers State::toTowers(const Domain& d) const {
  Towers t;
  for (int j = 0; j < d.numLandmarks(); ++j) {
    std::vector<std::string> stack;
    PlaceId below = d.landmark(j);
    for (bool found = true; found;) {
      found = false;
      for (int x = 0; x < numPayloads(); ++x)
        if (on_[x] == below) {
          stack.push_back(d.name(x));
          below = x;
          found = true;
          break;
        }
    }
    if (!stack.empty()) t.towers.emplace_back(d.name(d.landmark(j)), std::move(stack));
  }
  for (int x = 0; x < numPayloads(); ++x)
    if (on_[x] == d.ground()) t.ground.push_back(d.name(x));
  t.holding = holding_ == kNone ? "" : d.name(holding_);
  t.ee = d.name(ee_);
  return t;
}

std::string State::toString(const Domain& d) const {
  Towers t = toTowers(d);
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + v[i] + "\"";
    return s + "]";
  };
  std::string s = "{\"towers\": {";
  for (size_t i = 0; i < t.towers.size(); ++i)
    s += (i ? ", \"" : "\"") + t.towers[i].first + "\": " + list(t.towers[i].second);
  s += "}, \"ground\": " + list(t.ground) + ", \"holding\": ";
  s += t.holding.empty() ? "null" : "\"" + t.holding + "\"";
  return s + ", \"ee\": \"" + t.ee + "\"}";
}

bool State::clear(PlaceId y) const {
  return std::find(on_.begin(), on_.end(), static_cast<int8_t>(y)) == on_.end();
}

PlaceId State::bottom(const Domain& d, int x) const {
  PlaceId p = x;
  for (int guard = 0; d.isPayload(p) && guard <= numPayloads(); ++guard) p = on_[p];
  return p;
}

void State::pack(int8_t* out) const {
  std::memcpy(out, on_.data(), on_.size());
  out[on_.size()] = holding_;
  out[on_.size() + 1] = ee_;
}

void State::unpack(const int8_t* in) {
  std::memcpy(on_.data(), in, on_.size());
  holding_ = in[on_.size()];
  ee_ = in[on_.size() + 1];
}

size_t State::hash() const {
  size_t h = 1469598103934665603ull;
  auto mix = [&](int8_t v) { h = (h ^ static_cast<uint8_t>(v)) * 1099511628211ull; };
  for (auto v : on_) mix(v);
  mix(holding_);
  mix(ee_);
  return h;
}

}  // namespace pegaso
