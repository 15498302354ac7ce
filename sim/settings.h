// What a scenario sets for the simulator and the renderer (its `sim` block,
// and the cameras and image size of its `vision` block).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace pegaso::sim {

struct SimSpec {
  double timestep = 0.002;
  std::array<double, 3> gravity{0, 0, -9.81};
  // Resting payloads sleep (sim/sleep.h); false steps every payload always,
  // bit for bit as before sleeping existed.
  bool sleep = true;
  bool operator==(const SimSpec&) const = default;
};

// The cameras rendered after each observation and their image size (pixels).
struct RenderSpec {
  std::vector<std::string> cameras{"top", "side"};
  int width = 640;
  int height = 480;
  bool operator==(const RenderSpec&) const = default;
};

}  // namespace pegaso::sim
