// The scenario as plain data, fully resolved: the world, its initial state,
// the goal, the task library and the failure model. The settings of the
// simulator, vision and controller live with the layer that reads each;
// bench/scenario/ loads a whole scenario file.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pegaso {

enum class Shape { kBox, kCylinder, kSphere, kEllipsoid };
// Whether a payload of this shape has a flat top something may rest on:
// box and cylinder do, sphere and ellipsoid do not.
constexpr bool hasFlatTop(Shape s) { return s == Shape::kBox || s == Shape::kCylinder; }

struct Rgb {
  double r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct PayloadSpec {
  std::string name;
  Shape shape = Shape::kBox;
  // Half-sizes as in MuJoCo: box (x,y,z); cylinder (radius, half-height);
  // sphere (radius); ellipsoid (x,y,z). Unused entries are 0.
  std::array<double, 3> size{0, 0, 0};
  Rgb color;
  std::string color_name;  // as written, when a name was used ("red"); else empty
  double mass = 0.2;
  // Height of the body's centre above what it rests on (half its height).
  double halfHeight() const;
  // Half-extents of the footprint on the pallet plane.
  std::array<double, 2> halfFootprint() const;
  bool operator==(const PayloadSpec&) const = default;
};

struct LandmarkSpec {
  std::string name;
  std::array<double, 2> at{0, 0};
  std::array<double, 2> size{0.04, 0.04};  // half-extent
  // The highest stack the arm builds on it (m, pallet to the top payload's
  // top): set by the loader from the arm's limits (docs/theory.md,
  // "Control actions"); infinite, no limit, in scenarios built in code.
  double max_stack = std::numeric_limits<double>::infinity();
  bool operator==(const LandmarkSpec&) const = default;
};

struct PalletSpec {
  std::array<double, 2> at{0.5, 0.0};
  std::array<double, 2> size{0.7, 0.6};  // full length (x), width (y)
  bool operator==(const PalletSpec&) const = default;
};

// A tower: the landmark it stands on and its payloads, bottom first.
using Tower = std::pair<std::string, std::vector<std::string>>;

// Success probability of one action type, with optional per-object overrides
// (the object is the action's first argument).
struct SuccessSpec {
  double p = 1.0;
  std::map<std::string, double> per_object;
  bool operator==(const SuccessSpec&) const = default;
};

// The `model` block of docs/scenario-format.md: what the controller believes, or (as
// `injection`) what the simulator injects.
struct ModelSpec {
  SuccessSpec goTo{0.95, {}};
  SuccessSpec grasp{0.90, {}};
  SuccessSpec moveTo{0.90, {}};
  double fall_after_grasp = 0.6;
  double shift_after_grasp = 0.1;
  double fall_after_moveTo = 0.4;
  double slip_after_moveTo = 0.2;
  double slip_after_goTo = 0.3;
  std::string preference = "map";  // map | paper
  bool operator==(const ModelSpec&) const = default;
};

struct Scenario {
  std::string file;  // the file it was loaded from
  std::string name;
  std::string description;
  uint64_t seed = 1;

  PalletSpec pallet;
  std::vector<LandmarkSpec> landmarks;
  std::vector<PayloadSpec> payloads;

  std::vector<Tower> initial_towers;        // in landmark order
  std::vector<std::string> initial_ground;  // payloads off every landmark

  std::vector<Tower> goal_towers;  // empty when the goal is a formula
  std::string goal_formula;        // empty when the goal is towers

  std::string tasks = "tasks/express_pallet.golog";  // as written
  std::string tasks_path;                            // resolved against the file

  ModelSpec model;
  std::optional<ModelSpec> injection;  // nullopt: inject the model
  const ModelSpec& injected() const { return injection ? *injection : model; }

  const PayloadSpec* payload(const std::string& n) const;
  const LandmarkSpec* landmark(const std::string& n) const;
  bool operator==(const Scenario&) const = default;
};

const char* shapeName(Shape s);

}  // namespace pegaso
