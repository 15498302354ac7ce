// Physical realisation of nature's actions (docs/theory.md, "The true history in
// the simulator"): fall(x) brings x to rest on the ground away from every
// landmark and payload; shift(x, l) displaces x onto landmark l. Moving the
// end effector away (to `lost`) is an arm motion the caller plans and tracks.
#pragma once

#include <random>

#include "sim/world.h"

namespace pegaso::sim {

// Horizontal room kept between a fallen payload and the tool tip (m).
constexpr double kFallKeepOut = 0.08;
// Drops start this far above the surface, and then settle this long (s).
constexpr double kDropHeight = 0.002;
constexpr double kComeToRest = 0.25;

// fall(x): x is released if held and comes to rest upright, turned by a
// random yaw, on a free ground spot (sim/realise_ground.h) at least
// kFallKeepOut from the tool tip, drawn from rng. Returns the physics steps
// taken; throws std::runtime_error when the pallet has no free ground left.
int realiseFall(World& w, int x, std::mt19937_64& rng);

// shift(x, l): x comes to rest upright, centred on landmark l (which must be
// clear). Returns the physics steps taken.
int realiseShift(World& w, int x, PlaceId l);

}  // namespace pegaso::sim
