// Putting a world physically into a given valid state: payloads teleported
// into their towers or onto free ground, the arm configured, a held payload
// welded under the tool, then settled. The arm's configuration comes from
// the caller (sim/ has no inverse kinematics; bench/physics/arrange_scene.h computes
// it with the planner's).
#pragma once

#include <cstdint>
#include <vector>

#include "reasoning/state.h"
#include "sim/world.h"

namespace pegaso::sim {

// The payloads as `t` says, with no stepping and the arm untouched: towers
// upright and centred on their landmarks, resting exactly on what is below;
// every other payload (a held one too) upright on a free ground spot drawn
// from `seed` (sim/realise_ground.h). Any grasp is released. Throws
// InputError when `t` is no state of the world's domain, std::runtime_error
// when the ground has no room left.
void placePayloads(World& w, const Towers& t, uint64_t seed);

// The whole state: placePayloads(w, t, seed), the arm at rest at `arm_qpos`
// (j1..j7) and holding that pose, a held payload moved under the tool tip
// (its top just below it, upright, turned with the tool) and welded there,
// then settle(). The ee's place is wherever `arm_qpos` puts the tool: the
// caller picks it so that EEAt(t.ee) holds. Throws std::invalid_argument
// when `arm_qpos` is not seven values.
void arrange(World& w, const Towers& t, const std::vector<double>& arm_qpos, uint64_t seed);

// The gap between the tool tip and the top of a payload held by arrange (m).
constexpr double kHeldGap = 0.001;

}  // namespace pegaso::sim
