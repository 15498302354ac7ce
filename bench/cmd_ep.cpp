// `pegaso ep SCENARIO --plan P [--goal STATE_OR_FORMULA] [--json]`: the
// expected probability of a goal after a plan from the scenario's initial
// state, under the scenario's model; no physics.
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/command.h"
#include "bench/scenario/yaml.h"
#include "bench/scenario/state_json.h"
#include "controller/golog/goal.h"
#include "reasoning/error.h"
#include "reasoning/expected_probability.h"
#include "reasoning/term.h"

namespace pegaso::cli {
namespace {

struct EpOptions {
  std::string scenario, plan, goal;
  bool json = false;
};

struct Goal {
  std::function<bool(const State&)> holds;
  std::string text;
};

// A goal state: the On atoms of its towers and ground list (payloads it
// does not name are free); holding and ee are not part of it.
Goal stateGoal(const Domain& d, const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("--goal: not JSON: " + std::string(e.what()));
  }
  Towers t = towersFromJson(j, "--goal");
  auto payload = [&](const std::string& n) {
    auto id = d.find(n);
    if (!id || !d.isPayload(*id)) throw InputError("--goal: '" + n + "' is not a payload");
    return *id;
  };
  OnAtoms atoms;
  for (auto& [l, stack] : t.towers) {
    auto base = d.find(l);
    if (!base || !d.isLandmark(*base)) throw InputError("--goal: '" + l + "' is not a landmark");
    PlaceId below = *base;
    for (auto& n : stack) {
      atoms.emplace_back(payload(n), below);
      below = atoms.back().first;
    }
  }
  for (auto& n : t.ground) atoms.emplace_back(payload(n), d.ground());
  return {onAtomsGoal(atoms), goalText(d, atoms)};
}

// --goal: a state ("{...}") or a formula of the task language; by default
// the plan's ideal outcome.
Goal chooseGoal(const Domain& d, const State& s0, const Plan& plan, const std::string& text) {
  if (text.empty()) {
    State ideal = idealOutcome(d, s0, plan);
    return {idealGoal(d, ideal), goalText(d, onAtomsOf(d, ideal), ideal.holding())};
  }
  if (trimBlanks(text).front() == '{') return stateGoal(d, text);
  try {
    golog::Sentence f = golog::parseFormula(text, d);
    return {[f](const State& s) { return f.holds(s); }, f.text()};
  } catch (const InputError& e) {
    throw InputError("--goal: " + e.message());
  }
}

}  // namespace

void addEp(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<EpOptions>();
  auto* cmd = app.add_subcommand(
      "ep", "EP of a goal (default: the plan's ideal outcome) for a plan, no physics");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--plan", opts->plan, "\"goTo(p1); grasp(p1); moveTo(p1,l3)\"")->required();
  cmd->add_option("--goal", opts->goal,
                  "a state {\"towers\": ...} (its On atoms) or a task-language formula");
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->callback([selected, opts] {
    *selected = [opts] {
      ScenarioFile s = loadScenario(opts->scenario);
      Domain d = Domain::fromScenario(s);
      FailureModel model = FailureModel::fromSpec(d, s.model);
      State s0 = State::initial(d, s);
      Plan plan = parsePlan(d, opts->plan);
      Goal goal = chooseGoal(d, s0, plan, opts->goal);
      PlanEvaluation e = evaluatePlan(d, model, Belief::known(s0), plan, goal.holds);
      std::string out;
      if (opts->json) {
        // The leaf count is an integer while a double holds it exactly.
        nlohmann::json leaves = e.leaves < 9007199254740992.0
                                    ? nlohmann::json(static_cast<uint64_t>(e.leaves))
                                    : nlohmann::json(e.leaves);
        nlohmann::json j = {
            {"ep", e.ep}, {"goal", goal.text}, {"leaves", leaves}, {"plan", toString(d, plan)}};
        out = j.dump() + "\n";
      } else {
        char ep[32];
        std::snprintf(ep, sizeof ep, "%.6f", e.ep);
        char leaves[32];
        std::snprintf(leaves, sizeof leaves, "%.0f", e.leaves);
        out = std::string("EP ") + ep + " of " + goal.text + "\nplan " + toString(d, plan) + " (" +
              leaves + " leaves)\n";
      }
      std::cout << out << std::flush;
      return kOk;
    };
  });
}

}  // namespace pegaso::cli
