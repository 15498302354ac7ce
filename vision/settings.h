// What a scenario sets for the vision: the noise added to rendered images
// before they are perceived (its `vision.noise` block).
#pragma once

namespace pegaso::vision {

struct NoiseSpec {
  double rgb_sigma = 0;
  double depth_sigma = 0;
  bool operator==(const NoiseSpec&) const = default;
};

}  // namespace pegaso::vision
