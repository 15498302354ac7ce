// Scenario files (docs/scenario-format.md): YAML in, a validated ScenarioFile out, and
// the resolved Scenario back to YAML.
#pragma once

#include <filesystem>
#include <string>
#include <utility>

#include "bench/scenario/scenario_file.h"
#include "controller/golog/ast.h"

namespace pegaso {

// Loads and validates; throws InputError("message", file, line) naming the offending line.
ScenarioFile loadScenario(const std::filesystem::path& file);

// Loads and validates `yaml` as if it were the content of `file` (which
// names the errors and anchors the relative `tasks` path; it is not read).
// Both write the scenario's reach_warning, if any, to stderr unless told not to.
ScenarioFile loadScenarioText(const std::string& yaml, const std::filesystem::path& file,
                              bool warn = true);

// The resolved scenario (every default filled in) as YAML that loads to the same Scenario.
std::string dumpScenarioYaml(const ScenarioFile& s);

// The one place where a scenario's task library is checked (docs/scenario-format.md,
// "Validation"): it must exist and parse (docs/task-language.md). `line` is the line of
// the scenario that names it, for the message when the file is missing. The library read.
golog::Library validateTaskFile(const Scenario& s, int line);
// goal.formula in the task language (docs/task-language.md); text_start is where its text
// starts in the scenario file (line, column), for the message.
void validateGoalFormula(const Scenario& s, std::pair<int, int> text_start);

// The goal under ideal outcomes (docs/scenario-format.md, "Reaching the goal"): s.reach,
// or an InputError at the goal's line (goal_line) when the task library cannot reach it.
// A search that runs out of budget first, or a goal beyond max_tasks, sets s.reach_warning.
void validateGoalReachable(ScenarioFile& s, const golog::Library& lib, int goal_line);

}  // namespace pegaso
