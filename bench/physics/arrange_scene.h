// Arranging a world into a given state with the arm configured by the
// planner's inverse kinematics (sim::arrange takes the configuration).
#pragma once

#include <cstdint>
#include <vector>

#include "reasoning/scenario.h"
#include "reasoning/state.h"
#include "sim/world.h"

namespace pegaso::physics {

// The arm configuration (j1..j7) that puts the end effector at t.ee in `w`,
// whose payloads sim::placePayloads has already put where `t` says: the
// pre-grasp pose of a payload or landmark, the home pose for l0, a lifted
// grasp over its ground spot for a held payload at its place, a pose above
// every place's band for lost. Throws std::runtime_error when IK finds none.
std::vector<double> armConfigurationFor(sim::World& w, const Scenario& s, const Towers& t,
                                        uint64_t seed);

// sim::arrange(w, t, armConfigurationFor(...), seed): `w` ends settled in the
// state `t` (the world of scenario `s`). Throws InputError when `t` is no
// state of the scenario.
void arrangeScene(sim::World& w, const Scenario& s, const Towers& t, uint64_t seed);

}  // namespace pegaso::physics
