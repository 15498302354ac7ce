#include "bench/report/mc_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "bench/report/gnuplot.h"
#include "reasoning/text.h"

namespace pegaso::report {
namespace {

using json = nlohmann::ordered_json;

// A label as a quoted field of a data file: characters other than letters,
// digits, blanks, '_', '.', '-', '+', '(', ')', '%' and ',' become '?'.
std::string label(const std::string& text) {
  std::string out = "\"";
  for (char c : text)
    out += std::isalnum(static_cast<unsigned char>(c)) ||
                   std::string(" _.-+()%,").find(c) != std::string::npos
               ? c
               : '?';
  return out + "\"";
}

// The head of one plot in the script: its terminal (SVG, `name` naming its
// groups), its output file, and the settings the plots share.
std::string head(const std::string& name, int width, int height) {
  return "reset\nset encoding utf8\nset terminal svg size " + std::to_string(width) + "," +
         std::to_string(height) +
         " noenhanced font \"sans,12\" background rgb \"#ffffff\" name \"" + name +
         "\"\nset output \"" + name + ".svg\"\nset border lc rgb \"#6b7785\"\n" +
         "set grid lc rgb \"#d3d9e0\"\nset key noautotitle\n";
}

std::string calibrationData(const json& bins) {
  std::string out = "# mean_ep observed lo hi n\n";
  for (const json& b : bins)
    out += significant(b["mean_ep"].get<double>(), 9) + " " +
           significant(b["observed"]["value"].get<double>(), 9) + " " +
           significant(b["observed"]["lo"].get<double>(), 9) + " " +
           significant(b["observed"]["hi"].get<double>(), 9) + " " +
           std::to_string(b["n"].get<int64_t>()) + "\n";
  return out;
}

const char* const kCalibration = R"gp(set size ratio -1
set xtics 0.1
set ytics 0.1
set xlabel "predicted EP (the mean of its bin)"
set ylabel "observed frequency of the ideal outcome"
set key top left
plot x with lines dt 2 lw 1.5 lc rgb "#8a949f" title "perfect calibration", \
     "calibration.dat" using 1:2:3:4 with yerrorbars pt 7 ps 0.9 lw 1.5 lc rgb "#23415f", \
     "calibration.dat" using 1:2:(sprintf("n %d", $5)) with labels left offset char 1,0 \
       font "sans,10" tc rgb "#4a5560"
)gp";

// The lowest EP or lower bound of the bins, rounded down to a tenth: the
// plot shows [that, 1] on both axes.
double calibrationFloor(const json& bins) {
  double low = 1;
  for (const json& b : bins)
    low = std::min({low, b["mean_ep"].get<double>(), b["observed"]["lo"].get<double>()});
  return std::clamp(std::floor(low * 10) / 10, 0.0, 0.9);
}

std::pair<std::string, std::string> calibrationPlot(const json& bins) {
  const std::string range = "[" + significant(calibrationFloor(bins), 9) + ":1]";
  return {calibrationData(bins),
          "set xrange " + range + "\nset yrange " + range + "\n" + kCalibration};
}

// One group of the accuracy plot: x, its label and the four accuracies.
std::string accuracyRow(int x, const std::string& name, const json& a) {
  const auto w = [](const json& i) {
    return significant(i["value"].get<double>(), 9) + " " + significant(i["lo"].get<double>(), 9) +
           " " + significant(i["hi"].get<double>(), 9);
  };
  return std::to_string(x) + " " + label(name) + " " + w(a["state_accuracy"]) + " " +
         w(a["history_accuracy"]) + " " +
         significant(a["optimal_history_accuracy"]["value"].get<double>(), 9) + " " +
         significant(a["optimal_history_accuracy_true_model"]["value"].get<double>(), 9) + "\n";
}

// The lowest figure the accuracy plot shows, rounded down to 0.05 with room below.
double accuracyFloor(const std::vector<const json*>& groups) {
  double low = 1;
  for (const json* a : groups)
    low = std::min({low, (*a)["state_accuracy"]["lo"].get<double>(),
                    (*a)["history_accuracy"]["lo"].get<double>(),
                    (*a)["optimal_history_accuracy"]["value"].get<double>(),
                    (*a)["optimal_history_accuracy_true_model"]["value"].get<double>()});
  return std::max(0.0, std::floor(low * 20 - 0.5) / 20);
}

const char* const kAccuracy = R"gp(set xtics scale 0
set ylabel "share of tasks"
set key outside bottom center horizontal maxrows 2
plot "accuracy.dat" using ($1-0.2):3:4:5:xticlabels(2) with yerrorbars pt 7 ps 0.9 lw 1.5 \
    lc rgb "#2f8a4c" title "state accuracy", \
  "" using ($1+0.12):6:7:8 with yerrorbars pt 5 ps 0.9 lw 1.5 lc rgb "#23415f" \
    title "history accuracy", \
  "" using ($1-0.03):9:(0.3):(0) with vectors nohead lw 3 lc rgb "#c77d1a" \
    title "optimal, believed model")gp";
const char* const kTrueOptimum = R"gp(, \
  "" using ($1-0.03):10:(0.3):(0) with vectors nohead lw 3 dt 2 lc rgb "#c0392b" \
    title "optimal, injection (true) model")gp";

