// The checks of a scenario that look across sections (names, geometry, the
// initial state, the goal, per-object probabilities), on what the parser
// read and where it read it.
#pragma once

#include <string>
#include <vector>

#include "reasoning/scenario.h"

namespace pegaso {

// A name as written, with its 1-based line.
struct Named {
  std::string name;
  int line = 0;
};

// A tower as written: its support's key and its payloads, bottom first.
struct WrittenTower {
  Named support;
  std::vector<Named> payloads;
};

// A per-object success probability key (`grasp: {default: 0.9, p3: 0.7}`).
struct SuccessKey {
  std::string path;    // model.success.grasp, injection.success.grasp, ...
  std::string action;  // goTo, grasp, moveTo
  Named object;
};

// Where each part of a scenario was written: what validation needs to name
// the offending line.
struct ScenarioSource {
  std::string file;
  int world_line = 1, initial_line = 1;
  int pallet_line = 0;              // 0: the default pallet, at world_line
  std::vector<int> landmark_lines;  // the line of each landmark's name
  std::vector<int> payload_lines;   // the line of each payload's name
  std::vector<WrittenTower> initial;
  std::vector<Named> ground;
  std::vector<WrittenTower> goal;  // empty when the goal is a formula
  std::vector<SuccessKey> success_keys;
};

// Checks what the parser could not check alone and fills s.initial_towers,
// s.initial_ground and s.goal_towers (towers in landmark order, empty
// initial towers dropped). Throws InputError at the offending line.
void validateScenario(Scenario& s, const ScenarioSource& src);

// What the arm can do (sim/arm_geometry.h): payload mass and half-sizes,
// landmark spacing; sets each landmark's max_stack and checks the initial
// and goal towers and the tallest payload against it. Run by
// validateScenario once the towers are filled in.
void validateArmLimits(Scenario& s, const ScenarioSource& src);

}  // namespace pegaso
