#include "sim/arrange.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "sim/realise_ground.h"

namespace pegaso::sim {

void placePayloads(World& w, const Towers& t, uint64_t seed) {
  const Domain& d = w.domain();
  const State s = State::fromTowers(d, t);
  w.releaseGrasp();
  std::vector<Disc> taken;
  // Towers: bottom first, each centred on the landmark.
  for (int j = 0; j < d.numLandmarks(); ++j) {
    const Region& l = w.index().places.landmarks[j];
    double z = w.index().places.pallet_top;
    for (PlaceId below = d.landmark(j), x = 0; x < d.numPayloads();) {
      if (!s.on(x, below)) {
        ++x;
        continue;
      }
      const double h = restingHalfHeight(w, x);
      teleportPayload(w, x, {l.x, l.y, z + h});
      taken.push_back({l.x, l.y, footprintRadius(w, x)});
      z += 2 * h;
      below = x;
      x = 0;
    }
  }
  // Everything else on free ground, in payload order, from the seed.
  std::mt19937_64 rng(seed);
  for (int x = 0; x < d.numPayloads(); ++x) {
    if (d.isLandmark(s.bottom(d, x))) continue;
    const double r = footprintRadius(w, x);
    auto spot = freeGroundSpot(w.index().places, r, taken, rng);
    if (!spot) throw std::runtime_error("arrange: no free ground left for " + d.name(x));
    teleportPayload(
        w, x, {(*spot)[0], (*spot)[1], w.index().places.pallet_top + restingHalfHeight(w, x)});
    taken.push_back({(*spot)[0], (*spot)[1], r});
  }
  mj_forward(w.model(), w.data());
}

void arrange(World& w, const Towers& t, const std::vector<double>& arm_qpos, uint64_t seed) {
  if (arm_qpos.size() != static_cast<size_t>(kArmJoints))
    throw std::invalid_argument("arrange: the arm configuration needs seven joint values");
  placePayloads(w, t, seed);
  std::array<double, kArmJoints> q;
  std::copy(arm_qpos.begin(), arm_qpos.end(), q.begin());
  w.teleportArm(q);
  if (!t.holding.empty()) {
    const int x = *w.domain().find(t.holding);
    // Under the tool: the site's z axis points out of the tool.
    const mjtNum* p = w.data()->site_xpos + 3 * w.index().ee_site;
    const mjtNum* R = w.data()->site_xmat + 9 * w.index().ee_site;
    const double down = kHeldGap + restingHalfHeight(w, x);
    const double yaw = std::atan2(R[3], R[0]);
    teleportPayload(w, x, {p[0] + R[2] * down, p[1] + R[5] * down, p[2] + R[8] * down}, yaw);
    mj_forward(w.model(), w.data());
    w.engageGrasp(x);
  }
  w.settle();
}

}  // namespace pegaso::sim
