// Relations between detections, before they have names: what each stands
// on (a landmark, the ground, another detection, the tool) and where the
// end effector is, each with how sure vision is.
#pragma once

#include <vector>

#include "vision/camera.h"
#include "vision/detect.h"
#include "vision/scene.h"

namespace pegaso::vision {

struct RelationOptions {
  // A tool tip at most this far above a detection's top, and over it, holds it (m).
  double attach_gap = 0.015;
  // Distances this close to a rule's threshold leave the relation unknown (m).
  double undecided = 0.0015;
  // Distances this far from a rule's threshold make it certain (m).
  double certain = 0.01;
};

// A place a detection stands on, or that the effector is at.
struct Place {
  enum class Kind { kLandmark, kGround, kDetection, kHome, kLost, kHeld, kUnknown };
  Kind kind = Kind::kUnknown;
  int index = -1;  // landmark or detection
  double confidence = 0;
  bool operator==(const Place& o) const { return kind == o.kind && index == o.index; }
};

struct Relations {
  std::vector<Place> support;  // per detection (kHeld for the held one)
  int held = -1;               // the detection the tool holds, or -1
  Place effector;              // kDetection, kLandmark, kHome, kLost or kUnknown
  // Per landmark: its slot seen empty from above.
  std::vector<bool> landmark_seen_free;
  // Whether the effector's home could be seen by any view (it is in view
  // and nothing nearer hides it): when it is not, an unseen effector is home.
  bool home_visible = false;
};

Relations relate(const Detections& d, const SceneSpec& spec, const std::vector<View>& views,
                 const RelationOptions& options = {});

}  // namespace pegaso::vision
