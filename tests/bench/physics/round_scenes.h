// Scenes with round payloads (spheres and ellipsoids) for the physics
// tests: round ones on top of towers, alone on landmarks and on the ground,
// beside boxes and cylinders the arm moves past them. Written as scenario
// text, so they pass the loader's checks (nothing rests on a round one).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "bench/scenario/yaml.h"
#include "tests/bench/physics/vision_fixtures.h"
#include "tests/fixtures/paths.h"

namespace pegaso::physics::testing {

// The express pallet's five landmarks, with the payloads and towers given.
inline std::string roundSceneText(const std::string& name, const std::string& payloads,
                                  const std::string& initial, const std::string& goal) {
  return "name: " + name + "\n" + vision::testing::kFiveLandmarksWorld + payloads + "initial:\n" +
         initial + "goal:\n  towers: {" + goal + "}\ntasks: tasks/express_pallet.golog\n";
}

// name -> scenario text.
inline std::vector<std::pair<std::string, std::string>> roundSceneTexts() {
  const std::string sphere = "shape: sphere, size: [0.025]";
  const std::string ellipsoid = "shape: ellipsoid, size: [0.03, 0.025, 0.02]";
  const std::string box = "shape: box, size: [0.025, 0.025, 0.025]";
  const std::string cylinder = "shape: cylinder, size: [0.025, 0.025]";
  auto payload = [](const std::string& n, const std::string& shape, const std::string& color) {
    return "    - {name: " + n + ", " + shape + ", color: " + color + "}\n";
  };
  return {
      // Round payloads on the top of two towers, beside a lone box.
      {"round_towers",
       roundSceneText("round_towers",
                      payload("p1", box, "red") + payload("p2", cylinder, "blue") +
                          payload("p3", sphere, "green") + payload("p4", cylinder, "red") +
                          payload("p5", ellipsoid, "yellow") + payload("p6", box, "blue"),
                      "  l1: [p1, p2, p3]\n  l2: [p4, p5]\n  l4: [p6]\n", "l1: [p1, p2, p3]")},
      // Round payloads alone on landmarks and on the ground, among boxes.
      {"round_lone",
       roundSceneText("round_lone",
                      payload("p1", sphere, "green") + payload("p2", ellipsoid, "yellow") +
                          payload("p3", box, "red") + payload("p4", sphere, "cyan") +
                          payload("p5", cylinder, "blue"),
                      "  l1: [p1]\n  l2: [p3, p5]\n  l3: [p2]\n  ground: [p4]\n", "l1: [p1]")},
  };
}

// A round scene, loaded as a file in scenarios/ would be.
inline ScenarioFile roundScene(const std::string& name) {
  for (const auto& [n, text] : roundSceneTexts())
    if (n == name) return loadScenarioText(text, fixtures::shippedScenarioPath(name + ".yaml"));
  return {};
}

}  // namespace pegaso::physics::testing
