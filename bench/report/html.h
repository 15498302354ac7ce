// What the pages of pegaso share (report.html of `pegaso run`,
// bench/report/run_html.h, and that of `pegaso mc` and `merge`): escaping,
// badges, table rows, the page's head and the style sheet they start from.
// esc() escapes the text of a JSON value.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pegaso::report {

// `text` with &, <, >, " and ' as character references: safe in element
// content and in quoted attribute values.
std::string escapeHtml(const std::string& text);
// The text of a JSON value: a string as it is, anything else as JSON.
std::string text(const nlohmann::json& j);
std::string text(const nlohmann::ordered_json& j);
// text(j), escaped.
std::string esc(const nlohmann::json& j);
std::string esc(const nlohmann::ordered_json& j);
inline std::string esc(const std::string& text) { return escapeHtml(text); }
// A coloured label: `yes` (HTML) when ok, else `no`.
std::string badge(bool ok, const std::string& yes, const std::string& no);
// A row of a two-column table; `name` is text, `value` HTML.
std::string row(const std::string& name, const std::string& value);

// "<!DOCTYPE html>" to "<body>": the title (text, escaped) and the style
// sheet, kBaseStyle followed by `style`.
std::string pageStart(const std::string& title, const char* style);
// "</body></html>".
extern const char* const kPageEnd;

// Plain and printable: the header, tables, badges (green agreement, red
// differences), sections, figures.
extern const char* const kBaseStyle;

}  // namespace pegaso::report
