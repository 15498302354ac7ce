// Calibrating a scenario's vision in physics (docs/scenario-format.md,
// "Sensor model files"): random arrangements of its world, rendered with
// its vision.noise, perceived and scored by bench/physics/sensor_tally.h's SensorTally.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "bench/physics/sensor_tally.h"
#include "bench/scenario/scenario_file.h"

namespace pegaso::physics {

struct SceneCalibration {
  SensorModel model;
  std::array<int64_t, kPerceptKinds> unknown{};  // unknown percepts per kind
  int64_t redrawn = 0;                           // draws the world had no room or arm pose for
};

// `samples` arrangements drawn from `seed` (bench/physics/random_state.h), each
// settled, rendered from s.vision.cameras with s.vision.noise and perceived
// with the true state as the belief. Throws std::runtime_error when draws
// keep finding no room or no arm pose (20 per sample).
SceneCalibration calibrateScene(const ScenarioFile& s, int64_t samples, uint64_t seed,
                                std::vector<double> bin_edges = kDefaultSensorBins);

}  // namespace pegaso::physics
