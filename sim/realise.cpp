#include "sim/realise.h"

#include <cmath>
#include <stdexcept>

#include "reasoning/injector.h"
#include "sim/executor.h"
#include "sim/realise_ground.h"

namespace pegaso::sim {

int realiseFall(World& w, int x, std::mt19937_64& rng) {
  if (w.held() == x) w.releaseGrasp();
  std::vector<Disc> taken = payloadFootprints(w, x);
  const Vec3 ee = w.eePosition();
  taken.push_back({ee[0], ee[1], kFallKeepOut});
  const double r = footprintRadius(w, x);
  auto spot = freeGroundSpot(w.index().places, r, taken, rng);
  if (!spot) throw std::runtime_error("fall: no free ground left for " + w.domain().name(x));
  const double yaw = 2 * M_PI * uniform01(rng);
  const double z = w.index().places.pallet_top + restingHalfHeight(w, x) + kDropHeight;
  teleportPayload(w, x, {(*spot)[0], (*spot)[1], z}, yaw);
  mj_forward(w.model(), w.data());
  return hold(w, kComeToRest);
}

int realiseShift(World& w, int x, PlaceId l) {
  const Domain& d = w.domain();
  if (!d.isLandmark(l)) throw std::invalid_argument("shift: not a landmark");
  if (w.held() == x) w.releaseGrasp();
  const Region& slot = w.index().places.landmarks[l - d.numPayloads()];
  const double z = w.index().places.pallet_top + restingHalfHeight(w, x) + kDropHeight;
  teleportPayload(w, x, {slot.x, slot.y, z});
  mj_forward(w.model(), w.data());
  return hold(w, kComeToRest);
}

}  // namespace pegaso::sim
