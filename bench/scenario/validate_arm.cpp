// The checks of what the arm can do physically (sim/arm_geometry.h, each
// limit measured by tests/bench/physics/arm_limits_test.cpp): payload mass
// and half-sizes, landmark spacing, and the worst-case stack at every
// landmark (docs/scenario-format.md, "Validation").
#include <algorithm>
#include <cmath>
#include <string>

#include "bench/scenario/validate.h"
#include "reasoning/error.h"
#include "reasoning/text.h"
#include "sim/arm_geometry.h"

namespace pegaso {
namespace {

constexpr double kEps = 1e-9;

std::string m(double v) { return significant(v, 6) + " m"; }

void payloads(const Scenario& s, const ScenarioSource& src) {
  for (size_t i = 0; i < s.payloads.size(); ++i) {
    const PayloadSpec& p = s.payloads[i];
    const int line = src.payload_lines[i];
    if (p.mass > sim::kMaxPayloadMass + kEps)
      throw InputError("payload " + p.name + " weighs " + significant(p.mass, 6) +
                           " kg, more than the arm carries (at most " +
                           significant(sim::kMaxPayloadMass, 6) + " kg)",
                       src.file, line);
    const int k = static_cast<int>(p.shape);
    const double lo = sim::kMinHalfSize[k], hi = sim::kMaxHalfSize[k];
    for (double h : p.size)
      if (h != 0 && (h < lo - kEps || h > hi + kEps))
        throw InputError("payload " + p.name + ": half-size " + m(h) + " is outside what " +
                             "the gripper takes and a slot holds for a " + shapeName(p.shape) +
                             ": [" + significant(lo, 6) + ", " + significant(hi, 6) + "] m",
                         src.file, line);
  }
}

// The widest footprint half-extent of any payload, at least kSpacingPayloadHalf.
double widest(const Scenario& s) {
  double w = sim::kSpacingPayloadHalf;
  for (const auto& p : s.payloads) {
    auto f = p.halfFootprint();
    w = std::max({w, f[0], f[1]});
  }
  return w;
}

void spacing(const Scenario& s, const ScenarioSource& src) {
  const double w = widest(s);
  const double need = sim::kLandmarkSpacing + 2 * (w - sim::kSpacingPayloadHalf);
  for (size_t i = 0; i < s.landmarks.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const auto &a = s.landmarks[i], &b = s.landmarks[j];
      const double d = std::hypot(a.at[0] - b.at[0], a.at[1] - b.at[1]);
      if (d >= need - kEps) continue;
      throw InputError("landmarks " + a.name + " and " + b.name + " (line " +
                           std::to_string(src.landmark_lines[j]) + ") are " + m(d) +
                           " apart; the planner needs " + m(need) + " (" +
                           m(sim::kLandmarkSpacing) + " plus twice the widest payload's " +
                           "footprint half-extent " + m(w) + " beyond " +
                           m(sim::kSpacingPayloadHalf) + ")",
                       src.file, src.landmark_lines[i]);
    }
}

double height(const Scenario& s, const std::string& p) { return 2 * s.payload(p)->halfHeight(); }

// The worst-case stack: the highest initial or goal tower with the tallest
// payload not in it put on top (none on a round top), or the tallest payload
// alone. `why` says which.
double worstStack(const Scenario& s, std::string& why) {
  double worst = 0;
  for (const auto& p : s.payloads)
    if (2 * p.halfHeight() > worst) worst = 2 * p.halfHeight(), why = p.name + " alone";
  auto consider = [&](const Tower& t, const char* where) {
    double h = 0, extra = 0;
    std::string on;
    for (const auto& p : t.second) h += height(s, p);
    if (hasFlatTop(s.payload(t.second.back())->shape))
      for (const auto& p : s.payloads)
        if (std::find(t.second.begin(), t.second.end(), p.name) == t.second.end() &&
            2 * p.halfHeight() > extra)
          extra = 2 * p.halfHeight(), on = p.name;
    if (h + extra <= worst) return;
    worst = h + extra;
    why = std::string("the ") + where + " tower on " + t.first + ", " + m(h) +
          (on.empty() ? "" : ", with " + on + " put on it");
  };
  for (const auto& t : s.initial_towers) consider(t, "initial");
  for (const auto& t : s.goal_towers) consider(t, "goal");
  return worst;
}

void stacks(const Scenario& s, const ScenarioSource& src) {
  std::string why;
  const double worst = worstStack(s, why);
  for (size_t i = 0; i < s.landmarks.size(); ++i) {
    const auto& l = s.landmarks[i];
    const double r = std::hypot(l.at[0], l.at[1]), most = sim::maxStackAt(r);
    if (worst <= most + kEps) continue;
    throw InputError("landmark " + l.name + ", " + m(r) + " from the base, holds stacks up to " +
                         m(most) + " high; the worst-case stack is " + m(worst) + " (" + why + ")",
                     src.file, src.landmark_lines[i]);
  }
}

}  // namespace

void validateArmLimits(const Scenario& s, const ScenarioSource& src) {
  payloads(s, src);
  spacing(s, src);
  stacks(s, src);
}

}  // namespace pegaso
