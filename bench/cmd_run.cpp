// `pegaso run SCENARIO [--seed N] [--out DIR] [--json]`: build the world of a
// scenario, let it settle, render its cameras, and write the initial frames
// and report.json (scenario, seed, the true initial state read from physics).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/command.h"
#include "bench/output.h"
#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace pegaso::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::optional<std::string> seed;
  std::string out;
  bool json = false;
};

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int run(const RunOptions& o) {
  const ScenarioFile s = loadScenario(o.scenario);
  const uint64_t seed = seedOr(o.seed, s.seed);
  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path("out") / s.name : std::filesystem::path(o.out);
  checkOutputFolder(out, o.out.empty() ? "the output folder" : "--out");

  // Everything is computed before anything is written: no partial output.
  auto t0 = std::chrono::steady_clock::now();
  sim::World world(s, s.sim, s.vision, seed);
  const double build = secondsSince(t0);
  t0 = std::chrono::steady_clock::now();
  world.settle();
  const double settle = secondsSince(t0);
  if (world.unstable()) throw std::runtime_error("physics diverged while the world settled");
  const Towers truth = world.trueTowers();

  t0 = std::chrono::steady_clock::now();
  sim::Renderer renderer(world.model());
  std::vector<std::pair<std::string, std::string>> frames;  // relative path, PNG
  for (const auto& camera : s.vision.cameras)
    frames.emplace_back("frames/initial_" + camera + ".png",
                        encodePng(renderer.render(world, camera, s.vision.width, s.vision.height)));
  const double render = secondsSince(t0);

  nlohmann::json report;
  report["scenario"] = s.name;
  report["file"] = s.file;
  report["seed"] = seed;
  report["true_initial_state"] = toJson(truth);
  report["frames"] = nlohmann::json::object();
  for (size_t i = 0; i < frames.size(); ++i)
    report["frames"][s.vision.cameras[i]] = frames[i].first;
  report["timings"] = {{"build_s", build}, {"settle_s", settle}, {"render_s", render}};

  // report.json last: its presence says the run's output is complete.
  for (const auto& [path, png] : frames) writeFileAtomic(out / path, png);
  writeFileAtomic(out / "report.json", report.dump(2) + "\n");

  if (o.json) {
    std::cout << report.dump() << "\n";
  } else {
    std::cout << s.name << " (seed " << seed << "): true initial state " << toJson(truth).dump()
              << "\n";
    for (const auto& [path, png] : frames) std::cout << "wrote " << (out / path).string() << "\n";
    std::cout << "wrote " << (out / "report.json").string() << "\n";
  }
  return kOk;
}

}  // namespace

void addRun(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand(
      "run", "Build a scenario's world, settle it, and write its initial frames and report");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--seed", opts->seed, "seed (default: the scenario's)");
  cmd->add_option("--out", opts->out, "output folder (default: out/<scenario name>)");
  cmd->add_flag("--json", opts->json, "print the report as one JSON object");
  cmd->callback([selected, opts] { *selected = [opts] { return run(*opts); }; });
}

}  // namespace pegaso::cli
