// The checks of what the arm can do physically (sim/arm_geometry.h, each
// limit measured by tests/bench/physics/arm_limits_test.cpp; the parser
// bounds the mass): payload half-sizes, landmark spacing, and each landmark's stack limit, set
// in the scenario and checked against its towers (docs/scenario-format.md,
// "Validation").
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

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

// The pallet leaves the arm's pedestal room: the nearest point of its
// rectangle is at least sim::kPalletBaseClearance from the base axis.
void pallet(const Scenario& s, const ScenarioSource& src) {
  double near[2];
  for (int k = 0; k < 2; ++k) {
    const double lo = s.pallet.at[k] - s.pallet.size[k] / 2, hi = lo + s.pallet.size[k];
    near[k] = lo > 0 ? lo : hi < 0 ? -hi : 0;
  }
  const double d = std::hypot(near[0], near[1]);
  if (d >= sim::kPalletBaseClearance - kEps) return;
  throw InputError("the pallet comes " + m(d) + " from the arm's base axis; it must keep " +
                       m(sim::kPalletBaseClearance) + " clear of it (the arm's pedestal)",
                   src.file, src.pallet_line > 0 ? src.pallet_line : src.world_line);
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

// Each landmark's stack limit: the arm's at its distance from the base, or
// less where it stands in front of a landmark farther out (sim::shadowHeight).
// `why` says, per landmark, what sets the limit.
void setStackLimits(Scenario& s, std::vector<std::string>& why) {
  // A wider payload blocks as a tower of 5 cm boxes further aside would.
  const double wider = 2 * (widest(s) - sim::kSpacingPayloadHalf);
  why.assign(s.landmarks.size(), "");
  for (size_t i = 0; i < s.landmarks.size(); ++i) {
    LandmarkSpec& a = s.landmarks[i];
    a.max_stack = sim::maxStackAt(std::hypot(a.at[0], a.at[1]));
    why[i] = m(std::hypot(a.at[0], a.at[1])) + " from the base";
    for (const LandmarkSpec& b : s.landmarks) {
      if (&b == &a) continue;  // every landmark is off the base axis (the reach check)
      const double h = sim::shadowOver(a.at[0], a.at[1], b.at[0], b.at[1], wider);
      if (h >= a.max_stack) continue;
      a.max_stack = h;
      why[i] = "in front of " + b.name + ", " +
               m(sim::nearerAlong(a.at[0], a.at[1], b.at[0], b.at[1])) +
               " nearer the base on the arm's way to it";
    }
  }
}

double towerHeight(const Scenario& s, const Tower& t) {
  double h = 0;
  for (const auto& p : t.second) h += height(s, p);
  return h;
}

// Every initial and goal tower fits its landmark's limit, and the tallest
// payload fits every landmark's: the theory's moveTo keeps every other stack
// within them (docs/theory.md, "Control actions").
void stacks(Scenario& s, const ScenarioSource& src) {
  std::vector<std::string> why;
  setStackLimits(s, why);
  auto refuse = [&](size_t i, const std::string& what, double h) {
    const LandmarkSpec& l = s.landmarks[i];
    throw InputError("landmark " + l.name + " holds stacks up to " + m(l.max_stack) + " high (" +
                         why[i] + "); " + what + " is " + m(h) + " high",
                     src.file, src.landmark_lines[i]);
  };
  std::string tallest;
  double most = 0;
  for (const auto& p : s.payloads)
    if (2 * p.halfHeight() > most) most = 2 * p.halfHeight(), tallest = p.name;
  for (size_t i = 0; i < s.landmarks.size(); ++i)
    if (most > s.landmarks[i].max_stack + kEps) refuse(i, "payload " + tallest + " alone", most);
  for (const auto& [towers, kind] : {std::pair{&s.initial_towers, "the initial tower on "},
                                     std::pair{&s.goal_towers, "the goal tower on "}})
    for (const Tower& t : *towers) {
      const size_t i = s.landmark(t.first) - s.landmarks.data();
      const double h = towerHeight(s, t);
      if (h > s.landmarks[i].max_stack + kEps) refuse(i, kind + t.first, h);
    }
}

}  // namespace

void validateArmLimits(Scenario& s, const ScenarioSource& src) {
  pallet(s, src);
  payloads(s, src);
  spacing(s, src);
  stacks(s, src);
}

}  // namespace pegaso
