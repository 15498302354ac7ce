// report.html of `pegaso mc` and `pegaso merge`: the page a person reads,
// made from the content of summary.json alone and the gates asked for, so
// the two always agree, with gnuplot's plots inline (bench/report/mc_plots.h). One
// HTML file with its style sheet, no script, nothing fetched, every text
// escaped. docs/scenario-format.md describes what the page shows.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/mc/summary.h"
#include "bench/report/mc_plots.h"

namespace pegaso::report {

std::string mcReportHtml(const nlohmann::ordered_json& summary, const std::vector<mc::Gate>& gates,
                         const McPlots& plots);

}  // namespace pegaso::report
