// Placing a fixed camera so that a set of points fills its view.
#pragma once

#include <vector>

#include "sim/layout.h"

namespace pegaso::sim {

// A MuJoCo camera's pose: position and its x (image right) and y (image up)
// axes in the world; it looks along -(x × y).
struct CameraPose {
  Vec3 pos, x, y;
};

// The camera looking at `target` from direction `dir` (target to camera),
// image up towards world +z (towards +y when `dir` is vertical), at the
// nearest distance where every point lies within 90% of the view of
// vertical field `fovy` (radians) and width/height `aspect`.
CameraPose fitCamera(const Vec3& target, const Vec3& dir, double fovy, double aspect,
                     const std::vector<Vec3>& points);

}  // namespace pegaso::sim
