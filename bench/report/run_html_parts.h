// The pieces report.html is made of (bench/report/run_html.h): the instance,
// frame, history and state tables, and the page's own style sheet, beside
// what the pages share (bench/report/html.h). Each takes the report's JSON and
// writes escaped HTML.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "bench/report/html.h"

namespace pegaso::report {

// The strings of a JSON array joined by `separator` (not escaped).
std::string joined(const nlohmann::json& strings, const std::string& separator);
// Each step of a history (a JSON array of strings) as a span of class "step".
std::string steps(const nlohmann::json& list);

// The chosen instance of a task (as its JSON has it), the instances it beat
// and those refused as unsafe, with their EP and expected progress.
void instances(std::ostream& o, const nlohmann::json& task);
void instanceTable(std::ostream& o, const nlohmann::json& chosen, const nlohmann::json& beaten,
                   const nlohmann::json& refused);
// Each camera's raw and annotated frame side by side; nothing when null.
void frames(std::ostream& o, const nlohmann::json& frames);
// A task's clips (report.json's "clips"), one video a camera with play
// controls and the true history's steps marked on a bar under its timeline.
void clips(std::ostream& o, const nlohmann::json& clips);
// Two histories side by side, one row per control step with the exogenous
// steps after it; rows that differ are marked. `right` null: unexplained.
void histories(std::ostream& o, const nlohmann::json& left, const nlohmann::json& right,
               const std::string& left_title, const std::string& right_title);
// Where each payload is, what is held and where the end effector is, in
// the believed and the true state; rows that differ are marked.
void states(std::ostream& o, const nlohmann::json& believed, const nlohmann::json& truth);
void mismatches(std::ostream& o, const nlohmann::json& list);

// The run page's style, after kBaseStyle.
extern const char* const kRunStyle;

}  // namespace pegaso::report
