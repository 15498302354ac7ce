// Where the payloads start: the scenario's towers stacked on their
// landmarks, and its ground payloads scattered on the free pallet surface.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reasoning/scenario.h"

namespace pegaso::sim {

using Vec3 = std::array<double, 3>;

// Clearance kept between a ground payload's footprint and every landmark
// slot or other payload, and from the pallet's edge (m).
constexpr double kGroundClearance = 0.02;

// Body centre of every payload (scenario order), upright and axis-aligned,
// resting exactly on its support. Towers stand centred on their landmarks.
// Ground payloads go where a fallen one may come to rest (freeGroundSpot of
// sim/realise_ground.h: within the arm's reach, with room for the gripper
// beside every slot and payload), drawn by rejection from a std::mt19937_64
// seeded with `seed`. Throws InputError (naming the scenario file) when a
// ground payload finds no room.
std::vector<Vec3> initialPositions(const Scenario& s, uint64_t seed);

}  // namespace pegaso::sim
