// The world of each run of a scenario, by its kind: the one place that
// chooses between the physics world and the model world.
#pragma once

#include <string>

#include "bench/loop/closed_loop.h"
#include "bench/scenario/scenario_file.h"

namespace pegaso::physics {

// "physics": a PhysicsWorld of scenario `s` (which must outlive the
// factory), built one at a time (MuJoCo's renderer loads its OpenGL entry
// points into process-wide pointers as it makes a context; stepping,
// rendering and perceiving run in parallel); "model": loop::modelWorlds.
loop::WorldFactory worldFactory(const ScenarioFile& s, const std::string& world);

}  // namespace pegaso::physics
