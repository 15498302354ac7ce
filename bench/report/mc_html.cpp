#include "bench/report/mc_html.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "bench/mc/interval.h"
#include "bench/report/html.h"
#include "reasoning/text.h"

namespace pegaso::report {
namespace {

using json = nlohmann::ordered_json;
using report::esc;

const char* const kMcStyle = R"css(
.plot { display: flex; flex-wrap: wrap; gap: 6px 28px; align-items: flex-start; }
.plot svg { max-width: 100%; height: auto; border: 1px solid #d3d9e0; }
figcaption { max-width: 640px; }
tr.off td { background: #fde3e0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
ul.faults { color: #c0392b; }
)css";

std::string interval(const json& j) { return mc::toText(mc::intervalFromJson(j)); }

// A row of the summary table, its figure named by data-key for readers of the DOM.
std::string keyed(const std::string& key, const std::string& name, const std::string& value) {
  return "<tr data-key=\"" + report::escapeHtml(key) + "\"><th>" + report::escapeHtml(name) +
         "</th><td>" + value + "</td></tr>\n";
}

// How far the history accuracy falls below an optimum (text).
std::string belowOptimum(const json& s, const char* optimum) {
  const json &h = s["history_accuracy"]["value"], &o = s[optimum]["value"];
  if (h.is_null() || o.is_null()) return "";
  const double gap = o.get<double>() - h.get<double>();
  return "; history accuracy " + fixed(std::abs(gap), 4) + (gap >= 0 ? " below it" : " above it");
}

// The calibration in one line: EP's mean excess over the observed frequency,
// and how many bins' intervals hold their mean EP.
std::string calibrationLine(const json& bins) {
  double excess = 0;
  int64_t n = 0, held = 0;
  for (const json& b : bins) {
    const double ep = b["mean_ep"].get<double>(), lo = b["observed"]["lo"].get<double>();
    const int64_t k = b["n"].get<int64_t>();
    excess += static_cast<double>(k) * (ep - b["observed"]["value"].get<double>());
    n += k;
    held += lo <= ep && ep <= b["observed"]["hi"].get<double>();
  }
  if (n == 0) return "no task executed";
  char sign = excess >= 0 ? '+' : '-';
  return "mean EP minus observed frequency " + std::string(1, sign) +
         fixed(std::abs(excess) / static_cast<double>(n), 4) + "; " + std::to_string(held) +
         " of " + std::to_string(bins.size()) + " bins hold their mean EP in their interval";
}

std::string gatesCell(const json& s, const std::vector<mc::Gate>& gates) {
  if (gates.empty()) return "none asked for";
  std::string out;
  for (const mc::Gate& g : gates) {
    const double lo = s[g.name]["lo"].get<double>();
    out += (out.empty() ? "" : "<br>") + std::string("<span class=\"gate\" data-gate=\"") +
           report::escapeHtml(g.name) + "\">" + report::escapeHtml(g.name) + " &ge; " +
           significant(g.min, 6) + ": lower bound " + fixed(lo, 4) + " " +
           report::badge(lo >= g.min, "passed", "failed") + "</span>";
  }
  return out;
}

std::string stopReasons(const json& stops) {
  std::string out;
  for (const auto& [reason, n] : stops.items())
    out += (out.empty() ? "" : ", ") + report::escapeHtml(reason) + " " + esc(n);
  return out.empty() ? "none" : out;
}

// The summary's rows of accuracy: the figures and how they compare.
std::string accuracyRows(const json& s) {
  return keyed("state_accuracy", "state accuracy", interval(s["state_accuracy"])) +
         keyed("history_accuracy", "history accuracy", interval(s["history_accuracy"])) +
         keyed("optimal_history_accuracy", "optimal, believed model",
               interval(s["optimal_history_accuracy"]) +
                   belowOptimum(s, "optimal_history_accuracy")) +
         keyed("optimal_history_accuracy_true_model", "optimal, injection model",
               interval(s["optimal_history_accuracy_true_model"]) +
                   belowOptimum(s, "optimal_history_accuracy_true_model")) +
         keyed("calibration", "calibration", calibrationLine(s["calibration"]));
}

// The most consecutive wrong beliefs of one run, and the run.
std::string wrongStreak(const json& s) {
  const json& w = s["longest_wrong_streak"];
  if (w["run"].is_null()) return "0 tasks";
  return esc(w["tasks"]) + " tasks (run " + esc(w["run"]) + ")";
}

// The summary's rows of what went wrong, how fast, and the gates.
std::string otherRows(const json& s, const std::vector<mc::Gate>& gates) {
  const json& t = s["timing"];
  const int64_t faults = s["sim_faults"]["runs"].get<int64_t>();
  return keyed("unexplained", "unexplained",
               esc(s["unexplained"]["tasks"]) + " tasks, rate " +
                   interval(s["unexplained"]["rate"])) +
         keyed("longest_wrong_streak", "longest wrong streak", wrongStreak(s)) +
         keyed("mismatches", "mismatches",
               esc(s["mismatches"]["count"]) + " in " + esc(s["mismatches"]["runs"]) + " runs") +
         keyed("sim_faults", "sim faults",
               report::badge(faults == 0, "0 runs", std::to_string(faults) + " runs")) +
         keyed("stop_reasons", "stop reasons", stopReasons(s["stop_reasons"])) +
         keyed("runs_per_second", "speed",
               fixed(t["runs_per_second"].get<double>(), 1) + " runs/s, " +
                   fixed(t["wall_seconds"].get<double>(), 1) + " s wall, " + esc(t["jobs"]) +
                   " jobs") +
         keyed("gates", "gates", gatesCell(s, gates));
}

void summary(std::ostream& o, const json& s, const std::vector<mc::Gate>& gates) {
  const json& p = s["mc"];
  o << "<header>\n<h1>pegaso mc: " << esc(p["scenario"]) << "</h1>\n"
    << "<table class=\"summary\" id=\"summary\">\n"
    << keyed("scenario", "scenario",
             esc(p["scenario"]) + " <span class=\"muted\">" + esc(p["file"]) + "</span>")
    << keyed("mc", "world, seed, shard",
             esc(p["world"]) + ", seed " + esc(p["seed"]) + ", shard " + esc(p["shard"]))
    << keyed("runs", "runs", esc(s["runs"]))
    << keyed("goal_rate", "goal rate", interval(s["goal_rate"]))
    << keyed("goal_true_rate", "goal true", interval(s["goal_true_rate"]))
    << keyed("tasks", "tasks", esc(s["tasks"])) << accuracyRows(s) << otherRows(s, gates)
    << "</table>\n</header>\n";
}

// A section with its plot (or why there is none), its caption and its table.
void section(std::ostream& o, const std::string& id, const std::string& title,
             const std::optional<std::string>& svg, const std::string& caption,
             const std::string& table) {
  o << "<section id=\"" << id << "\">\n<h2>" << report::escapeHtml(title)
    << "</h2>\n<div class=\"plot\">\n<figure>\n"
    << (svg ? *svg : "<p class=\"muted\">no task was executed: nothing to plot</p>")
    << "\n<figcaption>" << caption << "</figcaption>\n</figure>\n"
    << table << "</div>\n</section>\n";
}

std::string calibrationTable(const json& bins) {
  std::string t =
      "<table class=\"bins\">\n<tr><th>EP</th><th>tasks</th><th>mean EP</th>"
      "<th>observed [95%]</th></tr>\n";
  for (const json& b : bins) {
    const double ep = b["mean_ep"].get<double>();
    const bool off =
        ep < b["observed"]["lo"].get<double>() || ep > b["observed"]["hi"].get<double>();
    t += std::string("<tr class=\"") + (off ? "off" : "on") + "\"><td>" +
         fixed(b["from"].get<double>(), 1) + "&ndash;" + fixed(b["to"].get<double>(), 1) +
         "</td><td class=\"num\">" + esc(b["n"]) + "</td><td class=\"num\">" + fixed(ep, 4) +
         "</td><td>" + interval(b["observed"]) + "</td></tr>\n";
  }
  return t + "</table>\n";
}

std::string accuracyRow(const std::string& name, const json& a) {
  return "<tr data-task=\"" + report::escapeHtml(name) + "\"><td>" + report::escapeHtml(name) +
         "</td><td class=\"num\">" + esc(a["tasks"]) + "</td><td>" + interval(a["state_accuracy"]) +
         "</td><td>" + interval(a["history_accuracy"]) + "</td><td>" +
         interval(a["optimal_history_accuracy"]) + "</td><td>" +
         interval(a["optimal_history_accuracy_true_model"]) + "</td></tr>\n";
}

std::string accuracyTable(const json& s) {
  std::string t =
      "<table class=\"by-task\">\n<tr><th>task</th><th>tasks</th><th>state</th>"
      "<th>history</th><th>optimal, believed</th><th>optimal, injection</th></tr>\n" +
      accuracyRow("all tasks", s);
  for (const auto& [task, a] : s["by_task"].items()) t += accuracyRow(task, a);
  return t + "</table>\n";
}

std::string injectedTable(const json& injected) {
  std::string t =
      "<table class=\"injected\">\n<tr><th>kind</th><th>injected</th>"
      "<th>expected</th><th>sd</th><th>z</th></tr>\n";
  for (const auto& [kind, e] : injected.items()) {
    const bool off = !e["z"].is_null() && std::abs(e["z"].get<double>()) > 3;
    t += std::string("<tr class=\"") + (off ? "off" : "on") + "\" data-kind=\"" +
         report::escapeHtml(kind) + "\"><td>" + report::escapeHtml(kind) +
         "</td><td class=\"num\">" + esc(e["observed"]) + "</td><td class=\"num\">" +
         fixed(e["expected"].get<double>(), 1) + "</td><td class=\"num\">" +
         fixed(e["sd"].get<double>(), 1) + "</td><td class=\"num\">" +
         (e["z"].is_null() ? "-" : fixed(e["z"].get<double>(), 2)) + "</td></tr>\n";
  }
  return t + "</table>\n";
}

std::string timeTable(const json& seconds) {
  std::string t = "<table class=\"time\">\n<tr><th>stage</th><th>seconds</th></tr>\n";
  for (const auto& [stage, v] : seconds.items())
    t += "<tr><td>" + report::escapeHtml(stage) + "</td><td class=\"num\">" +
         fixed(v.get<double>(), 3) + "</td></tr>\n";
  return t + "</table>\n";
}

void faults(std::ostream& o, const json& f) {
  if (f["messages"].empty()) return;
  o << "<section id=\"faults\">\n<h2>Sim faults</h2>\n<ul class=\"faults\">\n";
  for (const json& m : f["messages"])
    o << "<li>" << esc(m["runs"]) << " runs: " << esc(m["message"]) << "</li>\n";
  o << "</ul>\n</section>\n";
}

}  // namespace

std::string mcReportHtml(const json& s, const std::vector<mc::Gate>& gates, const McPlots& plots) {
  std::ostringstream o;
  o << report::pageStart(
      "pegaso mc: " + report::text(s["mc"]["scenario"]) + " (" + report::text(s["runs"]) + " runs)",
      kMcStyle);
  summary(o, s, gates);
  o << "<main>\n";
  section(o, "calibration", "Calibration of EP", plots.calibration,
          "Each point is a bin of the chosen instances' EP (width 0.1): its mean EP against how "
          "often the task's ideal outcome held in the true state, with its 95% Wilson interval "
          "and its number of tasks. A calibrated EP lies on the dashed diagonal.",
          calibrationTable(s["calibration"]));
  section(o, "accuracy", "Accuracy by task", plots.accuracy,
          "State and history accuracy with their 95% intervals, over all tasks and by task; the "
          "bars are the Bayes-optimal history accuracy under the believed model and, where it "
          "differs, under the injection (true) model.",
          accuracyTable(s));
  section(o, "injected", "Injected events", plots.injected,
          "Events injected by kind beside their expected count under the injection model, with "
          "&plusmn;1.96 sd; z = (injected &minus; expected) / sd. Rows with |z| &gt; 3 are marked.",
          injectedTable(s["injected"]));
  section(o, "time", "Time by stage", plots.time,
          "The runs' seconds by stage, summed over the runs; other is the rest of their wall "
          "time, building the worlds among it.",
          timeTable(s["timing"]["seconds"]));
  faults(o, s["sim_faults"]);
  o << "</main>\n" << report::kPageEnd;
  return o.str();
}

}  // namespace pegaso::report
