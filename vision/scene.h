// What vision knows besides the images: the scenario's object descriptions
// (payload geons, landmark regions, the pallet), the appearance of the
// robot and the pallet, and the geometric rule that names the end
// effector's place. None of it is state: it is fixed for a scenario.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "reasoning/domain.h"
#include "reasoning/scenario.h"

namespace pegaso::vision {

// The end effector: its colour, the size of its tool, and EEAt(y) on
// geometry (the tool tip's position against the places):
// - l0: tip within home_radius of home_tip;
// - a payload x (holding nothing): tip within at_radius horizontally of x's
//   centre and tip.z - top(x) in [-at_below, at_above]; the one whose top
//   is nearest below the tip when several qualify;
// - a landmark (holding nothing, no payload qualifies): the same band
//   above the pallet's surface at the landmark's centre;
// - holding x: x when x's lowest point is in [-at_below, at_above] above
//   the highest surface under x's centre; lost otherwise;
// - lost otherwise.
struct EffectorSpec {
  Rgb color{0.06, 0.06, 0.06};
  // The tool is a vertical cylinder of this radius when it points down; its
  // tip is the lowest point of the effector's colour.
  double tip_radius = 0.036;
  cv::Vec3d home_tip{0, 0, 0.5};
  double home_radius = 0.05;
  double at_radius = 0.03, at_below = 0.015, at_above = 0.10;
};

// Everything vision may know of one scenario.
struct SceneSpec {
  Domain domain;
  std::vector<PayloadSpec> payloads;    // Domain order
  std::vector<LandmarkSpec> landmarks;  // Domain order
  PalletSpec pallet;
  double pallet_top = 0;  // height of the pallet's surface
  EffectorSpec effector;
  // Surface colours that belong to no payload (arm links, pallet, slot
  // outlines, floor): pixels of these colours are background.
  std::vector<Rgb> background;

  // The descriptions of `s`; effector and background as given.
  static SceneSpec fromScenario(const Scenario& s, const EffectorSpec& effector,
                                std::vector<Rgb> background);
};

}  // namespace pegaso::vision