// The accuracy plot's data and its script; the optimum under the injection
// model is drawn only where it differs from the believed one somewhere.
std::pair<std::string, std::string> accuracyPlot(const json& s) {
  std::vector<const json*> groups{&s};
  std::string data = "# x label state lo hi history lo hi optimal optimal_true_model\n" +
                     accuracyRow(0, "all tasks", s);
  bool differ = false;
  for (const auto& [task, a] : s["by_task"].items()) {
    data += accuracyRow(static_cast<int>(groups.size()), task, a);
    groups.push_back(&a);
  }
  for (const json* a : groups)
    differ = differ || (*a)["optimal_history_accuracy"]["value"] !=
                           (*a)["optimal_history_accuracy_true_model"]["value"];
  const std::string script =
      "set xrange [-0.6:" + significant(static_cast<double>(groups.size()) - 0.4, 9) +
      "]\nset yrange [" + significant(accuracyFloor(groups), 9) + ":1.01]\n" + kAccuracy;
  return {data, script + (differ ? kTrueOptimum : "") + "\n"};
}

// The largest of `values`, with room above it for labels (1 when all are 0).
double ceiling(const std::vector<double>& values) {
  const double top = *std::max_element(values.begin(), values.end());
  return top > 0 ? top * 1.15 : 1;
}

// Injected events against expected, by kind: bars side by side, the
// expectation's ±1.96 sd, and z above each pair.
std::pair<std::string, std::string> injectedPlot(const json& injected) {
  std::string data = "# x kind observed expected sd z_label label_y\n";
  std::vector<double> tops;
  int x = 0;
  for (const auto& [kind, e] : injected.items()) {
    const double observed = e["observed"].get<double>(), expected = e["expected"].get<double>();
    const double top = std::max(observed, expected + 1.96 * e["sd"].get<double>());
    const std::string z = e["z"].is_null() ? "z -" : "z " + signedFixed(e["z"].get<double>(), 2);
    tops.push_back(top);
    std::string name = kind;
    std::replace(name.begin(), name.end(), '_', ' ');
    data += std::to_string(x++) + " " + label(name) + " " + significant(observed, 9) + " " +
            significant(expected, 9) + " " + significant(e["sd"].get<double>(), 9) + " " +
            label(z) + " " + significant(top, 9) + "\n";
  }
  const std::string script = "set xrange [-0.6:" + significant(x - 0.4, 9) +
                             "]\nset yrange [0:" + significant(ceiling(tops), 9) + "]\n" +
                             R"gp(set grid noxtics ytics
set xtics scale 0
set ylabel "events over the runs"
set boxwidth 0.36
set style fill solid 0.9 noborder
set key outside bottom center horizontal
plot "injected.dat" using ($1-0.19):3:xticlabels(2) with boxes lc rgb "#23415f" title "injected", \
  "" using ($1+0.19):4 with boxes lc rgb "#9fb3c8" title "expected (injection model)", \
  "" using ($1+0.19):($4-1.96*$5):(0):(3.92*$5) with vectors heads size screen 0.006,90 lw 1.5 \
    lc rgb "#4a5560" title "expected ± 1.96 sd", \
  "" using 1:7:6 with labels offset 0,0.8 font "sans,10" tc rgb "#4a5560"
)gp";
  return {data, script};
}

// The runs' seconds by stage, summed; "other" is the rest of their wall
// time (building the worlds among it).
std::pair<std::string, std::string> timePlot(const json& seconds) {
  const char* stages[] = {"physics", "planning", "render", "vision", "reasoning"};
  const double total = seconds["total"].get<double>();
  std::vector<std::pair<std::string, double>> bars;
  double staged = 0;
  for (const char* s : stages) {
    bars.emplace_back(s, seconds[s].get<double>());
    staged += bars.back().second;
  }
  bars.emplace_back("other", std::max(0.0, total - staged));
  std::string data = "# x stage seconds label\n";
  std::vector<double> tops;
  for (size_t i = 0; i < bars.size(); ++i) {
    const std::string text = significant(bars[i].second, 3) + " s, " +
                             fixed(total > 0 ? 100 * bars[i].second / total : 0.0, 0) + "%";
    data += std::to_string(i) + " " + label(bars[i].first) + " " + significant(bars[i].second, 9) +
            " " + label(text) + "\n";
    tops.push_back(bars[i].second);
  }
  const std::string script =
      "set yrange [0:" + significant(ceiling(tops), 9) + "]\n" + R"gp(set xrange [-0.6:5.6]
set grid noxtics ytics
set xtics scale 0
set ylabel "seconds, summed over the runs"
set boxwidth 0.6
set style fill solid 0.9 noborder
plot "time.dat" using 1:3:xticlabels(2) with boxes lc rgb "#23415f", \
  "" using 1:3:4 with labels offset 0,0.8 font "sans,10" tc rgb "#4a5560"
)gp";
  return {data, script};
}

}  // namespace

McPlots drawMcPlots(const json& summary) {
  GnuplotJob job;
  const bool tasks = summary["tasks"].get<int64_t>() > 0;
  const auto add = [&](const std::string& name, int width, int height,
                       const std::pair<std::string, std::string>& plot) {
    job.data.emplace_back(name + ".dat", plot.first);
    job.script += head(name, width, height) + plot.second;
    job.outputs.push_back(name + ".svg");
  };
  if (tasks) {
    add("calibration", 520, 480, calibrationPlot(summary["calibration"]));
    add("accuracy", 640, 480, accuracyPlot(summary));
  }
  add("injected", 640, 420, injectedPlot(summary["injected"]));
  add("time", 520, 420, timePlot(summary["timing"]["seconds"]));
  std::vector<std::string> svgs = runGnuplot(job);
  McPlots p;
  size_t i = 0;
  if (tasks) {
    p.calibration = svgs[i++];
    p.accuracy = svgs[i++];
  }
  p.injected = svgs[i++];
  p.time = svgs[i++];
  return p;
}

}  // namespace pegaso::report
