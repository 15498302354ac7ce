// The glue between the simulator and vision: rendered frames become vision
// views, and the world's fixed appearance (the arm's colours, the tool's
// size, the places of the EEAt rule) becomes what vision knows of the scene.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "bench/scenario/scenario_file.h"
#include "reasoning/state.h"
#include "sim/frame.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "vision/camera.h"
#include "vision/scene.h"

namespace pegaso::physics {

// The frame as a view: RGB to BGR, depth as CV_32F (copied).
vision::View toView(const sim::Frame& f);

// The scenario's descriptions, with the effector's colour, the tool's
// radius and the background colours read from the world's model, and the
// EEAt rule of sim/truth.h with the world's home tip.
vision::SceneSpec visionScene(const Scenario& s, const sim::World& w);

// The renderer of the scenario's views: its buffer is their size (the same
// pixels as the model's larger buffer, less of it to clear and resolve).
sim::RenderOptions viewRendering(const ScenarioFile& s);

// The scenario's cameras (vision.cameras at vision.width x height) as
// views of the world now; with `rng`, the scenario's vision.noise is added
// from it (vision/noise.h).
std::vector<vision::View> renderViews(sim::Renderer& r, sim::World& w, const ScenarioFile& s,
                                      std::mt19937_64* rng = nullptr);

}  // namespace pegaso::physics
