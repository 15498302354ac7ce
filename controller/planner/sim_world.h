// What the planner takes from a simulated world: options that agree with
// its places (sim/truth.h: goTo hovers kApproachClearance above a top, the
// home pose is l0, the end effector is lost above kAtAbove), and the
// planning scene now.
#pragma once

#include "controller/planner/planner.h"
#include "sim/world.h"

namespace pegaso::planner {

PlannerOptions plannerOptionsFor(const sim::World& w);

// The world's qpos and the held payload with its weld offset (the payload's
// body in the gripper's frame).
PlanningScene planningScene(const sim::World& w);

}  // namespace pegaso::planner
