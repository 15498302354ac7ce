#include "vision/score.h"

#include <cstdio>
#include <stdexcept>

namespace pegaso::vision {
namespace {

int column(PerceptValue v) {
  return v == PerceptValue::kTrue ? 0 : v == PerceptValue::kFalse ? 1 : 2;
}

}  // namespace

const char* kindName(PerceptKind kind) {
  switch (kind) {
    case PerceptKind::kIsOn:
      return "isOn";
    case PerceptKind::kIsHolding:
      return "isHolding";
    case PerceptKind::kIsEEAt:
      return "isEEAt";
    case PerceptKind::kIsClear:
      return "isClear";
  }
  return "?";
}

void Confusion::add(const Percepts& truth, const Percepts& perceived) {
  if (truth.size() != perceived.size())
    throw std::logic_error("Confusion::add: percept lists of different atoms");
  for (size_t i = 0; i < truth.size(); ++i) {
    const Percept &t = truth[i], &p = perceived[i];
    if (t.kind != p.kind || t.x != p.x || t.y != p.y || !t.known())
      throw std::logic_error("Confusion::add: percept lists of different atoms");
    ++n_[static_cast<int>(t.kind)][column(t.value)][column(p.value)];
  }
}

void Confusion::add(const Confusion& other) {
  for (size_t k = 0; k < n_.size(); ++k)
    for (size_t t = 0; t < n_[k].size(); ++t)
      for (size_t p = 0; p < n_[k][t].size(); ++p) n_[k][t][p] += other.n_[k][t][p];
}

long Confusion::count(PerceptKind kind, int truth, int perceived) const {
  return n_[static_cast<int>(kind)][truth ? 0 : 1][perceived == 1 ? 0 : perceived == 0 ? 1 : 2];
}

double Confusion::precision(PerceptKind kind) const {
  const auto& c = n_[static_cast<int>(kind)];
  const long said = c[0][0] + c[1][0];
  return said ? static_cast<double>(c[0][0]) / said : 1.0;
}

double Confusion::recall(PerceptKind kind) const {
  const auto& c = n_[static_cast<int>(kind)];
  const long positives = c[0][0] + c[0][1] + c[0][2];
  return positives ? static_cast<double>(c[0][0]) / positives : 1.0;
}

long Confusion::atoms() const {
  long n = 0;
  for (const auto& k : n_)
    for (const auto& t : k)
      for (long v : t) n += v;
  return n;
}

std::string Confusion::table() const {
  std::string out =
      "percept    true:1->1   1->0   1->?  false:0->1   0->0   0->?  precision  recall\n";
  for (int k = 0; k < 4; ++k) {
    const auto kind = static_cast<PerceptKind>(k);
    const auto& c = n_[k];
    char line[160];
    std::snprintf(line, sizeof line, "%-10s %10ld %6ld %6ld %11ld %6ld %6ld %10.4f %7.4f\n",
                  kindName(kind), c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2],
                  precision(kind), recall(kind));
    out += line;
  }
  return out;
}

}  // namespace pegaso::vision
