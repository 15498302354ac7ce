#include "controller/monitor/truth.h"

#include <algorithm>

namespace pegaso::monitor {

StageSeconds& StageSeconds::operator+=(const StageSeconds& o) {
  physics += o.physics;
  planning += o.planning;
  render += o.render;
  vision += o.vision;
  reasoning += o.reasoning;
  return *this;
}

StageSeconds StageSeconds::operator-(const StageSeconds& before) const {
  StageSeconds s;
  s.physics = physics - before.physics;
  s.planning = planning - before.planning;
  s.render = render - before.render;
  s.vision = vision - before.vision;
  s.reasoning = reasoning - before.reasoning;
  return s;
}

std::vector<std::string> Mismatch::payloads(const Domain& d) const {
  std::vector<std::string> out;
  for (int x = 0; x < d.numPayloads(); ++x) {
    const bool held_e = expected.holding() == x, held_p = physical.holding() == x;
    if (held_e != held_p || expected.support(x) != physical.support(x)) out.push_back(d.name(x));
  }
  for (const std::string& x : moved)
    if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
  return out;
}

std::string Mismatch::message(const Domain& d) const {
  std::string names;
  for (const std::string& x : moved) names += (names.empty() ? "" : ", ") + x;
  std::string out = "after " + action + " (action " + std::to_string(index + 1) + "): ";
  if (!(expected == physical))
    out += "the true history reaches " + expected.toString(d) + ", physics shows " +
           physical.toString(d) + (names.empty() ? "" : "; ");
  if (!names.empty()) out += names + " moved with no step naming them";
  return out;
}

}  // namespace pegaso::monitor
