// `pegaso ep SCENARIO --plan P [--goal STATE_OR_FORMULA] [--json]`: the
// expected probability of a goal after a plan from the scenario's initial
// state, under the scenario's model; no physics.
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "bench/cli/command.h"
#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "controller/golog/goal.h"
#include "reasoning/error.h"
#include "reasoning/expected_probability.h"
#include "reasoning/term.h"
#include "reasoning/text.h"

namespace pegaso::cli {
namespace {

struct EpOptions {
  std::string scenario, plan;
  std::optional<std::string> goal;
  bool json = false;
};

// A goal: a predicate on final states and, for a conjunction of literals,
// those literals (its EP then comes from the goal-directed pass).
struct Goal {
  std::function<bool(const State&)> holds;
  std::optional<Percepts> literals;
  std::string text;
};

// A goal state: the On atoms of its towers and ground list (payloads it
// does not name are free), holding(x) when it names a held payload and
// eeAt(y) when it names the tool's place.
Goal stateGoal(const Domain& d, const std::string& text) {
  const GoalState g = parseGoalState(d, text, "--goal");
  Percepts literals;
  for (auto& [x, y] : g.on) literals.push_back(Percept::isOn(x, y, PerceptValue::kTrue));
  if (g.holding != State::kNone)
    literals.push_back(Percept::isHolding(g.holding, PerceptValue::kTrue));
  std::string words = goalText(d, g.on, g.holding);
  if (g.ee != State::kNone) {
    literals.push_back(Percept::isEEAt(g.ee, PerceptValue::kTrue));
    words = (words == "true" ? "" : words + " & ") + "eeAt(" + d.name(g.ee) + ")";
  }
  auto holds = [on = onAtomsGoal(g.on), h = g.holding, ee = g.ee](const State& s) {
    return (h == State::kNone || s.holding() == h) && (ee == State::kNone || s.ee() == ee) && on(s);
  };
  return {holds, literals, words};
}

// --goal: a state ("{...}") or a formula of the task language; by default
// the plan's ideal outcome.
Goal chooseGoal(const Domain& d, const State& s0, const Plan& plan,
                const std::optional<std::string>& text) {
  if (!text) {
    State ideal = idealOutcome(d, s0, plan);
    return {idealGoal(d, ideal), idealGoalLiterals(d, ideal),
            goalText(d, onAtomsOf(d, ideal), ideal.holding())};
  }
  if (trimBlanks(*text).empty()) throw InputError("--goal: empty (a state {...} or a formula)");
  if (trimBlanks(*text).front() == '{') return stateGoal(d, *text);
  try {
    golog::Sentence f = golog::parseFormula(*text, d);
    // Evaluating it can fail too (its budget): that is the goal's fault.
    auto holds = [f](const State& s) {
      try {
        return f.holds(s);
      } catch (const InputError& e) {
        throw InputError("--goal: " + e.message());
      }
    };
    return {holds, std::nullopt, f.text()};
  } catch (const InputError& e) {
    throw InputError("--goal: " + e.message());
  }
}

const char* const kBeyondBudget = "leaf count beyond the memory budget";

std::string budgetText() { return std::to_string(kPassBudgetBytes >> 20) + " MiB of tables"; }

// The EP of the goal and the leaf count (nullopt beyond the memory budget).
// A goal of literals gets its EP from the goal-directed pass; a formula
// needs the whole distribution, and fails beyond the budget.
std::pair<double, std::optional<double>> evaluate(const Domain& d, const FailureModel& m,
                                                  const State& s0, const Plan& plan,
                                                  const Goal& goal) {
  const Belief b = Belief::known(s0);
  if (!goal.literals) {
    auto e = evaluatePlanWithin(d, m, b, plan, goal.holds, {}, kPassBudgetBytes);
    if (!e)
      throw std::runtime_error("the EP of a formula goal after this plan needs more than " +
                               budgetText() +
                               " (the memory budget); a goal state or the default goal does not");
    return {e->ep, e->leaves};
  }
  auto ep = literalGoalProbabilityWithin(d, m, b, plan, *goal.literals, kPassBudgetBytes);
  if (!ep)
    throw std::runtime_error("the EP of this goal after this plan needs more than " + budgetText() +
                             " (the memory budget)");
  auto e = evaluatePlanWithin(d, m, b, plan, {}, {}, kPassBudgetBytes);
  return {*ep, e ? std::optional<double>(e->leaves) : std::nullopt};
}

std::string output(const Domain& d, const Plan& plan, const Goal& goal, double ep,
                   const std::optional<double>& leaves, bool json) {
  if (json) {
    // The leaf count is an integer while a double holds it exactly.
    nlohmann::json count = nullptr;
    if (leaves)
      count = *leaves < 9007199254740992.0 ? nlohmann::json(static_cast<uint64_t>(*leaves))
                                           : nlohmann::json(*leaves);
    nlohmann::json j = {
        {"ep", ep}, {"goal", goal.text}, {"leaves", count}, {"plan", toString(d, plan)}};
    if (!leaves) j["leaves_note"] = kBeyondBudget;
    return j.dump() + "\n";
  }
  const std::string count = leaves ? fixed(*leaves, 0) + " leaves" : kBeyondBudget;
  return "EP " + fixed(ep, 6) + " of " + goal.text + "\nplan " + toString(d, plan) + " (" + count +
         ")\n";
}

}  // namespace

void addEp(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<EpOptions>();
  auto* cmd = app.add_subcommand(
      "ep", "EP of a goal (default: the plan's ideal outcome) for a plan, no physics");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--plan", opts->plan, "\"goTo(p1); grasp(p1); moveTo(p1,l3)\"")->required();
  cmd->add_option(
      "--goal", opts->goal,
      "a state {\"towers\": ..., \"ground\": [...], \"holding\": ...} (its On atoms, and "
      "holding(x) when it names x) or a task-language formula");
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->callback([selected, opts] {
    *selected = [opts] {
      ScenarioFile s = loadScenario(opts->scenario);
      Domain d = Domain::fromScenario(s);
      FailureModel model = FailureModel::fromSpec(d, s.model);
      State s0 = State::initial(d, s);
      checkOneLine(opts->plan, "--plan");
      Plan plan = parsePlan(d, opts->plan);
      Goal goal = chooseGoal(d, s0, plan, opts->goal);
      auto [ep, leaves] = evaluate(d, model, s0, plan, goal);
      std::cout << output(d, plan, goal, ep, leaves, opts->json) << std::flush;
      return kOk;
    };
  });
}

}  // namespace pegaso::cli
