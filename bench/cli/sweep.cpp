// `pegaso sweep SCENARIO --runs N [--samples M] [--depth LIST] [--rgb LIST]
// [--both PAIRS] [--jobs J] [--seed S] [--world physics|model] [--look-again-below P]
// [--max-looks K] [--runs-format zst|jsonl] --out DIR [--json]`: what the sensor model and the
// second look buy under noise (docs/design.md, "Sweeps"). Per condition a sensor model calibrated
// at its noise (DIR/sensors/<condition>.yaml), then three MCs of N runs (DIR/<condition>/<mode>/:
// mc.json, runs.jsonl.zst or runs.jsonl, summary.json); DIR/sweep.json, sweep.md and report.html
// compare them.
#include "bench/report/sweep.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bench/cli/command.h"
#include "bench/cli/finish_mc.h"
#include "bench/io/output.h"
#include "bench/mc/params.h"
#include "bench/mc/runner.h"
#include "bench/mc/store.h"
#include "bench/mc/trial.h"
#include "bench/physics/calibrate_scene.h"
#include "bench/physics/world_factory.h"
#include "bench/report/sweep_html.h"
#include "bench/scenario/sensor_yaml.h"
#include "bench/scenario/yaml.h"
#include "reasoning/clock.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int64_t kMaxRuns = 1000000000;
constexpr int64_t kMaxSamples = 1000000;
constexpr int64_t kMaxJobs = 256;
constexpr double kMaxSigma = 1;

struct SweepOptions {
  std::string scenario, runs, out, samples = "300", world = "physics", runs_format = "zst";
  std::string depth = "0,0.002,0.005,0.01", rgb = "0,0.05,0.1", both = "0.05:0.005,0.1:0.01";
  std::optional<std::string> jobs, seed;
  double look_again_below = 0.9;
  int max_looks = 3;
  bool json = false;
};

// Everything a sweep needs, checked before anything is computed.
struct Plan {
  ScenarioFile s;
  std::vector<report::Condition> conditions;
  int64_t runs = 0, samples = 0, jobs = 1;
  uint64_t seed = 0;
  report::Looks looks;
  std::string world;
  mc::RunsFormat runs_format = mc::RunsFormat::kZst;
  fs::path out;
};

Plan plan(const SweepOptions& o) {
  Plan p;
  p.s = loadScenario(o.scenario);
  p.runs = countOption(o.runs, "--runs", kMaxRuns);
  p.samples = countOption(o.samples, "--samples", kMaxSamples);
  p.jobs = o.jobs ? countOption(*o.jobs, "--jobs", kMaxJobs)
                  : std::max(1u, std::thread::hardware_concurrency());
  p.seed = seedOr(o.seed, p.s.seed);
  p.conditions = report::conditions(report::parseSigmas(o.depth, "--depth", kMaxSigma),
                                    report::parseSigmas(o.rgb, "--rgb", kMaxSigma),
                                    report::parsePairs(o.both, "--both", kMaxSigma));
  p.looks = {o.look_again_below, o.max_looks};
  if (o.look_again_below > 0 && o.max_looks < 2)
    throw InputError("--max-looks: " + std::to_string(o.max_looks) +
                     " never looks again; --look-again-below above 0 needs 2 or more");
  p.world = o.world;
  p.runs_format = mc::parseRunsFormat(o.runs_format);
  checkOneLine(o.out, "--out");
  p.out = o.out;
  io::checkOutputFolder(p.out, "--out");
  if (fs::exists(p.out) && !fs::is_empty(p.out))
    throw InputError("--out: " + pegaso::quoted(o.out) +
                     " is not empty (a sweep never overwrites)");
  return p;
}

// One MC of the plan's runs on scenario `s` into `dir`; its summary.json.
Json runMode(const ScenarioFile& s, const Plan& p, const fs::path& dir) {
  const mc::McParams params{s.name, s.file, mc::contentHash(s), p.seed, p.runs, p.world, {}};
  const mc::WorldFactory factory = physics::worldFactory(s, p.world);
  std::vector<std::unique_ptr<mc::Trial>> trials;
  for (int64_t t = 0; t < p.jobs; ++t) trials.push_back(std::make_unique<mc::Trial>(s, factory));
  io::writeFileAtomic(dir / "mc.json", mc::toJson(params).dump(2) + "\n");
  mc::Summary summary;
  mc::RunsAppender runs(mc::runsFile(dir, p.runs_format));
  const auto t0 = Clock::now();
  mc::runAll(mc::shardIndices(p.runs, params.shard), p.seed, trials,
             [&](const mc::RunRecord& r, const std::string& line) {
               runs.append(line);
               summary.add(r);
             });
  runs.finish();
  mc::Timing timing;
  timing.wall_seconds = secondsSince(t0);
  timing.runs_per_second = timing.wall_seconds > 0 ? p.runs / timing.wall_seconds : 0;
  timing.jobs = static_cast<int>(p.jobs);
  const Json j = summary.toJson(params, timing);
  io::writeFileAtomic(dir / "summary.json", j.dump(2) + "\n");
  return j;
}

