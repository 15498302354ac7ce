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
  double top = 0;  // height of what stands there above the pallet's top (m)
};

// Half-height and footprint radius (of the bounding disc) of payload x
// standing upright, from its geom in the model.
double restingHalfHeight(const World& w, int x);
double footprintRadius(const World& w, int x);
// The same from a payload's description, before there is a model.
double footprintRadius(const PayloadSpec& p);

// The footprints of every payload but `except`, where they are now (a held
// payload is in the air and takes no room).
std::vector<Disc> payloadFootprints(const World& w, int except);

// The gripper's widest part (the flange of assets/arm.xml, radius 0.04 m) and
// the room it needs from every payload it does not grasp: the planner's
// clearance (controller/planner/collision.h, 2 cm) and 5 mm for tracking
// (docs/design.md, "Motions").
constexpr double kToolRadius = 0.04;
constexpr double kGraspRoom = 0.025;

// Whether a footprint of `radius` centred at (x, y) is on free ground:
// kGroundClearance inside the pallet's edge, within the arm's reach ring
// (kArmMinReach + 0.05 .. kArmMaxReach - 0.05), and where a gripper can come
// down on it or on any disc in `taken` (each at least kToolRadius wide)
// kGraspRoom clear of the other and of every landmark slot, and where no
// disc nearer the base stands taller than the arm reaches past
// (shadowHeight of sim/arm_geometry.h).
bool isFreeGround(const Places& places, double radius, const std::vector<Disc>& taken, double x,
                  double y);

// A spot of free ground (isFreeGround) for a footprint of `radius`, drawn
// uniformly over the pallet by rejection from rng; nullopt when 20000 draws
// found none.
std::optional<std::array<double, 2>> freeGroundSpot(const Places& places, double radius,
                                                    const std::vector<Disc>& taken,
                                                    std::mt19937_64& rng);

// Puts payload x at rest (zero velocity), upright, turned by yaw about z,
// its centre at `centre`. Leaves mj_forward to the caller.
void teleportPayload(World& w, int x, const Vec3& centre, double yaw = 0.0);

}  // namespace pegaso::sim
