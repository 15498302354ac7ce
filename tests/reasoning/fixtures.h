// Small worlds for the unit tests, written as towers.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "reasoning/failure_model.h"
#include "reasoning/percept.h"

namespace pegaso::fixtures {

// p1, p2, p3 and landmarks l1, l2, l3.
inline Domain threeByThree() { return Domain({"p1", "p2", "p3"}, {"l1", "l2", "l3"}); }

inline PlaceId id(const Domain& d, const std::string& name) { return d.find(name).value(); }

// A state from towers, ground payloads, what is held and where the end effector is.
inline State state(const Domain& d, const Towers& t) { return State::fromTowers(d, t); }

// The model with docs/theory.md's default numbers.
inline FailureModel defaults(const Domain& d) { return FailureModel::fromSpec(d, ModelSpec{}); }

constexpr PerceptValue kYes = PerceptValue::kTrue;
constexpr PerceptValue kNo = PerceptValue::kFalse;
constexpr PerceptValue kUnknown = PerceptValue::kUnknown;

// The three-by-three world with the default model, its objects by name and
// the states the tests start from.
class ThreeByThree : public ::testing::Test {
 protected:
  Domain d = threeByThree();
  FailureModel m = defaults(d);
  PlaceId p1 = id(d, "p1"), p2 = id(d, "p2"), p3 = id(d, "p3");
  PlaceId l1 = id(d, "l1"), l2 = id(d, "l2"), l3 = id(d, "l3");
  // l1: p1 under p2; p3 on ground; the arm at `ee`, holding nothing.
  State stacked(const std::string& ee = "l0") const {
    return state(d, {{{"l1", {"p1", "p2"}}}, {"p3"}, "", ee});
  }
  // p2 held by the arm at p2; l1: p1; p3 on ground.
  State holdingP2() const { return state(d, {{{"l1", {"p1"}}}, {"p3"}, "p2", "p2"}); }
};

}  // namespace pegaso::fixtures
