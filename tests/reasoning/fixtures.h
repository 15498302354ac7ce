// Small worlds for the unit tests, written as towers.
#pragma once

#include <string>

#include "reasoning/failure_model.h"

namespace pegaso::fixtures {

// p1, p2, p3 and landmarks l1, l2, l3.
inline Domain threeByThree() { return Domain({"p1", "p2", "p3"}, {"l1", "l2", "l3"}); }

inline PlaceId id(const Domain& d, const std::string& name) { return d.find(name).value(); }

// A state from towers, ground payloads, what is held and where the end effector is.
inline State state(const Domain& d, const Towers& t) { return State::fromTowers(d, t); }

// The model with domain.md's default numbers.
inline FailureModel defaults(const Domain& d) { return FailureModel::fromSpec(d, ModelSpec{}); }

}  // namespace pegaso::fixtures
