// One random draw of a generated scenario (bench/scenario/generate.h) as
// whole numbers: millimetres, grams, noise in fixed steps; and the draws
// themselves, made from std::mt19937_64's integers alone so that a seed
// gives the same scenario with every standard library.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "bench/scenario/generate.h"
#include "reasoning/scenario.h"

namespace pegaso::generate {

// Uniform draws from a seeded engine, each by rejection: no
// std::uniform_*_distribution, whose results differ between libraries.
class Draws {
 public:
  explicit Draws(uint64_t seed) : engine_(seed) {}
  uint64_t below(uint64_t n);   // in [0, n), n >= 1
  int between(int lo, int hi);  // in [lo, hi]
  bool chance(int in, int of) { return static_cast<int>(below(of)) < in; }
  template <class T>
  void shuffle(std::vector<T>& v) {  // Fisher-Yates
    for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
  }

 private:
  std::mt19937_64 engine_;
};

struct DrawnPayload {
  Shape shape = Shape::kBox;
  std::array<int, 3> size_mm{0, 0, 0};  // half-sizes; the unused ones 0
  int color = 0;                        // into kColorNames
  int mass_g = 200;
};

// Towers per landmark (index), payload indices bottom first; an empty one
// means nothing there.
using Towers = std::vector<std::vector<int>>;

struct Draw {
  std::vector<std::array<int, 2>> landmarks_mm;  // centres, in name order l1, l2, ...
  std::vector<DrawnPayload> payloads;            // p1, p2, ...
  Towers initial;
  std::vector<int> ground;
  Towers goal;
  int rgb_sigma_milli = 0;       // vision.noise.rgb_sigma in 0.001
  int depth_sigma_tenth_mm = 0;  // vision.noise.depth_sigma in 0.0001 m
  uint64_t world_seed = 1;
};

extern const std::array<const char*, 8> kColorNames;

bool isRound(Shape s);

// A draw for `spec` (assumed checked), or nullopt when this draw found no
// room for the landmarks or no goal that differs from the initial state.
std::optional<Draw> drawScenario(const GenerateSpec& spec, Draws& r);

}  // namespace pegaso::generate
