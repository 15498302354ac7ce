// `pegaso check SCENARIO [--resolved] [--json]`: load and validate a
// scenario and its task file; print a summary, or the resolved YAML.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/cli/command.h"
#include "bench/scenario/yaml.h"
#include "reasoning/action.h"
#include "reasoning/text.h"

namespace pegaso::cli {
namespace {

struct CheckOptions {
  std::string scenario;
  bool resolved = false;
  bool json = false;
};

nlohmann::json towersJson(const std::vector<Tower>& towers) {
  nlohmann::json j = nlohmann::json::object();
  for (auto& [l, stack] : towers) j[l] = stack;
  return j;
}

// What the loader proved: the shortest sequence of tasks to the goal when every
// action succeeds, or that the search gave up (docs/scenario-format.md).
nlohmann::json reachJson(const ScenarioFile& s) {
  const Domain d = Domain::fromScenario(s);
  nlohmann::json tasks = nlohmann::json::array();
  for (const golog::IdealTask& t : s.reach.tasks)
    tasks.push_back({{"task", t.task},
                     {"trace", toString(d, t.trace)},
                     {"after", nlohmann::json::parse(t.after.toString(d))}});
  bool proven = s.reach.verdict == golog::Reach::kReached;
  return {{"proven", proven}, {"states", s.reach.states}, {"tasks", tasks}};
}

std::string reachText(const ScenarioFile& s) {
  if (s.reach.verdict != golog::Reach::kReached)
    return "goal: reaching it is unproven (the search gave up after " +
           counted(s.reach.states, "state") + ")";
  return "goal: reached in " + counted(s.reach.tasks.size(), "task") +
         " when every action succeeds (" + counted(s.reach.states, "state") + " searched)";
}

// Each landmark's stack limit (m; null: none), as the loader set it.
nlohmann::json stacksJson(const ScenarioFile& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const LandmarkSpec& l : s.landmarks)
    j[l.name] = std::isfinite(l.max_stack) ? nlohmann::json(l.max_stack) : nlohmann::json();
  return j;
}

std::string stacksText(const ScenarioFile& s) {
  std::string out = "stacks up to:";
  for (const LandmarkSpec& l : s.landmarks)
    out += " " + l.name + " " + significant(l.max_stack, 3) + " m" +
           (&l == &s.landmarks.back() ? "" : ",");
  return out;
}

std::string summary(const ScenarioFile& s, bool json) {
  if (json) {
    nlohmann::json j;
    j["ok"] = true;
    j["file"] = s.file;
    j["name"] = s.name;
    j["seed"] = s.seed;
    j["payloads"] = s.payloads.size();
    j["landmarks"] = s.landmarks.size();
    j["initial"] = {{"towers", towersJson(s.initial_towers)}, {"ground", s.initial_ground}};
    if (s.goal_formula.empty())
      j["goal"] = {{"towers", towersJson(s.goal_towers)}};
    else
      j["goal"] = {{"formula", s.goal_formula}};
    j["tasks"] = s.tasks_path;
    j["max_stack"] = stacksJson(s);
    j["reach"] = reachJson(s);
    return j.dump() + "\n";
  }
  std::string goal = s.goal_formula.empty() ? counted(s.goal_towers.size(), "tower")
                                            : "formula \"" + s.goal_formula + "\"";
  return s.name + ": " + counted(s.payloads.size(), "payload") + ", " +
         counted(s.landmarks.size(), "landmark") +
         "; initial: " + counted(s.initial_towers.size(), "tower") + ", " +
         std::to_string(s.initial_ground.size()) + " on ground; goal: " + goal +
         "; tasks: " + s.tasks_path + "\n" + stacksText(s) + "\n" + reachText(s) + "\nOK\n";
}

}  // namespace

void addCheck(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand("check", "Validate a scenario and its task file");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  auto* resolved = cmd->add_flag("--resolved", opts->resolved,
                                 "print the scenario with every default filled in");
  cmd->add_flag("--json", opts->json, "print one JSON object")->excludes(resolved);
  cmd->callback([selected, opts] {
    *selected = [opts] {
      ScenarioFile s = loadScenario(opts->scenario);
      // Everything is computed before anything is printed: no partial output.
      std::string text = opts->resolved ? dumpScenarioYaml(s) : summary(s, opts->json);
      std::cout << text << std::flush;
      return kOk;
    };
  });
}

}  // namespace pegaso::cli
