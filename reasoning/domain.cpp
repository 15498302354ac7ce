#include "reasoning/domain.h"

#include <stdexcept>

namespace pegaso {

Domain::Domain(std::vector<std::string> payloads, std::vector<std::string> landmarks,
               std::vector<Rgb> colors, std::vector<bool> flat_tops)
    : payloads_(std::move(payloads)),
      landmarks_(std::move(landmarks)),
      colors_(std::move(colors)),
      flat_tops_(std::move(flat_tops)) {
  if (!colors_.empty() && colors_.size() != payloads_.size())
    throw std::logic_error("Domain: one colour per payload");
  if (!flat_tops_.empty() && flat_tops_.size() != payloads_.size())
    throw std::logic_error("Domain: one flat-top flag per payload");
  names_ = payloads_;
  names_.insert(names_.end(), landmarks_.begin(), landmarks_.end());
  names_.insert(names_.end(), {"l0", "ground", "lost"});
}

Domain Domain::fromScenario(const Scenario& s) {
  std::vector<std::string> p, l;
  std::vector<Rgb> c;
  std::vector<bool> flat;
  for (auto& x : s.payloads) {
    p.push_back(x.name);
    c.push_back(x.color);
    flat.push_back(hasFlatTop(x.shape));
  }
  std::vector<double> heights, limits;
  for (auto& x : s.payloads) heights.push_back(2 * x.halfHeight());
  for (auto& x : s.landmarks) {
    l.push_back(x.name);
    limits.push_back(x.max_stack);
  }
  Domain d(std::move(p), std::move(l), std::move(c), std::move(flat));
  d.setStacks(std::move(heights), std::move(limits));
  return d;
}

void Domain::setStacks(std::vector<double> heights, std::vector<double> max_stacks) {
  if (heights.size() != payloads_.size() || max_stacks.size() != landmarks_.size())
    throw std::logic_error("Domain: one height per payload, one limit per landmark");
  heights_ = std::move(heights);
  max_stacks_ = std::move(max_stacks);
}

bool Domain::stackFits(PlaceId l, double stack) const {
  // A millimetre's tenth of slack: limits and heights are written in metres.
  return max_stacks_.empty() || !isLandmark(l) || stack <= max_stacks_[l - numPayloads()] + 1e-4;
}

std::optional<PlaceId> Domain::find(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(names_.size()); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

bool Domain::sameColor(PlaceId x, PlaceId y) const {
  if (!isPayload(x) || !isPayload(y)) return false;
  if (colors_.empty()) return false;
  return colors_[x] == colors_[y];
}

bool Domain::flatTop(PlaceId y) const {
  if (isLandmark(y)) return true;
  if (!isPayload(y)) return false;
  return flat_tops_.empty() || flat_tops_[y];
}

}  // namespace pegaso
