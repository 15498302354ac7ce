// The closed loop of a scenario as every command runs it (docs/design.md,
// "Data flow"): the domain, task library, goal and models built from the
// scenario file, the monitor's settings (its controller block, diagnosis
// preference, sensor model and looks), the monitor, and the world of each
// run from a factory. `run`, the Monte Carlo's trials, `sweep` and the tests'
// fixture all build their loop here, so that none can drift from another.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "bench/scenario/scenario_file.h"
#include "controller/golog/goal.h"
#include "controller/golog/interpreter.h"
#include "controller/monitor/monitor.h"
#include "controller/monitor/world.h"
#include "reasoning/domain.h"
#include "reasoning/failure_model.h"
#include "reasoning/state.h"

namespace pegaso::loop {

// Builds the world of one run for the loop's domain and a seed; called from
// several threads at once (each with its own loop) by the Monte Carlo.
using WorldFactory = std::function<std::unique_ptr<monitor::World>(const Domain& d, uint64_t seed)>;

// The model world (controller/monitor/model_world.h) of scenario `s`, which
// must outlive the factory: the scenario's injection model from its initial
// state. The physics world's factory is bench/physics/world_factory.h's.
WorldFactory modelWorlds(const ScenarioFile& s);

// The monitor's settings of scenario `s`: its controller block and diagnosis
// preference, and vision.sensor_model's likelihoods (exact when it gives
// none) with the look settings.
monitor::MonitorSettings monitorSettings(const ScenarioFile& s);

class ClosedLoop {
 public:
  // `s` must outlive the loop. Throws InputError as the scenario's library,
  // goal or models do.
  ClosedLoop(const ScenarioFile& s, WorldFactory worlds);
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  // The world of a run with seed `seed`; throws what the factory throws.
  std::unique_ptr<monitor::World> world(uint64_t seed) const { return worlds_(d, seed); }

  // A monitor over this loop with `settings` as they are now; it borrows
  // the loop's library, goal and model.
  monitor::Monitor monitor() const;

  // A fresh monitor's run over `w` from the scenario's initial state.
  monitor::RunResult run(
      monitor::World& w,
      const std::function<void(const monitor::TaskRecord&)>& after_task = {}) const;

  const ScenarioFile& s;
  const Domain d;
  const golog::Library lib;
  const golog::Goal goal;
  const FailureModel model;      // believed: the prior of diagnosis and EP
  const FailureModel injection;  // what the world injects
  const bool injects_model;      // the injection model is the believed one
  const State initial;
  // monitorSettings(s); a test may change them before monitor() or run().
  monitor::MonitorSettings settings;

 private:
  WorldFactory worlds_;
};

}  // namespace pegaso::loop
