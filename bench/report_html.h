// report.html of `pegaso run`: the page a person reads, made from the
// content of report.json (bench/report_json.h) alone, so the two always
// agree. Self-contained HTML and CSS (no script, nothing fetched), the
// frames by their paths relative to the output folder, every text escaped.
// docs/scenario-format.md describes what the page shows.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pegaso::report {

std::string reportHtml(const nlohmann::json& report);

// `text` with &, <, >, " and ' as character references: safe in element
// content and in quoted attribute values.
std::string escapeHtml(const std::string& text);

}  // namespace pegaso::report
