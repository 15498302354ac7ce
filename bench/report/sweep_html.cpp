#include "bench/report/sweep_html.h"

#include <sstream>
#include <vector>

#include "bench/mc/interval.h"
#include "bench/report/gnuplot.h"
#include "bench/report/html.h"
#include "bench/report/sweep.h"
#include "bench/scenario/field.h"
#include "reasoning/text.h"

namespace pegaso::report {
namespace {

using json = nlohmann::ordered_json;

const char* const kSweepStyle = R"css(
.plot { display: flex; flex-wrap: wrap; gap: 6px 28px; align-items: flex-start; }
.plot svg { max-width: 100%; height: auto; border: 1px solid #d3d9e0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
)css";

std::string num(const json& v) {
  if (v.is_null()) return "NaN";  // gnuplot leaves the point out
  return significant(v.get<double>(), 9);
}

// One plot's data: per condition of the panel (rgb 0 for depth, depth 0
// for rgb) its index, its sigma and each mode's state accuracy, lo, hi.
std::string panelData(const json& sweep, const char* axis, const char* other) {
  std::string out = "# x sigma then value lo hi per mode\n";
  int x = 0;
  for (const json& c : sweep["conditions"]) {
    if (c[other].get<double>() != 0) continue;
    out += std::to_string(x++) + " \"" + shortest(c[axis].get<double>()) + "\"";
    for (const char* mode : report::kModes) {
      const json& a = c["modes"][mode]["state_accuracy"];
      out += " " + num(a["value"]) + " " + num(a["lo"]) + " " + num(a["hi"]);
    }
    out += "\n";
  }
  return out;
}

std::string panelScript(const std::string& name, const std::string& xlabel) {
  return "reset\nset encoding utf8\nset terminal svg size 560,420 noenhanced font \"sans,12\" "
         "background rgb \"#ffffff\" name \"" +
         name + "\"\nset output \"" + name +
         ".svg\"\nset border lc rgb \"#6b7785\"\nset grid lc rgb \"#d3d9e0\"\n"
         "set offsets 0.5,0.5,0,0\nset yrange [*:1.01]\nset xtics scale 0\n"
         "set xlabel \"" +
         xlabel + "\"\nset ylabel \"state accuracy (95% interval)\"\n" +
         "set key outside bottom center horizontal\nplot \"" + name +
         ".dat\" using ($1-0.15):3:4:5:xticlabels(2) with yerrorbars pt 7 ps 0.9 lw 1.5 "
         "lc rgb \"#8a949f\" title \"zero_one\", \\\n  \"\" using 1:6:7:8 with yerrorbars pt 5 "
         "ps 0.9 lw 1.5 lc rgb \"#23415f\" title \"calibrated\", \\\n  \"\" using "
         "($1+0.15):9:10:11 "
         "with yerrorbars pt 9 ps 1 lw 1.5 lc rgb \"#2f8a4c\" title \"second_look\"\n";
}

bool hasRgb(const json& sweep) {
  for (const json& c : sweep["conditions"])
    if (c["rgb_sigma"].get<double>() > 0) return true;
  return false;
}

std::vector<std::string> drawPlots(const json& sweep) {
  GnuplotJob job;
  const auto add = [&](const std::string& name, const char* axis, const char* other,
                       const std::string& xlabel) {
    job.data.emplace_back(name + ".dat", panelData(sweep, axis, other));
    job.script += panelScript(name, xlabel);
    job.outputs.push_back(name + ".svg");
  };
  add("depth", "depth_sigma", "rgb_sigma", "depth sigma (m), rgb 0");
  if (hasRgb(sweep)) add("rgb", "rgb_sigma", "depth_sigma", "rgb sigma (full scale), depth 0");
  return runGnuplot(job);
}

std::string cell(const json& interval) {
  return "<td class=\"num\">" + report::escapeHtml(mc::toText(mc::intervalFromJson(interval))) +
         "</td>";
}

std::string sigma(const json& v) { return report::escapeHtml(shortest(v.get<double>())); }

std::string table(const json& sweep) {
  std::string t =
      "<table class=\"sweep\" id=\"sweep\">\n<tr><th>rgb sigma</th><th>depth sigma (m)</th>"
      "<th>mode</th><th>runs</th><th>tasks</th><th>state accuracy</th><th>history accuracy</th>"
      "<th>optimal history accuracy</th><th>goal rate</th><th>unexplained</th>"
      "<th>longest wrong streak</th></tr>\n";
  for (const json& c : sweep["conditions"])
    for (const auto& [mode, m] : c["modes"].items())
      t += "<tr data-condition=\"" + report::esc(c["name"]) + "\" data-mode=\"" +
           report::escapeHtml(mode) + "\"><td class=\"num\">" + sigma(c["rgb_sigma"]) +
           "</td><td class=\"num\">" + sigma(c["depth_sigma"]) + "</td><td>" +
           report::escapeHtml(mode) + "</td><td class=\"num\">" + report::esc(m["runs"]) +
           "</td><td class=\"num\">" + report::esc(m["tasks"]) + "</td>" +
           cell(m["state_accuracy"]) + cell(m["history_accuracy"]) +
           cell(m["optimal_history_accuracy"]) + cell(m["goal_rate"]) + "<td class=\"num\">" +
           report::esc(m["unexplained"]["tasks"]) + "</td><td class=\"num\">" +
           report::esc(m["longest_wrong_streak"]["tasks"]) + "</td></tr>\n";
  return t + "</table>\n";
}

}  // namespace

std::string sweepReportHtml(const json& sweep) {
  const json& p = sweep["sweep"];
  const std::vector<std::string> plots = drawPlots(sweep);
  std::ostringstream o;
  o << report::pageStart("pegaso sweep: " + report::text(p["scenario"]), kSweepStyle)
    << "<header>\n<h1>pegaso sweep: " << report::esc(p["scenario"]) << "</h1>\n<p>"
    << report::esc(p["file"]) << ": " << report::esc(p["runs"]) << " " << report::esc(p["world"])
    << " runs per condition and mode, seed " << report::esc(p["seed"]) << "; sensor models from "
    << report::esc(p["samples"]) << " arrangements; second look below "
    << report::esc(p["look_again_below"]) << ", at most " << report::esc(p["max_looks"])
    << " looks.</p>\n</header>\n<main>\n<section id=\"table\">\n<h2>By condition and mode</h2>\n"
    << table(sweep) << "</section>\n<section id=\"plots\">\n<h2>State accuracy against noise</h2>\n"
    << "<figure class=\"plot\">\n";
  for (const std::string& svg : plots) o << svg << "\n";
  o << "<figcaption>State accuracy with its 95% Wilson interval per condition: zero_one "
       "diagnoses with the exact sensor model, calibrated with the condition's calibrated model, "
       "second_look with it and the second look.</figcaption>\n</figure>\n</section>\n</main>\n"
    << report::kPageEnd;
  return o.str();
}

}  // namespace pegaso::report
