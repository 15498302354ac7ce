// The physics world behind the monitor's world seam (controller/monitor/world.h,
// docs/design.md "Data flow"): actions are executed by the Actor (planner,
// failure injector, realisation and truth check, bench/physics/acting.h) in a settled
// MuJoCo world; observing renders every camera of the scenario, adds its
// sensor noise and perceives from the images alone. This header shows
// neither MuJoCo nor OpenCV: what lies under the seam is
// bench/physics/internal/physics_world_impl.h's.
//
// Vision is given no belief: the seam's observe() has none, and the true
// state is the simulator's, which vision never reads (docs/design.md,
// "Layers"). Payloads that look alike are therefore reported as the images
// show them: what their namings disagree on is unknown, and diagnosis
// decides between them by the histories' probabilities.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/physics/action_report.h"
#include "bench/physics/clips.h"
#include "bench/scenario/scenario_file.h"
#include "controller/monitor/world.h"
#include "reasoning/percept.h"

namespace pegaso::physics {

// One camera's images of an observation, as PNG bytes: the frame vision was
// given (noise included) and the same frame annotated with what vision made
// of all of them (vision/annotate.h).
struct CameraImages {
  std::string camera;
  std::string raw_png;
  std::string annotated_png;
};

// Counts of what a run used, for comparing it with raw physics and rendering.
struct PhysicsWorldCounts {
  long physics_steps = 0;  // physics steps of every executed action (settling excluded)
  int actions = 0;         // actions executed
  int observations = 0;    // observe() calls
  int frames = 0;          // frames rendered (observations x cameras)
};

// Building the world, before the closed loop starts (not in truth().seconds).
struct SetupSeconds {
  // The model compiled and the data placed, or a settled world copied
  // (docs/design.md, "Monte Carlo"); then settle is 0.
  double build = 0;
  double settle = 0;  // sim::kSettleSteps physics steps
};

class PhysicsWorld : public monitor::World {
 public:
  // Builds the world of `s` with ground payloads placed by `seed` and
  // settles it; the Actor injects `s.injected()` from `seed`. Throws
  // InputError when the ground payloads find no room, sim::MujocoError when
  // the model does not compile or OSMesa cannot start, monitor::WorldFault
  // when physics diverged while settling.
  PhysicsWorld(const ScenarioFile& s, uint64_t seed);
  ~PhysicsWorld() override;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // monitor::World. execute throws monitor::WorldFault naming the
  // action when physics diverged, MuJoCo reported an error, or a motion that
  // must exist found no path (ActionReport::planned false); the world is not
  // to be used after a fault.
  void execute(const Action& a) override;
  monitor::Observation observe() override;
  monitor::Truth truth() const override;

  // Beyond the seam, for the bench's record.
  const ScenarioFile& scenario() const;
  uint64_t seed() const;
  const Domain& domain() const;
  // The true state at the start (settled), from physics.
  const State& trueInitial() const;
  // Every executed action's report, in order.
  const std::vector<ActionReport>& reports() const;
  // Every realisation mismatch as the Actor records it (both states, index).
  const std::vector<monitor::Mismatch>& mismatches() const;
  const PhysicsWorldCounts& counts() const;
  const SetupSeconds& setupSeconds() const;
  // The last observation's percepts, or null before the first.
  const Percepts* lastPercepts() const;
  // The last observation's images, one per camera in the scenario's order
  // (empty before the first observation). Encoding is not timed in any stage.
  std::vector<CameraImages> lastImages() const;
  // From now on, films every camera of the scenario while actions execute
  // (bench/physics/clips.h): clips from this call to the next takeClips(),
  // then from each takeClips() to the next. Filming reads the world and
  // changes nothing of the run. Throws std::runtime_error when the encoder
  // cannot start.
  void recordClips(ClipOptions options = {});
  // The clips since recordClips() or the last takeClips(), finished, and new
  // ones begun; nothing when not filming.
  std::optional<TaskClips> takeClips();
  // Wall time spent filming so far (s; counted in truth().seconds.render).
  double filmingSeconds() const;
  // All cameras' annotated frames side by side above the panel of relations
  // vision derived, as PNG (empty before the first observation).
  std::string lastAnnotatedPng() const;

 private:
  friend struct PhysicsWorldInternals;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pegaso::physics
