// report.html of `pegaso sweep` (docs/design.md, "Sweeps"), made from the
// content of sweep.json alone: the table of sweep.md and gnuplot's plots
// (bench/report/gnuplot.h) of state accuracy with its 95% interval against the
// noise for the three modes, one plot for depth and one for rgb. One HTML
// file, no script, nothing fetched, every text escaped.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pegaso::report {

// Throws PlotError (bench/report/gnuplot.h) when gnuplot cannot draw the plots.
std::string sweepReportHtml(const nlohmann::ordered_json& sweep);

}  // namespace pegaso::report
