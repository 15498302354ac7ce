// What lies under a PhysicsWorld (bench/physics/physics_world.h): the
// simulator, the Actor, the renderer and the perceiver. Private to
// bench/physics/, its tests and the benchmarks that time raw stepping and
// rendering against a run (README.md, Layout).
#pragma once

#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "bench/physics/acting.h"
#include "bench/physics/clip_recorder.h"
#include "bench/physics/physics_world.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "vision/camera.h"
#include "vision/perceiver.h"

namespace pegaso::physics {

// The last observation, kept for a report: the views as vision got them and
// its perception (detections, relations, namings, percepts).
struct LastObservation {
  std::vector<vision::View> views;
  vision::Perception perception;
};

struct PhysicsWorld::Impl {
  Impl(const ScenarioFile& s, uint64_t seed);

  ScenarioFile s;
  uint64_t seed;
  SetupSeconds setup;
  sim::World world;
  Actor actor;
  sim::Renderer renderer;
  vision::Perceiver perceiver;
  std::mt19937_64 noise_rng;  // the sensor noise's own stream
  std::vector<ActionReport> reports;
  PhysicsWorldCounts counts;
  monitor::StageSeconds seconds;
  std::optional<LastObservation> last;
  std::unique_ptr<ClipRecorder> clips;  // while filming
};

// The simulator under a physics world, for tests that break it (a diverged
// state) and benchmarks that step copies of it.
struct PhysicsWorldInternals {
  static sim::World& simWorld(PhysicsWorld& w) { return w.impl_->world; }
};

}  // namespace pegaso::physics
