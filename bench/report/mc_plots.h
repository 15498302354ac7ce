// The plots of a Monte Carlo's report.html (bench/report/mc_html.h), drawn
// by gnuplot (bench/report/gnuplot.h) from the content of summary.json alone
// (docs/scenario-format.md, "Outputs of mc and merge"), so that the page and
// the file agree. Each plot is an inline <svg> element.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace pegaso::report {

struct McPlots {
  // The EP bins' observed frequency against their mean EP, with their 95%
  // intervals and the diagonal; none when no task was executed.
  std::optional<std::string> calibration;
  // State and history accuracy (95% intervals) over all tasks and by task,
  // against the Bayes-optimal history accuracy under the believed and the
  // injection model; none when no task was executed.
  std::optional<std::string> accuracy;
  // Injected events by kind against the injection model's expectation, with
  // ±1.96 sd, and each kind's z.
  std::string injected;
  // The runs' seconds by stage, and the rest of their wall time.
  std::string time;
};

// Throws PlotError (bench/report/gnuplot.h) when gnuplot cannot draw them.
McPlots drawMcPlots(const nlohmann::ordered_json& summary);

}  // namespace pegaso::report
