// Identification: detections named as payloads by colour, shape and size;
// payloads that look alike told apart by the believed state (the naming
// nearest to it), and an ambiguity kept as such: every equally good naming
// is returned, and what they disagree on is unknown.
#pragma once

#include <vector>

#include "reasoning/percept.h"
#include "reasoning/state.h"
#include "vision/color_classes.h"
#include "vision/detect.h"
#include "vision/relations.h"

namespace pegaso::vision {

struct IdentifyOptions {
  // Namings whose summed fit costs are within this of the best look equally
  // good (m); a detection left unnamed costs `unnamed`.
  double tie_cost = 0.0005;
  double unnamed = 0.004;
  size_t max_namings = 4096;
};

// Per detection, the payload it is (-1: none).
using Naming = std::vector<int>;

struct Identification {
  std::vector<Naming> namings;  // the equally good namings, nearest the belief first
  // Payloads whose names the namings exchange: vision cannot tell them apart.
  std::vector<int> ambiguous;
};

// With `belief`, of the namings that look equally good, those whose
// percepts contradict it least.
Identification identify(const Detections& d, const Relations& r, const SceneSpec& spec,
                        const ColorClasses& classes, const State* belief,
                        const IdentifyOptions& options = {});

// The percepts of one naming (every atom of perceptsOf, value 0, 1 or unknown).
Percepts perceptsOf(const Detections& d, const Relations& r, const SceneSpec& spec,
                    const Naming& naming);

// The percepts every naming agrees on; the others unknown.
Percepts agreed(const std::vector<Percepts>& each);

}  // namespace pegaso::vision
