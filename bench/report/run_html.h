// report.html of `pegaso run`: the page a person reads, made from the
// content of report.json (bench/report/run_json.h) alone, so the two always
// agree. Self-contained HTML and CSS (no script, nothing fetched), the
// frames by their paths relative to the output folder, every text escaped.
// docs/scenario-format.md describes what the page shows.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "bench/report/html.h"

namespace pegaso::report {

std::string reportHtml(const nlohmann::json& report);

using report::escapeHtml;

}  // namespace pegaso::report
