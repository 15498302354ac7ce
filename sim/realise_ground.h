// Where a payload can be put down off every landmark: free spots of the
// pallet surface, and teleporting a payload to rest somewhere.
#pragma once

#include <array>
#include <optional>
#include <random>
#include <vector>

#include "sim/world.h"

namespace pegaso::sim {

// A disc of the pallet plane that a new spot must keep clear of.
struct Disc {
  double x = 0, y = 0, r = 0;
};

// Half-height and footprint radius (of the bounding disc) of payload x
// standing upright, from its geom in the model.
double restingHalfHeight(const World& w, int x);
double footprintRadius(const World& w, int x);

// The footprints of every payload but `except`, where they are now (a held
// payload is in the air and takes no room).
std::vector<Disc> payloadFootprints(const World& w, int except);

// A spot for a footprint of `radius` on the pallet's surface: kGroundClearance
// inside its edge and from every landmark slot and every disc in `taken`,
// within the arm's reach ring (kArmMinReach + 0.05 .. kArmMaxReach - 0.05).
// Drawn uniformly by rejection from rng; nullopt when 20000 draws found none.
std::optional<std::array<double, 2>> freeGroundSpot(const Places& places, double radius,
                                                    const std::vector<Disc>& taken,
                                                    std::mt19937_64& rng);

// Puts payload x at rest (zero velocity), upright, turned by yaw about z,
// its centre at `centre`. Leaves mj_forward to the caller.
void teleportPayload(World& w, int x, const Vec3& centre, double yaw = 0.0);

}  // namespace pegaso::sim
