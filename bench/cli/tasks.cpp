// `pegaso tasks SCENARIO [--json]`: every executable task instance in the
// scenario's initial state, ranked as the controller's chooseTask ranks them.
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "bench/cli/command.h"
#include "bench/scenario/yaml.h"
#include "controller/golog/parser.h"
#include "controller/golog/task_choice.h"
#include "reasoning/text.h"

namespace pegaso::cli {
namespace {

struct TasksOptions {
  std::string scenario;
  bool json = false;
};

nlohmann::json toJson(const Domain& d, const golog::TaskChoice& c) {
  nlohmann::json instances = nlohmann::json::array();
  for (const auto& i : c.instances) {
    nlohmann::json trace = nlohmann::json::array();
    for (const auto& a : i.trace) trace.push_back(toString(d, a));
    instances.push_back({{"task", i.task},
                         {"trace", trace},
                         {"ep", i.ep},
                         {"progress", i.progress},
                         {"safe", i.safe}});
  }
  const golog::TaskInstance* best = c.chosen();
  return {{"goal_reached", c.goal_reached},
          {"instances", instances},
          {"chosen", best ? nlohmann::json(best - c.instances.data()) : nlohmann::json(nullptr)},
          {"bounded", c.bounded.any()},
          {"bounds", c.bounded.describe()}};
}

std::string toText(const Domain& d, const ScenarioFile& s, const golog::Goal& goal,
                   const golog::TaskChoice& c) {
  std::ostringstream out;
  out << s.name << ": goal " << goal.text(d) << "\n";
  if (c.goal_reached) {
    out << "the goal holds: no task to run\n";
    return out.str();
  }
  out << c.instances.size() << " instance" << (c.instances.size() == 1 ? "" : "s")
      << ", min_safety " << s.controller.min_safety << "\n";
  out << "rank  task        progress  ep      safe  trace\n";
  for (size_t i = 0; i < c.instances.size(); ++i) {
    const auto& t = c.instances[i];
    std::string rank = std::to_string(i + 1), task = t.task;
    rank.resize(std::max<size_t>(rank.size() + 1, 6), ' ');
    task.resize(std::max<size_t>(task.size() + 1, 12), ' ');
    out << rank << task << fixed(t.progress, 4) << "    " << fixed(t.ep, 4) << "  "
        << (t.safe ? "yes   " : "no    ") << toString(d, t.trace) << "\n";
  }
  out << "bounded: " << (c.bounded.any() ? c.bounded.describe() : "no") << "\n";
  return out.str();
}

}  // namespace

void addTasks(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<TasksOptions>();
  auto* cmd = app.add_subcommand(
      "tasks",
      "Every executable task instance in the initial state, ranked by expected progress "
      "and EP");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->callback([selected, opts] {
    *selected = [opts] {
      ScenarioFile s = loadScenario(opts->scenario);
      Domain d = Domain::fromScenario(s);
      golog::Library lib = golog::loadLibrary(s.tasks_path, d);
      golog::Goal goal = golog::Goal::fromScenario(d, s);
      FailureModel model = FailureModel::fromSpec(d, s.model);
      golog::TaskChoice c = chooseTask(lib, goal, model, Belief::known(State::initial(d, s)),
                                       golog::TaskChoiceSettings::fromSpec(s.controller));
      // Everything is computed before anything is printed: no partial output.
      std::string text = opts->json ? toJson(d, c).dump() + "\n" : toText(d, s, goal, c);
      std::cout << text << std::flush;
      return kOk;
    };
  });
}

}  // namespace pegaso::cli
