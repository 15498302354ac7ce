#include "bench/scenario/state_json.h"

#include "reasoning/error.h"

namespace pegaso {

nlohmann::json parseJson(const std::string& text, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(what + ": not JSON (a syntax error at character " + std::to_string(e.byte) +
                     ")");
  }
}

nlohmann::json toJson(const Towers& t) {
  nlohmann::json towers = nlohmann::json::object();
  for (auto& [l, stack] : t.towers) towers[l] = stack;
  nlohmann::json j;
  j["towers"] = towers;
  j["ground"] = t.ground;
  j["holding"] = t.holding.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.holding);
  j["ee"] = t.ee;
  return j;
}

nlohmann::json toJson(const Domain& d, const State& s) { return toJson(s.toTowers(d)); }

Towers towersFromJson(const nlohmann::json& j, const std::string& what) {
  auto bad = [&](const std::string& m) { return InputError(what + ": " + m); };
  if (!j.is_object()) throw bad("a state is an object {towers, ground, holding, ee}");
  Towers t;
  t.ee = "l0";
  for (auto& [key, v] : j.items()) {
    if (key == "towers") {
      if (!v.is_object()) throw bad("'towers' maps landmarks to lists of payloads");
      for (auto& [l, stack] : v.items()) {
        if (!stack.is_array()) throw bad("tower '" + l + "' is not a list");
        std::vector<std::string> names;
        for (auto& n : stack) {
          if (!n.is_string()) throw bad("tower '" + l + "' holds a non-name");
          names.push_back(n.get<std::string>());
        }
        t.towers.emplace_back(l, std::move(names));
      }
    } else if (key == "ground") {
      if (!v.is_array()) throw bad("'ground' is a list of payloads");
      for (auto& n : v) {
        if (!n.is_string()) throw bad("'ground' holds a non-name");
        t.ground.push_back(n.get<std::string>());
      }
    } else if (key == "holding") {
      if (!v.is_null() && !v.is_string()) throw bad("'holding' is a payload or null");
      t.holding = v.is_null() ? "" : v.get<std::string>();
    } else if (key == "ee") {
      if (!v.is_string()) throw bad("'ee' is a place name");
      t.ee = v.get<std::string>();
    } else {
      throw bad("unknown key '" + key + "'");
    }
  }
  return t;
}

namespace {

// parseJson, with what parses but no state can hold (a number past a
// double's range) as one line too.
nlohmann::json parseStateJson(const std::string& text, const std::string& what) {
  try {
    return parseJson(text, what);
  } catch (const nlohmann::json::exception&) {
    throw InputError(what + ": not JSON a state can hold (a number out of range)");
  }
}

}  // namespace

State parseState(const Domain& d, const std::string& text, const std::string& what) {
  nlohmann::json j = parseStateJson(text, what);
  try {
    return State::fromTowers(d, towersFromJson(j, what));
  } catch (const InputError& e) {
    if (e.message().rfind(what, 0) == 0) throw;
    throw InputError(what + ": " + e.message());
  }
}

GoalState parseGoalState(const Domain& d, const std::string& text, const std::string& what) {
  const nlohmann::json j = parseStateJson(text, what);
  auto bad = [&](const std::string& m) { return InputError(what + ": " + m); };
  const Towers t = towersFromJson(j, what);
  GoalState g;
  std::vector<int> seen(d.numPayloads(), 0);
  auto payload = [&](const std::string& n) {
    auto id = d.find(n);
    if (!id || !d.isPayload(*id)) throw bad("'" + n + "' is not a payload");
    if (seen[*id]++) throw bad("payload '" + n + "' appears twice");
    return *id;
  };
  for (auto& [l, stack] : t.towers) {
    auto base = d.find(l);
    if (!base || !d.isLandmark(*base)) throw bad("'" + l + "' is not a landmark");
    if (stack.empty()) throw bad("the tower on '" + l + "' is empty");
    PlaceId below = *base;
    for (auto& n : stack) {
      g.on.emplace_back(payload(n), below);
      below = g.on.back().first;
    }
  }
  for (auto& n : t.ground) g.on.emplace_back(payload(n), d.ground());
  if (!t.holding.empty()) g.holding = payload(t.holding);
  if (j.contains("ee")) {
    auto ee = d.find(t.ee);
    if (!ee || *ee == d.ground())
      throw bad("ee '" + t.ee + "' is not a payload, landmark, l0 or lost");
    g.ee = *ee;
  }
  if (g.on.empty() && g.holding == State::kNone && g.ee == State::kNone)
    throw bad("a goal state names at least one payload");
  return g;
}

}  // namespace pegaso
