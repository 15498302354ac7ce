#include "sim/layout.h"

#include <cmath>
#include <random>

#include "reasoning/error.h"
#include "sim/arm_geometry.h"
#include "sim/realise_ground.h"

namespace pegaso::sim {
std::vector<Vec3> initialPositions(const Scenario& s, uint64_t seed) {
  std::vector<Vec3> pos(s.payloads.size(), Vec3{0, 0, 0});
  auto index = [&](const std::string& name) {
    for (size_t i = 0; i < s.payloads.size(); ++i)
      if (s.payloads[i].name == name) return i;
    throw InputError("unknown payload '" + name + "' in the initial state", s.file);
  };
  // Towers: each payload centred on the landmark, on top of the one below;
  // each takes ground room at its landmark up to its top (freeGroundSpot).
  std::vector<Disc> taken;
  for (const auto& [landmark, stack] : s.initial_towers) {
    const LandmarkSpec* l = s.landmark(landmark);
    if (!l) throw InputError("unknown landmark '" + landmark + "' in the initial state", s.file);
    double z = 0;
    for (const auto& name : stack) {
      size_t i = index(name);
      double h = s.payloads[i].halfHeight();
      pos[i] = {l->at[0], l->at[1], z + h};
      z += 2 * h;
      taken.push_back({l->at[0], l->at[1], footprintRadius(s.payloads[i]), z});
    }
  }
  // Ground: where a fallen payload may come to rest.
  Places places;
  places.pallet = {s.pallet.at[0], s.pallet.at[1], s.pallet.size[0] / 2, s.pallet.size[1] / 2};
  for (const auto& l : s.landmarks)
    places.landmarks.push_back({l.at[0], l.at[1], l.size[0], l.size[1]});
  std::mt19937_64 rng(seed);
  for (const auto& name : s.initial_ground) {
    const size_t i = index(name);
    const double r = footprintRadius(s.payloads[i]);
    const auto spot = freeGroundSpot(places, r, taken, rng);
    if (!spot)
      throw InputError("no free, reachable room on the pallet for ground payload '" + name + "'",
                       s.file);
    pos[i] = {(*spot)[0], (*spot)[1], s.payloads[i].halfHeight()};
    taken.push_back({(*spot)[0], (*spot)[1], r});
  }
  return pos;
}

}  // namespace pegaso::sim
