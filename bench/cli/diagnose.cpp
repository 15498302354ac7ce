// `pegaso diagnose SCENARIO --plan P --observed STATE [--json]`: the
// preferred explanation of an observed state after a plan from the
// scenario's initial state; no physics.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "bench/cli/command.h"
#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "reasoning/diagnosis.h"
#include "reasoning/text.h"

namespace pegaso::cli {

namespace {

struct DiagnoseOptions {
  std::string scenario, plan, observed, preference;
  int alternatives = 3;
  bool json = false;
};

nlohmann::json toJson(const Domain& d, const Diagnosis& g, Preference pref) {
  nlohmann::json j = {{"consistent", g.consistent}, {"preference", preferenceName(pref)}};
  if (!g.consistent) {
    j["state"] = g.perceived ? toJson(d, *g.perceived) : nlohmann::json(nullptr);
    return j;
  }
  j["history"] = toStrings(d, g.best.event);
  j["explained"] = toStrings(d, g.explained.history);
  j["probability"] = g.best.probability;
  j["posterior"] = g.best.posterior;
  j["state"] = toJson(d, g.state);
  j["state_posterior"] = g.state_posterior;
  nlohmann::json alts = nlohmann::json::array();
  for (auto& a : g.alternatives)
    alts.push_back({{"history", toStrings(d, a.event)},
                    {"probability", a.probability},
                    {"posterior", a.posterior}});
  j["alternatives"] = alts;
  return j;
}

std::string toText(const Domain& d, const Diagnosis& g, Preference pref) {
  std::ostringstream out;
  if (!g.consistent) {
    out << "unexplained: no history of the plan leads to the observed state\n";
    if (g.perceived) out << "belief reset to " << g.perceived->toString(d) << "\n";
    return out.str();
  }
  out << "explained (" << preferenceName(pref) << "): " << toString(d, g.best.event) << "\n"
      << "probability " << significant(g.best.probability, 6) << ", posterior "
      << significant(g.best.posterior, 6) << "\n"
      << "state " << g.state.toString(d) << ", posterior " << significant(g.state_posterior, 6)
      << "\n";
  for (size_t i = 0; i < g.alternatives.size(); ++i)
    out << "alternative " << i + 1 << ": " << toString(d, g.alternatives[i].event)
        << " (probability " << significant(g.alternatives[i].probability, 6) << ")\n";
  return out.str();
}

}  // namespace

void addDiagnose(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<DiagnoseOptions>();
  auto* cmd = app.add_subcommand(
      "diagnose", "The preferred explanation of an observed state after a plan, no physics");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--plan", opts->plan, "\"goTo(p1); grasp(p1); moveTo(p1,l3)\"")->required();
  cmd->add_option("--observed", opts->observed,
                  "the state seen: {\"towers\": {...}, \"ground\": [...], \"holding\": null, "
                  "\"ee\": \"l0\"}")
      ->required();
  cmd->add_option("--preference", opts->preference,
                  "map or paper (default: the scenario's model.diagnosis.preference)");
  cmd->add_option("--alternatives", opts->alternatives, "how many alternative explanations")
      ->check(CLI::Range(0, kMaxAlternatives))
      ->capture_default_str();
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->callback([selected, opts] {
    *selected = [opts] {
      ScenarioFile s = loadScenario(opts->scenario);
      Domain d = Domain::fromScenario(s);
      FailureModel model = FailureModel::fromSpec(d, s.model);
      Preference pref =
          parsePreference(opts->preference.empty() ? s.model.preference : opts->preference);
      checkOneLine(opts->plan, "--plan");
      Plan plan = parsePlan(d, opts->plan);
      State seen = parseState(d, opts->observed, "--observed");
      Diagnosis g = diagnose(d, model, Belief::known(State::initial(d, s)), plan,
                             perceptsOf(d, seen), pref, opts->alternatives);
      std::string out = opts->json ? toJson(d, g, pref).dump() + "\n" : toText(d, g, pref);
      std::cout << out << std::flush;
      return kOk;
    };
  });
}

}  // namespace pegaso::cli
