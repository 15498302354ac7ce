// The watch over payloads nothing named moved (docs/theory.md, "The true
// history in the simulator"): poses before and after an action, compared.
#include <algorithm>
#include <cmath>

#include "bench/physics/acting.h"

namespace pegaso::physics {

std::vector<PayloadPose> payloadPoses(const sim::World& w) {
  std::vector<PayloadPose> out;
  const mjData* d = w.data();
  for (int b : w.index().payload_body) {
    PayloadPose p;
    std::copy_n(d->xpos + 3 * b, 3, p.position.begin());
    std::copy_n(d->xquat + 4 * b, 4, p.quat.begin());
    out.push_back(p);
  }
  return out;
}

double PayloadPose::distance(const PayloadPose& o) const {
  return std::hypot(position[0] - o.position[0], position[1] - o.position[1],
                    position[2] - o.position[2]);
}

double PayloadPose::angle(const PayloadPose& o) const {
  double dot = 0, norms = 0, other = 0;
  for (int i = 0; i < 4; ++i) {
    dot += quat[i] * o.quat[i];
    norms += quat[i] * quat[i];
    other += o.quat[i] * o.quat[i];
  }
  const double c = std::abs(dot) / std::sqrt(std::max(norms * other, 1e-300));
  return 2 * std::acos(std::min(1.0, c));
}

std::vector<int> explainedMovers(const Action& a, const Outcome& o) {
  std::vector<int> out;
  if (!o.forced && a.type != ActionType::kGoTo) out.push_back(a.x);
  const Exogenous& e = o.exogenous;
  const bool displaced = e.type == ExogenousType::kFall || e.type == ExogenousType::kShift;
  if (displaced && std::find(out.begin(), out.end(), e.x) == out.end()) out.push_back(e.x);
  return out;
}

std::vector<int> unexplainedMoves(const std::vector<PayloadPose>& before,
                                  const std::vector<PayloadPose>& after,
                                  const std::vector<int>& explained) {
  std::vector<int> out;
  for (int x = 0; x < static_cast<int>(before.size()); ++x) {
    if (std::find(explained.begin(), explained.end(), x) != explained.end()) continue;
    if (before[x].distance(after[x]) > kWatchDistance || before[x].angle(after[x]) > kWatchAngle)
      out.push_back(x);
  }
  return out;
}

}  // namespace pegaso::physics
