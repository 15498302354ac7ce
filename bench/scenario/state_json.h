// States in the JSON form of docs/scenario-format.md ("States"), with nlohmann::json,
// and the parse of JSON text the bench's readers share (states, the Monte Carlo's files).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "reasoning/state.h"

namespace pegaso {

// The JSON of `text`; throws InputError("<what>: not JSON (a syntax error at
// character N)"), without the parser's own wording, when it is not JSON.
// nlohmann's other errors (a number past a double's range) pass through.
nlohmann::json parseJson(const std::string& text, const std::string& what);

nlohmann::json toJson(const Towers& t);
nlohmann::json toJson(const Domain& d, const State& s);
// Throws InputError (with `what` naming the input) when the JSON is not a state.
Towers towersFromJson(const nlohmann::json& j, const std::string& what);
// Parses the text of a state ("{\"towers\": ...}") for the domain.
State parseState(const Domain& d, const std::string& text, const std::string& what);

// A goal written as a state: towers and ground of some payloads and,
// optionally, the payload held and the tool's place; payloads it does not
// name are free, and so is the hand when "holding" is null or left out.
struct GoalState {
  std::vector<std::pair<int, PlaceId>> on;  // (payload, support), as written
  int holding = State::kNone;               // the payload "holding" names, if any
  PlaceId ee = State::kNone;                // the place "ee" names, if any
};
// Parses a goal state, checked as a state is (known payloads, landmarks
// and places, each payload once, the held one in no tower, no empty tower).
GoalState parseGoalState(const Domain& d, const std::string& text, const std::string& what);

}  // namespace pegaso
