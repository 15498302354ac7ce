// States in the JSON form of docs/scenario-format.md ("States"), with nlohmann::json.
#pragma once

#include <nlohmann/json.hpp>

#include "reasoning/state.h"

namespace pegaso {

nlohmann::json toJson(const Towers& t);
nlohmann::json toJson(const Domain& d, const State& s);
// Throws InputError (with `what` naming the input) when the JSON is not a state.
Towers towersFromJson(const nlohmann::json& j, const std::string& what);
// Parses the text of a state ("{\"towers\": ...}") for the domain.
State parseState(const Domain& d, const std::string& text, const std::string& what);

}  // namespace pegaso
