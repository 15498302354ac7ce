#include "bench/report/sweep.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "bench/mc/interval.h"
#include "bench/scenario/field.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso::report {
namespace {

using Json = nlohmann::ordered_json;

// One number of a list, or none when it is not a finite number in [0, max].
std::optional<double> sigma(const std::string& part, double max) {
  double v = 0;
  auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
  if (part.empty() || ec != std::errc{} || end != part.data() + part.size() || !std::isfinite(v) ||
      v < 0 || v > max)
    return std::nullopt;
  return v;
}

std::string cell(const Json& interval) { return mc::toText(mc::intervalFromJson(interval)); }

}  // namespace

std::string Condition::name() const { return "rgb" + shortest(rgb) + "_depth" + shortest(depth); }

std::vector<double> parseSigmas(const std::string& text, const std::string& option, double max) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string part;
  const std::string expected =
      ": expected numbers in [0, " + shortest(max) + "] separated by commas, got ";
  while (std::getline(in, part, ',')) {
    const std::optional<double> v = sigma(part, max);
    if (!v) throw InputError(option + expected + pegaso::quoted(text));
    if (std::find(out.begin(), out.end(), *v) != out.end())
      throw InputError(option + ": " + pegaso::quoted(part) + " given twice");
    out.push_back(*v);
  }
  if (out.empty() || text.back() == ',') throw InputError(option + expected + pegaso::quoted(text));
  return out;
}

std::vector<Condition> parsePairs(const std::string& text, const std::string& option, double max) {
  std::vector<Condition> out;
  if (text.empty()) return out;
  std::istringstream in(text);
  std::string part;
  const std::string expected = ": expected rgb:depth pairs of numbers in [0, " + shortest(max) +
                               "] separated by commas, got ";
  while (std::getline(in, part, ',')) {
    const size_t colon = part.find(':');
    const std::optional<double> rgb =
        colon == std::string::npos ? std::nullopt : sigma(part.substr(0, colon), max);
    const std::optional<double> depth =
        colon == std::string::npos ? std::nullopt : sigma(part.substr(colon + 1), max);
    if (!rgb || !depth) throw InputError(option + expected + pegaso::quoted(text));
    const Condition c{*rgb, *depth};
    if (std::any_of(out.begin(), out.end(),
                    [&](const Condition& o) { return o.rgb == c.rgb && o.depth == c.depth; }))
      throw InputError(option + ": " + pegaso::quoted(part) + " given twice");
    out.push_back(c);
  }
  if (text.back() == ',') throw InputError(option + expected + pegaso::quoted(text));
  return out;
}

std::vector<Condition> conditions(const std::vector<double>& depth, const std::vector<double>& rgb,
                                  const std::vector<Condition>& both) {
  std::vector<Condition> out;
  for (double d : depth) out.push_back({0, d});
  for (double r : rgb)
    if (r > 0) out.push_back({r, 0});
  for (const Condition& c : both)
    if (c.rgb > 0 && c.depth > 0) out.push_back(c);
  return out;
}

ScenarioFile conditioned(const ScenarioFile& s, const Condition& c, const std::string& mode,
                         const SensorModel& calibrated, const Looks& looks) {
  ScenarioFile out = s;
  out.vision.noise.rgb_sigma = c.rgb;
  out.vision.noise.depth_sigma = c.depth;
  const bool zero_one = mode == "zero_one", second = mode == "second_look";
  out.vision.sensor_model = zero_one ? SensorModel::exact() : calibrated;
  out.vision.sensor_model_file = zero_one ? "" : "sensors/" + c.name() + ".yaml";
  out.controller.look_again_below = second ? looks.look_again_below : 0;
  out.controller.max_looks = second ? looks.max_looks : 1;
  return out;
}

Json modeRow(const Json& summary) {
  Json j;
  j["runs"] = summary["runs"];
  j["tasks"] = summary["tasks"];
  for (const char* key : {"state_accuracy", "history_accuracy", "optimal_history_accuracy",
                          "goal_rate", "unexplained", "longest_wrong_streak"})
    j[key] = summary[key];
  return j;
}

std::string sensorFileComment(const ScenarioFile& s, int64_t samples, uint64_t seed) {
  return "pegaso sensor model (docs/scenario-format.md, \"Sensor model files\")\ncalibrated by "
         "pegaso sweep on " +
         s.name + ": " + std::to_string(samples) + " random arrangements, seed " +
         std::to_string(seed) + ", rgb_sigma " + shortest(s.vision.noise.rgb_sigma) +
         ", depth_sigma " + shortest(s.vision.noise.depth_sigma) + " m";
}

std::string markdownTable(const Json& sweep) {
  std::ostringstream o;
  o << "| rgb sigma | depth sigma (m) | mode | runs | tasks | state accuracy | history accuracy "
       "| optimal history accuracy | goal rate | unexplained | longest wrong streak |\n"
    << "|---:|---:|---|---:|---:|---|---|---|---|---:|---:|\n";
  for (const Json& c : sweep["conditions"])
    for (const auto& [mode, m] : c["modes"].items())
      o << "| " << shortest(c["rgb_sigma"].get<double>()) << " | "
        << shortest(c["depth_sigma"].get<double>()) << " | " << mode << " | " << m["runs"] << " | "
        << m["tasks"] << " | " << cell(m["state_accuracy"]) << " | " << cell(m["history_accuracy"])
        << " | " << cell(m["optimal_history_accuracy"]) << " | " << cell(m["goal_rate"]) << " | "
        << m["unexplained"]["tasks"] << " | " << m["longest_wrong_streak"]["tasks"] << " |\n";
  return o.str();
}

}  // namespace pegaso::report
