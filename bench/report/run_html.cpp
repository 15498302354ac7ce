#include "bench/report/run_html.h"

#include <cstdio>
#include <sstream>
#include <vector>

#include "bench/report/run_html_parts.h"
#include "reasoning/text.h"

namespace pegaso::report {
namespace {

using nlohmann::json;
using report::esc;

std::string secondsText(const json& s) {
  std::ostringstream o;
  o << fixed(s["total"].get<double>(), 1) << " s (";
  const char* stages[] = {"physics", "planning", "render", "vision", "reasoning"};
  for (int i = 0; i < 5; ++i)
    o << (i ? ", " : "") << stages[i] << " " << fixed(s[stages[i]].get<double>(), 1);
  return o.str() + ")";
}

std::string countText(int k, int n) {
  return std::to_string(k) + " of " + std::to_string(n) + (k == n ? "" : " (wrong ones marked)");
}

void summary(std::ostream& o, const json& r) {
  const json& a = r["accuracy"];
  const int n = a["tasks"].get<int>();
  const bool stop_ok = r["stop_reason"] == "goal";
  o << "<header>\n<h1>pegaso run: " << esc(r["scenario"]) << "</h1>\n"
    << "<table class=\"summary\" id=\"summary\">\n"
    << report::row("scenario",
                   esc(r["scenario"]) + " <span class=\"muted\">" + esc(r["file"]) + "</span>")
    << report::row("seed", esc(r["seed"])) << report::row("world", esc(r["world"]))
    << report::row("goal", "<code>" + esc(r["goal"]) + "</code>")
    << report::row("goal reached", report::badge(r["goal_reached"].get<bool>(), "yes", "no") +
                                       " believed; " +
                                       report::badge(r["goal_true"].get<bool>(), "holds", "fails") +
                                       " in the true state")
    << report::row("stop reason",
                   report::badge(stop_ok, esc(r["stop_reason"]), esc(r["stop_reason"])) + " " +
                       esc(r["stop_detail"]))
    << report::row("tasks", std::to_string(n))
    << report::row("history diagnosed", countText(a["history_correct"].get<int>(), n))
    << report::row("believed state true", countText(a["state_correct"].get<int>(), n))
    << report::row("time", secondsText(r["seconds"])) << "</table>\n</header>\n";
}

void timeline(std::ostream& o, const json& r) {
  o << "<nav>\n<h2>Timeline</h2>\n<ol class=\"timeline\">\n";
  for (const json& t : r["tasks"]) {
    const std::string id = std::to_string(t["index"].get<int>());
    o << "<li><a href=\"#task-" << id << "\">" << esc(t["task"]) << "</a> <code>"
      << esc(report::joined(t["trace"], "; ")) << "</code> EP " << fixed(t["ep"].get<double>(), 4)
      << " " << report::badge(t["history_correct"].get<bool>(), "diagnosed", "misdiagnosed") << " "
      << report::badge(t["state_correct"].get<bool>(), "state right", "state wrong") << "</li>\n";
  }
  o << "</ol>\n<p class=\"stop\">stopped: <b>" << esc(r["stop_reason"]) << "</b> — "
    << esc(r["stop_detail"]) << "</p>\n</nav>\n";
}

// A belief of several states (docs/theory.md, "The closed loop"): its most
// probable states with their masses.
void beliefList(std::ostream& o, const json& b) {
  if (b["states"].get<int>() < 2) return;
  o << "<p class=\"belief\">belief of " << b["states"].get<int>() << " states (pruned mass "
    << significant(b["dropped"].get<double>(), 3)
    << "), the most probable:</p>\n<ol class=\"belief\">\n";
  for (const json& w : b["top"])
    o << "<li>" << significant(w["p"].get<double>(), 6) << " <code>" << esc(w["state"].dump())
      << "</code></li>\n";
  o << "</ol>\n";
}

void diagnosisLine(std::ostream& o, const json& t) {
  const json& g = t["diagnosis"];
  o << "<p class=\"diagnosis\">";
  if (g["consistent"].get<bool>())
    o << "diagnosis: explained, probability " << significant(g["probability"].get<double>(), 6)
      << ", posterior " << significant(g["posterior"].get<double>(), 6) << "; state posterior "
      << significant(g["state_posterior"].get<double>(), 6);
  else
    o << "diagnosis: <b>unexplained</b>: no history of the trace leads to what was observed";
  o << "; belief from: <b>" << esc(t["belief_source"]) << "</b>; observation "
    << (t["observed_state"].is_null() ? "fixes no state" : "fixes the state") << "</p>\n";
  beliefList(o, t["belief"]);
  if (g["alternatives"].empty()) return;
  o << "<ol class=\"alternatives\">\n";
  for (const json& a : g["alternatives"])
    o << "<li>alternative <code>" << esc(report::joined(a["history"], " "))
      << "</code> probability " << significant(a["probability"].get<double>(), 6) << ", posterior "
      << significant(a["posterior"].get<double>(), 6)
      << (a["history"] == t["true_history"] ? " <span class=\"badge ok\">the true history</span>"
                                            : "")
      << "</li>\n";
  o << "</ol>\n";
}

// A task that looked again (docs/design.md, "The second look"): each look,
// its percepts that disagree with what its point finally explained, and
// the explained state's posterior after it.
void looksTable(std::ostream& o, const json& t) {
  if (!t.contains("looks")) return;
  o << "<table class=\"looks\">\n<tr><th>look</th><th>after action</th><th>known percepts</th>"
    << "<th>disagreeing with the explained state</th><th>state posterior after it</th></tr>\n";
  for (const json& l : t["looks"]) {
    std::string disagreeing = "unexplained";
    if (!l["disagreeing"].is_null()) {
      disagreeing.clear();
      for (const json& p : l["disagreeing"])
        disagreeing += (disagreeing.empty() ? "" : " ") + std::string("<code>") +
                       esc(p["percept"]) + " = " + std::to_string(p["value"].get<int>()) +
                       "</code>";
      if (disagreeing.empty()) disagreeing = "none";
    }
    o << "<tr><td>" << l["number"].get<int>() << "</td><td>" << l["executed"].get<int>()
      << "</td><td>" << l["known_percepts"].get<int>() << "</td><td>" << disagreeing << "</td><td>"
      << (l["consistent"].get<bool>() ? significant(l["state_posterior"].get<double>(), 6)
                                      : std::string("unexplained"))
      << "</td></tr>\n";
  }
  o << "</table>\n";
}

void taskSection(std::ostream& o, const json& t) {
  const int index = t["index"].get<int>();
  o << "<section class=\"task\" id=\"task-" << index << "\" data-index=\"" << index
    << "\" data-task=\"" << esc(t["task"]) << "\">\n<h2>Task " << index + 1 << ": "
    << esc(t["task"]) << " <span class=\"muted\">EP " << fixed(t["ep"].get<double>(), 4)
    << ", progress " << fixed(t["progress"].get<double>(), 4) << "</span> "
    << report::badge(t["history_correct"].get<bool>(), "history diagnosed", "history misdiagnosed")
    << " " << report::badge(t["state_correct"].get<bool>(), "state right", "state wrong")
    << "</h2>\n<p class=\"trace\">trace: <code>" << esc(report::joined(t["trace"], "; "))
    << "</code></p>\n";
  report::instances(o, t);
  report::frames(o, t["frames"]);
  report::clips(o, t["clips"]);
  diagnosisLine(o, t);
  looksTable(o, t);
  o << "<div class=\"compare\">\n";
  report::histories(o, t["true_history"], t["diagnosis"]["history"], "true history",
                    "diagnosed history");
  report::states(o, t["believed_state"], t["true_state"]);
  o << "</div>\n";
  report::mismatches(o, t["mismatches"]);
  o << "<p class=\"muted\">" << secondsText(t["seconds"]) << "</p>\n</section>\n";
}

void runSection(std::ostream& o, const json& r) {
  o << "<section class=\"run\" id=\"run\">\n<h2>The whole run</h2>\n";
  if (!r["fault"].is_null())
    o << "<p class=\"fault\">the world faulted: " << esc(r["fault"]) << "</p>\n";
  if (!r["refused"].empty()) {
    o << "<h3>Refused instances (EP below min_safety " << fixed(r["min_safety"].get<double>(), 4)
      << ")</h3>\n";
    report::instanceTable(o, json::array(), json::array(), r["refused"]);
  }
  o << "<h3>True history</h3>\n<ol class=\"run-history\">\n";
  for (const json& t : r["tasks"])
    o << "<li>" << esc(t["task"]) << ": " << report::steps(t["true_history"]) << "</li>\n";
  if (!r["unfinished_history"].empty())
    o << "<li>unfinished: " << report::steps(r["unfinished_history"]) << "</li>\n";
  o << "</ol>\n";
  if (!r["unfinished_clips"].is_null()) {
    o << "<h3>Filmed after the last task</h3>\n";
    report::clips(o, r["unfinished_clips"]);
  }
  o << "<h3>Final state</h3>\n";
  report::states(o, r["final_believed_state"], r["final_true_state"]);
  report::mismatches(o, r["mismatches"]);
  o << "</section>\n";
}

}  // namespace

std::string reportHtml(const json& r) {
  std::ostringstream o;
  o << report::pageStart(
      "pegaso run: " + report::text(r["scenario"]) + " (seed " + report::text(r["seed"]) + ")",
      report::kRunStyle);
  summary(o, r);
  timeline(o, r);
  o << "<main>\n";
  for (const json& t : r["tasks"]) taskSection(o, t);
  runSection(o, r);
  o << "</main>\n" << report::kPageEnd;
  return o.str();
}

}  // namespace pegaso::report
