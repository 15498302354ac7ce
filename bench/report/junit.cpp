#include "bench/report/junit.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include "bench/mc/interval.h"
#include "bench/report/html.h"
#include "reasoning/text.h"

namespace pegaso::report {
namespace {

using Json = nlohmann::ordered_json;

// A testcase: its name, what its <system-out> says, and its failure's
// message when it failed.
struct Case {
  std::string name, out;
  std::optional<std::string> failure;
};

// "goal_rate 0.9812 [0.9612, 0.9900] (95% Wilson interval, n = 300)".
std::string figure(const std::string& name, const mc::Interval& i) {
  return name + " " + mc::toText(i) + " (95% Wilson interval, n = " + std::to_string(i.n) + ")";
}

// "--min-goal-rate" for "goal_rate".
std::string option(std::string name) {
  std::replace(name.begin(), name.end(), '_', '-');
  return "--min-" + name;
}

Case gateCase(const Json& s, const mc::Gate& g) {
  const mc::Interval i = mc::intervalFromJson(s.at(g.name));
  const bool passed = i.lo >= g.min;
  const std::string verdict = figure(g.name, i) + ": lower bound " + significant(i.lo, 6) +
                              (passed ? " >= " : " < ") + "threshold " + significant(g.min, 6) +
                              " (" + option(g.name) + ")";
  Case c{g.name, verdict + (passed ? ": passed" : ": failed"), {}};
  if (!passed) c.failure = verdict;
  return c;
}

Case figureCase(const Json& s, const std::string& name) {
  return {name, figure(name, mc::intervalFromJson(s.at(name))) + "; no gate asked for", {}};
}

std::string attribute(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + escapeXml(value) + "\"";
}

// tests, failures, errors (none: an MC that could not finish writes no
// report) and time, the attributes <testsuites> and <testsuite> share.
std::string counts(const std::vector<Case>& cases, const std::string& time) {
  const auto failed = std::count_if(cases.begin(), cases.end(),
                                    [](const Case& c) { return c.failure.has_value(); });
  return attribute("tests", std::to_string(cases.size())) +
         attribute("failures", std::to_string(failed)) + attribute("errors", "0") +
         attribute("time", time);
}

void properties(std::ostream& o, const Json& params) {
  o << "    <properties>\n";
  for (const char* key : {"scenario", "file", "hash", "world", "seed", "runs", "shard"})
    o << "      <property" << attribute("name", key) << attribute("value", text(params.at(key)))
      << "/>\n";
  o << "    </properties>\n";
}

void testcase(std::ostream& o, const Case& c, const std::string& classname) {
  o << "    <testcase" << attribute("name", c.name) << attribute("classname", classname) << ">\n";
  if (c.failure)
    o << "      <failure" << attribute("message", *c.failure) << attribute("type", "gate") << ">"
      << escapeXml("gate failed: " + *c.failure) << "</failure>\n";
  o << "      <system-out>" << escapeXml(c.out) << "</system-out>\n"
    << "    </testcase>\n";
}

}  // namespace

std::string mcJunitXml(const Json& summary, const std::vector<mc::Gate>& gates) {
  std::vector<Case> cases;
  for (const mc::Gate& g : gates) cases.push_back(gateCase(summary, g));
  if (gates.empty())
    for (const char* name : {"goal_rate", "state_accuracy", "history_accuracy"})
      cases.push_back(figureCase(summary, name));
  const Json& p = summary.at("mc");
  const std::string scenario = text(p.at("scenario")), world = text(p.at("world"));
  const std::string time = fixed(summary.at("timing").at("wall_seconds").get<double>(), 3);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites" << attribute("name", "pegaso mc") << counts(cases, time) << ">\n"
    << "  <testsuite"
    << attribute("name", "pegaso mc " + scenario + " (" + world + " world, seed " +
                             text(p.at("seed")) + ", shard " + text(p.at("shard")) + ")")
    << counts(cases, time) << attribute("skipped", "0") << ">\n";
  properties(o, p);
  for (const Case& c : cases) testcase(o, c, "pegaso.mc." + scenario + "." + world);
  o << "  </testsuite>\n</testsuites>\n";
  return o.str();
}

}  // namespace pegaso::report
