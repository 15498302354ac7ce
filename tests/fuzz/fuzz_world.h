// What every harness evaluates against: the shipped express_pallet scenario,
// loaded once, and its initial state, goal and search limits.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/scenario/yaml.h"
#include "controller/golog/goal.h"
#include "controller/golog/interpreter.h"
#include "reasoning/domain.h"
#include "reasoning/state.h"

namespace pegaso::fuzz {

struct World {
  ScenarioFile scenario =
      loadScenario(std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml");
  Domain domain = Domain::fromScenario(scenario);
  State initial = State::initial(domain, scenario);
  golog::Goal goal = golog::Goal::fromScenario(domain, scenario);
  golog::Limits limits = golog::Limits::fromSpec(scenario.controller);
};

inline const World& world() {
  static const World w;
  return w;
}

// A property that must hold for every input: report it and crash, so that
// libFuzzer keeps the input.
inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

inline std::string text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace pegaso::fuzz
