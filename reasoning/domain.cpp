#include "reasoning/domain.h"

#include <stdexcept>

namespace pegaso {

Domain::Domain(std::vector<std::string> payloads, std::vector<std::string> landmarks,
               std::vector<Rgb> colors)
    : payloads_(std::move(payloads)), landmarks_(std::move(landmarks)), colors_(std::move(colors)) {
  if (!colors_.empty() && colors_.size() != payloads_.size())
    throw std::logic_error("Domain: one colour per payload");
  names_ = payloads_;
  names_.insert(names_.end(), landmarks_.begin(), landmarks_.end());
  names_.insert(names_.end(), {"l0", "ground", "lost"});
}

Domain Domain::fromScenario(const Scenario& s) {
  std::vector<std::string> p, l;
  std::vector<Rgb> c;
  for (auto& x : s.payloads) {
    p.push_back(x.name);
    c.push_back(x.color);
  }
  for (auto& x : s.landmarks) l.push_back(x.name);
  return Domain(std::move(p), std::move(l), std::move(c));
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

}  // namespace pegaso
