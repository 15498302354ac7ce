// Random valid states of a scenario's world, for `pegaso calibrate` and the
// tests and benchmarks that arrange scenes to perceive.
#pragma once

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "reasoning/scenario.h"
#include "reasoning/state.h"

namespace pegaso::physics {

struct RandomStateOptions {
  int max_height = 4;   // payloads in a tower
  double held = 0.3;    // chance that one payload is held
  double ground = 0.2;  // chance that a payload lies on the ground
};

// A random valid state of the scenario's world: towers on random
// landmarks, payloads on the ground, maybe one held, and the end effector
// where it can be: a clear payload or landmark, l0 or lost when it holds
// nothing; the held payload or lost when it holds one.
inline Towers randomTowers(const Scenario& s, std::mt19937_64& rng,
                           const RandomStateOptions& o = {}) {
  std::uniform_real_distribution<double> unit(0, 1);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  std::vector<std::string> payloads;
  for (const auto& p : s.payloads) payloads.push_back(p.name);
  std::shuffle(payloads.begin(), payloads.end(), rng);
  Towers t;
  std::vector<std::vector<std::string>> towers(s.landmarks.size());
  for (size_t i = 0; i < payloads.size(); ++i) {
    if (i == 0 && unit(rng) < o.held) {
      t.holding = payloads[i];
      continue;
    }
    size_t l = pick(towers.size());
    if (unit(rng) < o.ground || static_cast<int>(towers[l].size()) >= o.max_height)
      t.ground.push_back(payloads[i]);
    else
      towers[l].push_back(payloads[i]);
  }
  std::vector<std::string> places{"l0", "lost"};
  for (size_t l = 0; l < towers.size(); ++l) {
    if (towers[l].empty())
      places.push_back(s.landmarks[l].name);
    else
      places.push_back(towers[l].back());
    if (!towers[l].empty()) t.towers.emplace_back(s.landmarks[l].name, towers[l]);
  }
  places.insert(places.end(), t.ground.begin(), t.ground.end());
  if (!t.holding.empty())
    t.ee = unit(rng) < 0.5 ? t.holding : "lost";
  else
    t.ee = places[pick(places.size())];
  return t;
}

}  // namespace pegaso::physics
