#include "bench/report/run_html_parts.h"

#include <algorithm>
#include <map>
#include <vector>

#include "reasoning/text.h"

namespace pegaso::report {

using nlohmann::json;

std::string joined(const json& strings, const std::string& separator) {
  std::string out;
  for (const json& s : strings) out += (out.empty() ? "" : separator) + s.get<std::string>();
  return out;
}

std::string steps(const json& list) {
  std::string out;
  for (const json& s : list) out += "<span class=\"step\">" + esc(s) + "</span>";
  return out;
}

namespace {

void instanceRows(std::ostream& o, const json& list, const char* role) {
  for (const json& i : list)
    o << "<tr class=\"" << role << "\"><td>" << role << "</td><td>" << esc(i["task"])
      << "</td><td><code>" << esc(joined(i["trace"], "; ")) << "</code></td><td>"
      << fixed(i["ep"].get<double>(), 4) << "</td><td>" << fixed(i["progress"].get<double>(), 4)
      << "</td></tr>\n";
}

// Steps grouped by control step: each "<v,a>" with the exogenous steps after it.
std::vector<std::vector<std::string>> byAction(const json& steps) {
  std::vector<std::vector<std::string>> groups;
  for (const json& s : steps) {
    const std::string text = s.get<std::string>();
    if (groups.empty() || text.rfind('<', 0) == 0) groups.emplace_back();
    groups.back().push_back(text);
  }
  return groups;
}

void stepCell(std::ostream& o, const std::vector<std::vector<std::string>>& groups, size_t i,
              const char* cls) {
  o << "<td class=\"" << cls << "\">";
  if (i < groups.size())
    for (const std::string& s : groups[i])
      o << "<span class=\"step\">" << escapeHtml(s) << "</span>";
  o << "</td>";
}

// Names ordered as people count: p2 before p10.
bool naturalLess(const std::string& a, const std::string& b) {
  auto split = [](const std::string& s) {
    size_t i = s.find_last_not_of("0123456789") + 1;
    return std::make_pair(s.substr(0, i), s.size() - i);
  };
  auto [pa, da] = split(a);
  auto [pb, db] = split(b);
  if (pa != pb || da != db) return pa != pb ? pa < pb : da < db;
  return a < b;
}

// Each payload of a state (its JSON form) with where it is: "on l3", "on p1",
// "on ground" or "held".
std::map<std::string, std::string> wherePayloads(const json& state) {
  std::map<std::string, std::string> where;
  for (const auto& [landmark, stack] : state["towers"].items())
    for (size_t i = 0; i < stack.size(); ++i)
      where[stack[i].get<std::string>()] =
          "on " + (i == 0 ? landmark : stack[i - 1].get<std::string>());
  for (const json& p : state["ground"]) where[p.get<std::string>()] = "on ground";
  if (state["holding"].is_string()) where[state["holding"].get<std::string>()] = "held";
  return where;
}

void stateRow(std::ostream& o, const std::string& name, const std::string& believed,
              const std::string& truth) {
  o << "<tr class=\"" << (believed == truth ? "same" : "diff") << "\"><th>" << escapeHtml(name)
    << "</th><td>" << escapeHtml(believed) << "</td><td>" << escapeHtml(truth) << "</td></tr>\n";
}

}  // namespace

void instanceTable(std::ostream& o, const json& chosen, const json& beaten, const json& refused) {
  o << "<table class=\"instances\">\n<tr><th></th><th>task</th><th>trace</th><th>EP</th>"
    << "<th>progress</th></tr>\n";
  instanceRows(o, chosen, "chosen");
  instanceRows(o, beaten, "beaten");
  instanceRows(o, refused, "refused");
  o << "</table>\n";
}

void instances(std::ostream& o, const json& task) {
  const json chosen = json::array({{{"task", task["task"]},
                                    {"trace", task["trace"]},
                                    {"ep", task["ep"]},
                                    {"progress", task["progress"]}}});
  o << "<details class=\"ranking\"" << (task["beaten"].size() <= 6 ? " open" : "")
    << "><summary>the ranking: " << task["beaten"].size() << " beaten, " << task["refused"].size()
    << " refused as unsafe</summary>\n";
  instanceTable(o, chosen, task["beaten"], task["refused"]);
  o << "</details>\n";
}

void frames(std::ostream& o, const json& frames) {
  if (frames.is_null()) return;
  o << "<div class=\"frames\">\n";
  for (const auto& [camera, f] : frames.items()) {
    const std::string cam = escapeHtml(camera);
    o << "<figure><div class=\"pair\"><a href=\"" << esc(f["raw"]) << "\"><img src=\""
      << esc(f["raw"]) << "\" alt=\"" << cam << ", rendered\"></a><a href=\"" << esc(f["annotated"])
      << "\"><img src=\"" << esc(f["annotated"]) << "\" alt=\"" << cam
      << ", as vision saw it\"></a></div><figcaption>" << cam
      << ": rendered | as vision saw it</figcaption></figure>\n";
  }
  o << "</div>\n";
}

void clips(std::ostream& o, const json& clips) {
  if (clips.is_null()) return;
  o << "<div class=\"clips\">\n";
  for (const auto& [camera, c] : clips["cameras"].items()) {
    const double duration = c["duration"].get<double>();
    o << "<figure class=\"clip\"><video controls preload=\"metadata\" muted src=\""
      << esc(c["path"]) << "\" width=\"" << c["width"].get<int>() << "\" height=\""
      << c["height"].get<int>() << "\" data-duration=\"" << significant(duration, 6)
      << "\"></video>\n<div class=\"marks\">";
    for (const json& m : clips["marks"]) {
      const double at = m["time"].get<double>();
      const std::string step = escapeHtml(m["step"].get<std::string>());
      o << "<span class=\"mark\" style=\"left: " << fixed(100 * at / duration, 2) << "%\" title=\""
        << fixed(at, 2) << " s: " << step << "\" data-time=\"" << significant(at, 6)
        << "\"></span>";
    }
    o << "</div><figcaption>" << escapeHtml(camera) << ": " << fixed(duration, 2) << " s, "
      << c["frames"].get<int>() << " frames</figcaption></figure>\n";
  }
  o << "</div>\n<ol class=\"clip-steps\">\n";
  for (const json& m : clips["marks"])
    o << "<li><span class=\"at\">" << fixed(m["time"].get<double>(), 2)
      << " s</span> <span class=\"step\">" << esc(m["step"]) << "</span></li>\n";
  o << "</ol>\n";
}

void histories(std::ostream& o, const json& left, const json& right, const std::string& left_title,
               const std::string& right_title) {
  const auto l = byAction(left);
  const auto r = right.is_null() ? std::vector<std::vector<std::string>>{} : byAction(right);
  o << "<table class=\"histories\">\n<tr><th>#</th><th>" << escapeHtml(left_title) << "</th><th>"
    << escapeHtml(right_title) << "</th></tr>\n";
  if (right.is_null())
    o << "<tr class=\"diff\"><td></td><td></td><td class=\"note\">unexplained: no history of "
      << "the trace agrees with the observation</td></tr>\n";
  for (size_t i = 0; i < std::max(l.size(), r.size()); ++i) {
    const bool same = i < l.size() && i < r.size() && l[i] == r[i];
    o << "<tr class=\"" << (same ? "same" : "diff") << "\"><td>" << i + 1 << "</td>";
    stepCell(o, l, i, "true-history");
    stepCell(o, r, i, "diagnosed-history");
    o << "</tr>\n";
  }
  o << "</table>\n";
}

void states(std::ostream& o, const json& believed, const json& truth) {
  auto b = wherePayloads(believed), t = wherePayloads(truth);
  std::vector<std::string> names;
  for (const auto& [name, where] : t) names.push_back(name);
  for (const auto& [name, where] : b)
    if (!t.count(name)) names.push_back(name);
  std::sort(names.begin(), names.end(), naturalLess);
  o << "<table class=\"states\">\n<tr><th></th><th>believed</th><th>true</th></tr>\n";
  for (const std::string& n : names) stateRow(o, n, b[n], t[n]);
  auto holding = [](const json& s) {
    return s["holding"].is_string() ? s["holding"].get<std::string>() : std::string("nothing");
  };
  stateRow(o, "holding", holding(believed), holding(truth));
  stateRow(o, "end effector at", believed["ee"].get<std::string>(), truth["ee"].get<std::string>());
  o << "</table>\n";
}

void mismatches(std::ostream& o, const json& list) {
  if (list.empty()) return;
  o << "<ul class=\"mismatches\">\n";
  for (const json& m : list)
    o << "<li>realisation mismatch after <code>" << esc(m["action"])
      << "</code>: " << esc(m["message"]) << "</li>\n";
  o << "</ul>\n";
}

}  // namespace pegaso::report
