// The annotated image of one observation: every view with the outline of
// each detection, its name and geon, the tool tip, and a panel listing the
// relations vision derived.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vision/camera.h"
#include "vision/perceiver.h"

namespace pegaso::vision {

// The views side by side (8-bit BGR) above a panel of the known true
// percepts and the ambiguities.
cv::Mat annotate(const std::vector<View>& views, const Perception& p, const SceneSpec& spec);

}  // namespace pegaso::vision
