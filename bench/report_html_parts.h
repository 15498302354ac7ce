// The pieces report.html is made of (bench/report_html.h): formatting,
// the instance, frame, history and state tables, and the style sheet.
// Each takes the report's JSON and writes escaped HTML.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace pegaso::report::html {

// The text of a JSON value (a string as it is, anything else as JSON), escaped.
std::string esc(const nlohmann::json& j);
std::string fixed(double v, int decimals);
std::string number(double v);  // six significant digits
// The strings of a JSON array joined by `separator` (not escaped).
std::string joined(const nlohmann::json& strings, const std::string& separator);
// A coloured label: `yes` (HTML) when ok, else `no`.
std::string badge(bool ok, const std::string& yes, const std::string& no);
// Each step of a history (a JSON array of strings) as a span of class "step".
std::string steps(const nlohmann::json& list);
// A row of a two-column table; `value` is HTML.
std::string row(const std::string& name, const std::string& value);

// The chosen instance of a task (as its JSON has it), the instances it beat
// and those refused as unsafe, with their EP and expected progress.
void instances(std::ostream& o, const nlohmann::json& task);
void instanceTable(std::ostream& o, const nlohmann::json& chosen, const nlohmann::json& beaten,
                   const nlohmann::json& refused);
// Each camera's raw and annotated frame side by side; nothing when null.
void frames(std::ostream& o, const nlohmann::json& frames);
// Two histories side by side, one row per control step with the exogenous
// steps after it; rows that differ are marked. `right` null: unexplained.
void histories(std::ostream& o, const nlohmann::json& left, const nlohmann::json& right,
               const std::string& left_title, const std::string& right_title);
// Where each payload is, what is held and where the end effector is, in
// the believed and the true state; rows that differ are marked.
void states(std::ostream& o, const nlohmann::json& believed, const nlohmann::json& truth);
void mismatches(std::ostream& o, const nlohmann::json& list);

extern const char* const kStyle;

}  // namespace pegaso::report::html
