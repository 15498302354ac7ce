// Acting in the MuJoCo world: the local planner (controller/) plugged into
// the world (sim/). Motions pass between them as plain data.
#pragma once

#include <vector>

#include "controller/planner.h"
#include "sim/executor.h"
#include "sim/world.h"

namespace pegaso {

// Planner options that agree with the world's places (sim/truth.h): goTo
// hovers kApproachClearance above a top, the home pose is l0, the end
// effector is lost above kAtAbove.
controller::PlannerOptions plannerOptionsFor(const sim::World& w);

// What the planner needs of the world now: its qpos and the held payload
// with its weld offset (the payload's body in the gripper's frame).
controller::PlanningScene planningScene(const sim::World& w);

// A planned motion as the world's executor takes it.
sim::ArmMotion toArmMotion(const controller::Motion& m, int payload);

}  // namespace pegaso
