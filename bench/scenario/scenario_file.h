// Everything a scenario file says, resolved: the world and its theory
// (reasoning/scenario.h) and the settings of the layers that read them.
#pragma once

#include <string>

#include "controller/golog/reachability.h"
#include "controller/golog/settings.h"
#include "reasoning/scenario.h"
#include "reasoning/sensor_model.h"
#include "sim/settings.h"
#include "vision/settings.h"

namespace pegaso {

// The `vision` block: what is rendered, the noise added before perceiving,
// and the likelihoods of the percepts (docs/scenario-format.md).
struct VisionSpec : sim::RenderSpec {
  vision::NoiseSpec noise;
  // vision.sensor_model as written, relative to the scenario's folder or
  // absolute; empty when the block gives none.
  std::string sensor_model_file;
  // The model it holds, loaded and validated; exact when there is none.
  SensorModel sensor_model = SensorModel::exact();
  bool operator==(const VisionSpec&) const = default;
};

struct ScenarioFile : Scenario {
  golog::ControllerSpec controller;
  VisionSpec vision;
  sim::SimSpec sim;
  // What the loader proved of the goal under ideal outcomes (docs/scenario-format.md,
  // "Reaching the goal"): reached, with the shortest sequence of tasks, or unproven.
  golog::Reachability reach;
  // Its one-line warning when the search gave up or the goal needs more than
  // max_tasks tasks ("file:line: warning: …"), else empty.
  std::string reach_warning;
  bool operator==(const ScenarioFile&) const = default;
};

}  // namespace pegaso
