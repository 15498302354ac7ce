// The vision pipeline: RGB-D views in, percepts out. Colour classes,
// points, detections, relations, names, percepts; with nothing but the
// images, their cameras and what the scene spec describes.
#pragma once

#include <optional>
#include <vector>

#include "reasoning/percept.h"
#include "reasoning/state.h"
#include "vision/camera.h"
#include "vision/cloud.h"
#include "vision/color_classes.h"
#include "vision/detect.h"
#include "vision/identify.h"
#include "vision/relations.h"
#include "vision/scene.h"

namespace pegaso::vision {

struct PerceiverOptions {
  ColorOptions color;
  CloudOptions cloud;
  DetectOptions detect;
  RelationOptions relations;
  IdentifyOptions identify;
};

// One observation: the percepts and how vision came to them.
struct Perception {
  // Every atom of pegaso::perceptsOf, each 0, 1 or unknown with a confidence.
  Percepts percepts;
  // The state the known percepts fix, when they fix all of it.
  std::optional<State> state;
  Cloud cloud;
  Detections detections;
  Relations relations;
  Identification identification;
  // The naming the percepts' known values follow (the first of the equally
  // good ones): per detection its payload or -1.
  Naming naming;
};

class Perceiver {
 public:
  explicit Perceiver(SceneSpec spec, PerceiverOptions options = {});

  const SceneSpec& spec() const { return spec_; }
  const ColorClasses& classes() const { return classes_; }

  // Perceives the scene in `views` (any number of cameras, fused). With a
  // belief, payloads that look alike are named as it expects where the
  // images cannot tell them apart.
  Perception perceive(const std::vector<View>& views, const State* belief = nullptr) const;

 private:
  SceneSpec spec_;
  PerceiverOptions options_;
  ColorClasses classes_;
};

}  // namespace pegaso::vision
