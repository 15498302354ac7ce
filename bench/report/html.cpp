#include "bench/report/html.h"

namespace pegaso::report {

using nlohmann::json;

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    const char* ref = c == '&'    ? "&amp;"
                      : c == '<'  ? "&lt;"
                      : c == '>'  ? "&gt;"
                      : c == '"'  ? "&quot;"
                      : c == '\'' ? "&#39;"
                                  : nullptr;
    if (ref)
      out += ref;
    else
      out += c;
  }
  return out;
}

namespace {

template <class Json>
std::string textOf(const Json& j) {
  return j.is_string() ? j.template get<std::string>() : j.dump();
}

}  // namespace

std::string text(const json& j) { return textOf(j); }
std::string text(const nlohmann::ordered_json& j) { return textOf(j); }

std::string esc(const json& j) { return escapeHtml(text(j)); }
std::string esc(const nlohmann::ordered_json& j) { return escapeHtml(text(j)); }

std::string badge(bool ok, const std::string& yes, const std::string& no) {
  return ok ? "<span class=\"badge ok\">" + yes + "</span>"
            : "<span class=\"badge bad\">" + no + "</span>";
}

std::string row(const std::string& name, const std::string& value) {
  return "<tr><th>" + escapeHtml(name) + "</th><td>" + value + "</td></tr>\n";
}

std::string pageStart(const std::string& title, const char* style) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         escapeHtml(title) + "</title>\n<style>\n" + kBaseStyle + style +
         "</style>\n</head>\n<body>\n";
}

const char* const kPageEnd = "</body>\n</html>\n";

const char* const kBaseStyle = R"css(
body { font: 15px/1.45 system-ui, sans-serif; color: #1d232b; background: #f4f6f8; margin: 0; }
header { background: #23415f; color: #fff; padding: 18px 32px 22px; }
header h1 { margin: 0 0 10px; font-size: 24px; }
header .muted { color: #b9c8d8; }
nav, main { max-width: 1240px; margin: 0 auto; padding: 0 32px; }
nav h2 { margin-top: 24px; }
code { font: 13px/1.3 ui-monospace, monospace; }
table { border-collapse: collapse; margin: 8px 0 14px; background: #fff; }
th, td { border: 1px solid #d3d9e0; padding: 4px 10px; text-align: left; vertical-align: top; }
th { background: #eaeef2; font-weight: 600; }
table.summary { background: transparent; }
table.summary th, table.summary td { border-color: #3d5c7c; background: transparent; }
table.summary th { color: #b9c8d8; width: 170px; }
.muted { color: #6b7785; font-weight: normal; font-size: 14px; }
.badge { display: inline-block; padding: 0 8px; border-radius: 9px; font-size: 13px;
         font-weight: 600; color: #fff; }
.badge.ok { background: #2f8a4c; }
.badge.bad { background: #c0392b; }
section { background: #fff; border: 1px solid #d3d9e0; border-radius: 6px; margin: 22px 0;
          padding: 4px 22px 12px; }
section h2 { font-size: 19px; }
figure { margin: 0; }
figcaption { color: #6b7785; font-size: 13px; }
)css";

}  // namespace pegaso::report
