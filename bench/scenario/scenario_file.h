// Everything a scenario file says, resolved: the world and its theory
// (reasoning/scenario.h) and the settings of the layers that read them.
#pragma once

#include "controller/golog/settings.h"
#include "reasoning/scenario.h"
#include "sim/settings.h"
#include "vision/settings.h"

namespace pegaso {

// The `vision` block: what is rendered, and the noise added before perceiving.
struct VisionSpec : sim::RenderSpec {
  vision::NoiseSpec noise;
  bool operator==(const VisionSpec&) const = default;
};

struct ScenarioFile : Scenario {
  ControllerSpec controller;
  VisionSpec vision;
  sim::SimSpec sim;
  bool operator==(const ScenarioFile&) const = default;
};

}  // namespace pegaso
