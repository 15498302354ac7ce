// `pegaso calibrate SCENARIO --samples N [--noise RGB,DEPTH] [--seed S]
// --out FILE [--json]`: N random arrangements of the scenario's payloads
// (towers, fallen payloads, one held, the end effector lost among them),
// each rendered from the scenario's cameras with the noise, perceived, and
// every known percept scored against the true state; the rates per kind and
// confidence bin go to FILE, a sensor model file (docs/scenario-format.md).
#include <array>
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "bench/cli/command.h"
#include "bench/io/output.h"
#include "bench/physics/calibrate_scene.h"
#include "bench/scenario/field.h"
#include "bench/scenario/sensor_yaml.h"
#include "bench/scenario/yaml.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso::cli {
namespace {

constexpr int64_t kMaxSamples = 1000000;

struct CalibrateOptions {
  std::string scenario, samples, out;
  std::optional<std::string> noise, seed;
  bool json = false;
};

// --noise RGB,DEPTH: two finite numbers >= 0.
vision::NoiseSpec noiseOption(const std::string& text) {
  const size_t comma = text.find(',');
  auto number = [&](const std::string& part, double& v) {
    auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    return !part.empty() && ec == std::errc{} && end == part.data() + part.size() &&
           std::isfinite(v) && v >= 0;
  };
  vision::NoiseSpec n;
  if (comma == std::string::npos || !number(text.substr(0, comma), n.rgb_sigma) ||
      !number(text.substr(comma + 1), n.depth_sigma))
    throw InputError(
        "--noise: expected RGB,DEPTH, two numbers >= 0 (rgb_sigma, depth_sigma m), got " +
        pegaso::quoted(text));
  return n;
}

std::string fileComment(const ScenarioFile& s, int64_t samples, uint64_t seed) {
  std::ostringstream o;
  o << "pegaso sensor model (docs/scenario-format.md, \"Sensor model files\")\n"
    << "calibrated by pegaso calibrate on " << s.name << ": " << samples
    << " random arrangements, seed " << seed << ", rgb_sigma " << shortest(s.vision.noise.rgb_sigma)
    << ", depth_sigma " << shortest(s.vision.noise.depth_sigma) << " m\n"
    << "bins: the upper edges of the confidence bins; per kind one entry per bin:\n"
    << "count_true (count_false) known percepts whose atom held (did not), and\n"
    << "says_true_if_true (_if_false) = (k + 2 q) / (n + 2) of the n of them, k said 1, "
       "q the kind's (K + 1) / (N + 2) over all bins";
  return o.str();
}

nlohmann::json toJson(const physics::SceneCalibration& c, const std::string& out, int64_t samples) {
  nlohmann::json kinds = nlohmann::json::object();
  for (const auto& k : kSensorKinds) {
    nlohmann::json bins = nlohmann::json::array();
    const auto& rates = c.model.rates[static_cast<int>(k.kind)];
    for (size_t b = 0; b < rates.size(); ++b)
      bins.push_back({{"to", c.model.bin_edges[b]},
                      {"count_true", rates[b].count_true},
                      {"says_true_if_true", rates[b].says_true_if_true},
                      {"count_false", rates[b].count_false},
                      {"says_true_if_false", rates[b].says_true_if_false}});
    kinds[k.name] = {{"bins", bins}, {"unknown", c.unknown[static_cast<int>(k.kind)]}};
  }
  return {{"out", out}, {"samples", samples}, {"redrawn", c.redrawn}, {"rates", kinds}};
}

std::string toText(const physics::SceneCalibration& c, const std::string& out, int64_t samples) {
  std::ostringstream o;
  o << samples << " arrangements (" << c.redrawn << " redrawn) -> " << out << "\n"
    << "kind       bin            true  P(1|true)    false  P(1|false)\n";
  for (const auto& k : kSensorKinds) {
    const auto& rates = c.model.rates[static_cast<int>(k.kind)];
    for (size_t b = 0; b < rates.size(); ++b) {
      o << leftAligned(k.name, 10) << " (" << fixed(b == 0 ? 0.0 : c.model.bin_edges[b - 1], 2)
        << ", " << fixed(c.model.bin_edges[b], 2) << "] "
        << rightAligned(std::to_string(rates[b].count_true), 7) << "  "
        << rightAligned(fixed(rates[b].says_true_if_true, 4), 9) << "  "
        << rightAligned(std::to_string(rates[b].count_false), 7) << "  "
        << rightAligned(fixed(rates[b].says_true_if_false, 4), 10) << "\n";
    }
  }
  o << "unknown percepts:";
  for (const auto& k : kSensorKinds)
    o << " " << k.name << " " << c.unknown[static_cast<int>(k.kind)];
  o << "\n";
  return o.str();
}

int runCalibrate(const CalibrateOptions& o) {
  ScenarioFile s = loadScenario(o.scenario);
  const int64_t samples = countOption(o.samples, "--samples", kMaxSamples);
  const uint64_t seed = seedOr(o.seed, s.seed);
  if (o.noise) s.vision.noise = noiseOption(*o.noise);
  checkOneLine(o.out, "--out");
  const std::filesystem::path out(o.out);
  io::checkOutputFile(out, "--out");
  const physics::SceneCalibration c = physics::calibrateScene(s, samples, seed);
  // Everything is computed before the file is written, atomically.
  io::writeFileAtomic(out, dumpSensorModelYaml(c.model, fileComment(s, samples, seed)));
  std::cout << (o.json ? toJson(c, o.out, samples).dump() + "\n" : toText(c, o.out, samples))
            << std::flush;
  return kOk;
}

}  // namespace

void addCalibrate(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Perceive random arrangements of the scenario and write the percepts' rates as a sensor "
      "model file");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--samples", opts->samples, "number of arrangements")->required();
  cmd->add_option(
      "--noise", opts->noise,
      "RGB,DEPTH: rgb_sigma and depth_sigma (m) (default: the scenario's vision.noise)");
  cmd->add_option("--seed", opts->seed,
                  "seed of the arrangements and the noise (default: the scenario's)");
  cmd->add_option("--out", opts->out, "the sensor model file to write (YAML)")->required();
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->callback([selected, opts] { *selected = [opts] { return runCalibrate(*opts); }; });
}

}  // namespace pegaso::cli
