// `pegaso mc SCENARIO --runs N [--jobs J] [--seed S] [--out DIR]
// [--world physics|model] [--shard K/N] [--resume] [--runs-format zst|jsonl]
// [--min-...] [--junit FILE] [--json]`: the closed loop of `pegaso run` on N
// seeds (docs/design.md, "Monte Carlo"). Run i has world seed runSeed(S, i);
// J threads, each with its own worlds; DIR/runs.jsonl.zst (or runs.jsonl)
// gets one line per run in index order as runs end, DIR/summary.json the
// statistics at the end. --resume continues a killed MC
// in its folder; --shard K/N runs the indices i with i % N == K - 1.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bench/cli/command.h"
#include "bench/cli/finish_mc.h"
#include "bench/io/output.h"
#include "bench/mc/params.h"
#include "bench/mc/progress.h"
#include "bench/mc/runner.h"
#include "bench/mc/store.h"
#include "bench/mc/trial.h"
#include "bench/physics/world_factory.h"
#include "bench/scenario/yaml.h"
#include "reasoning/clock.h"
#include "reasoning/error.h"

namespace pegaso::cli {
namespace {

namespace fs = std::filesystem;

constexpr int64_t kMaxRuns = 1000000000;
constexpr int64_t kMaxJobs = 256;

struct McOptions {
  std::string scenario, runs, out, world = "physics", shard = "1/1", runs_format = "zst";
  std::optional<std::string> jobs, seed;
  bool resume = false, json = false;
  GateOptions gates;
};

int64_t defaultJobs() { return std::max(1u, std::thread::hardware_concurrency()); }

// The summary and the progress bar's counts, as runs come in order.
struct Recorder {
  mc::Summary summary;
  int64_t done = 0, state_correct = 0, tasks = 0;

  void add(const mc::RunRecord& r) {
    summary.add(r);
    ++done;
    for (const mc::TaskResult& t : r.tasks) state_correct += t.state_correct;
    tasks += static_cast<int64_t>(r.tasks.size());
  }
};

// Runs the runs of `indices` that `rec` has not got yet (those the runs file
// held), appending each to the file as it ends.
mc::Timing runRest(const fs::path& file, const std::vector<int64_t>& indices, uint64_t seed,
                   const std::vector<std::unique_ptr<mc::Trial>>& trials, Recorder& rec) {
  mc::RunsAppender runs(file);
  mc::Progress progress(static_cast<int64_t>(indices.size()), rec.done,
                        mc::Progress::stderrIsTerminal());
  const auto t0 = Clock::now();
  const std::vector<int64_t> rest(indices.begin() + rec.done, indices.end());
  mc::runAll(rest, seed, trials, [&](const mc::RunRecord& r, const std::string& line) {
    runs.append(line);
    rec.add(r);
    progress.update(rec.done, rec.state_correct, rec.tasks);
  });
  runs.finish();
  progress.finish();
  mc::Timing timing;
  timing.wall_seconds = secondsSince(t0);
  timing.runs_per_second =
      timing.wall_seconds > 0 ? static_cast<double>(rest.size()) / timing.wall_seconds : 0;
  timing.jobs = static_cast<int>(trials.size());
  return timing;
}

int mc(const McOptions& o) {
  const ScenarioFile s = loadScenario(o.scenario);
  const mc::McParams p{s.name,
                       s.file,
                       mc::contentHash(s),
                       seedOr(o.seed, s.seed),
                       countOption(o.runs, "--runs", kMaxRuns),
                       o.world,
                       mc::parseShard(o.shard, "--shard")};
  const int64_t jobs = o.jobs ? countOption(*o.jobs, "--jobs", kMaxJobs) : defaultJobs();
  const std::vector<mc::Gate> gates = o.gates.gates();
  const std::optional<fs::path> junit = o.gates.junitFile();
  const fs::path out = o.out.empty() ? fs::path("out") / s.name / "mc" : fs::path(o.out);
  io::checkOutputFolder(out, o.out.empty() ? "the output folder" : "--out");
  const mc::RunsFormat format = mc::parseRunsFormat(o.runs_format);
  mc::checkFolder(out, p, o.resume, format);
  const fs::path file = mc::runsFile(out, format);
  const std::vector<int64_t> indices = mc::shardIndices(p.runs, p.shard);
  Recorder rec;  // the runs recorded, read before anything is written
  for (const mc::RunRecord& r : mc::readRuns(file, indices, true).records) rec.add(r);
  const mc::WorldFactory factory = physics::worldFactory(s, o.world);
  std::vector<std::unique_ptr<mc::Trial>> trials;
  for (int64_t t = 0; t < jobs; ++t) trials.push_back(std::make_unique<mc::Trial>(s, factory));

  io::writeFileAtomic(out / "mc.json", mc::toJson(p).dump(2) + "\n");
  fs::remove(out / "summary.json");  // written again last: its presence says complete
  fs::remove(out / "report.html");   // and its page after it
  if (junit) fs::remove(*junit);     // and the gates' report: none stale if the MC stops
  const mc::Timing timing = runRest(file, indices, p.seed, trials, rec);
  return finishMc(out, rec.summary, p, timing, o.json, gates, junit);
}

}  // namespace

void addMc(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<McOptions>();
  auto* cmd = app.add_subcommand(
      "mc", "Monte Carlo of the closed loop over many seeds: runs.jsonl.zst, summary.json, gates");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--runs", opts->runs, "number of runs (seeds)")->required();
  cmd->add_option("--jobs", opts->jobs, "worker threads (default: the hardware's)");
  cmd->add_option("--seed", opts->seed, "the MC's seed S (default: the scenario's)");
  cmd->add_option("--out", opts->out, "output folder (default: out/<scenario name>/mc)");
  cmd->add_option("--world", opts->world,
                  "physics (MuJoCo, rendering, vision) or model (the failure model alone)")
      ->check(CLI::IsMember({"physics", "model"}))
      ->capture_default_str();
  cmd->add_option("--shard", opts->shard, "run only shard K of N: the indices i with i % N = K-1")
      ->capture_default_str();
  cmd->add_flag("--resume", opts->resume, "continue the MC recorded in --out");
  addRunsFormat(cmd, opts->runs_format);
  opts->gates.addTo(cmd);
  cmd->add_flag("--json", opts->json, "print summary.json's content on one line");
  cmd->callback([selected, opts] { *selected = [opts] { return mc(*opts); }; });
}

}  // namespace pegaso::cli