// A condition: its sensor model calibrated and written, its three MCs run.
Json runCondition(const Plan& p, const report::Condition& c) {
  ScenarioFile noisy = report::conditioned(p.s, c, "zero_one", SensorModel::exact(), p.looks);
  const SensorModel model = physics::calibrateScene(noisy, p.samples, p.seed).model;
  const std::string sensor = "sensors/" + c.name() + ".yaml";
  io::writeFileAtomic(p.out / sensor, dumpSensorModelYaml(model, report::sensorFileComment(
                                                                     noisy, p.samples, p.seed)));
  Json j{{"name", c.name()},
         {"rgb_sigma", c.rgb},
         {"depth_sigma", c.depth},
         {"sensor_model", sensor},
         {"modes", Json::object()}};
  for (const char* mode : report::kModes) {
    const ScenarioFile s = report::conditioned(p.s, c, mode, model, p.looks);
    const Json summary = runMode(s, p, p.out / c.name() / mode);
    j["modes"][mode] = report::modeRow(summary);
    std::cerr << "pegaso sweep: " << c.name() << " " << mode << ": state accuracy "
              << mc::toText(mc::intervalFromJson(summary["state_accuracy"])) << "\n";
  }
  return j;
}

Json header(const Plan& p) {
  return {{"scenario", p.s.name},
          {"file", p.s.file},
          {"seed", p.seed},
          {"runs", p.runs},
          {"samples", p.samples},
          {"world", p.world},
          {"look_again_below", p.looks.look_again_below},
          {"max_looks", p.looks.max_looks}};
}

int runSweep(const SweepOptions& o) {
  const Plan p = plan(o);
  const auto t0 = Clock::now();
  Json j{{"sweep", header(p)}, {"conditions", Json::array()}};
  for (const report::Condition& c : p.conditions) j["conditions"].push_back(runCondition(p, c));
  j["timing"] = {{"wall_seconds", secondsSince(t0)}, {"jobs", p.jobs}};
  const std::string table = report::markdownTable(j);
  io::writeFileAtomic(p.out / "sweep.json", j.dump(2) + "\n");
  io::writeFileAtomic(p.out / "sweep.md", table);
  std::cout << (o.json ? j.dump() + "\n" : table) << std::flush;
  try {
    io::writeFileAtomic(p.out / "report.html", report::sweepReportHtml(j));
  } catch (const std::exception& e) {
    std::cerr << "pegaso: error: " << (p.out / "report.html").string()
              << " not written: " << e.what() << "; sweep.json and sweep.md are complete\n";
    return kRuntimeFailure;
  }
  if (!o.json) std::cout << "the page: " << (p.out / "report.html").string() << "\n";
  return kOk;
}

}  // namespace

void addSweep(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand(
      "sweep", "The MC under noise with no sensor model, a calibrated one and the second look");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--runs", opts->runs, "runs per condition and mode")->required();
  cmd->add_option("--samples", opts->samples, "arrangements per sensor model")
      ->capture_default_str();
  cmd->add_option("--depth", opts->depth, "depth sigmas (m), each with rgb 0")
      ->capture_default_str();
  cmd->add_option("--rgb", opts->rgb, "rgb sigmas (full scale), each > 0 with depth 0")
      ->capture_default_str();
  cmd->add_option("--both", opts->both, "rgb:depth pairs, each with both above 0 (\"\": none)")
      ->capture_default_str();
  cmd->add_option("--jobs", opts->jobs, "worker threads (default: the hardware's)");
  cmd->add_option("--seed", opts->seed,
                  "the seed of every MC and calibration (default: the "
                  "scenario's)");
  cmd->add_option("--world", opts->world, "physics or model (the failure model alone, no noise)")
      ->check(CLI::IsMember({"physics", "model"}))
      ->capture_default_str();
  cmd->add_option("--look-again-below", opts->look_again_below,
                  "second_look: look again while the state posterior is under this")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--max-looks", opts->max_looks, "second_look: looks per observation at most")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  addRunsFormat(cmd, opts->runs_format);
  cmd->add_option("--out", opts->out, "output folder (new or empty)")->required();
  cmd->add_flag("--json", opts->json, "print sweep.json's content on one line");
  cmd->callback([selected, opts] { *selected = [opts] { return runSweep(*opts); }; });
}

}  // namespace pegaso::cli
