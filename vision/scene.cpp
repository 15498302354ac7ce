#include "vision/scene.h"

namespace pegaso::vision {

SceneSpec SceneSpec::fromScenario(const Scenario& s, const EffectorSpec& effector,
                                  std::vector<Rgb> background) {
  SceneSpec spec;
  spec.domain = Domain::fromScenario(s);
  spec.payloads = s.payloads;
  spec.landmarks = s.landmarks;
  spec.pallet = s.pallet;
  spec.effector = effector;
  spec.background = std::move(background);
  return spec;
}

}  // namespace pegaso::vision
