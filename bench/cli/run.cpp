// `pegaso run SCENARIO [--seed N] [--out DIR] [--world physics|model] [--json]
// [--no-clips]`:
// the closed loop on one seed (docs/design.md, "Data flow"). The monitor
// chooses tasks in its belief, the world acts them out and is looked at,
// diagnosis explains what was seen; after each task the bench reads the
// world's truth (and, in physics, both cameras' frames) to score the belief.
// Writes DIR/frames/, DIR/clips/ (each task filmed, unless --no-clips),
// DIR/report.html and, last, DIR/report.json.
//
// Every stop reason is a result (exit 0), a world's fault during the loop
// (sim_fault) included: the report records it with the steps done so far.
// A world that cannot be built or settled exits 1, bad input 2.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench/cli/clip_files.h"
#include "bench/cli/command.h"
#include "bench/io/output.h"
#include "bench/loop/closed_loop.h"
#include "bench/physics/physics_world.h"
#include "bench/physics/world_factory.h"
#include "bench/report/run_html.h"
#include "bench/report/run_json.h"
#include "bench/scenario/yaml.h"
#include "controller/monitor/monitor.h"
#include "reasoning/text.h"

namespace pegaso::cli {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string scenario;
  std::optional<std::string> seed;
  std::string out;
  std::string world = "physics";
  bool json = false;
  bool clips = true;
};

// The physics world's clips since the last take, as files and JSON; null
// when it films none.
nlohmann::json takeClips(physics::PhysicsWorld* p, const Domain& d, const std::string& stem,
                         Files& files) {
  std::optional<physics::TaskClips> c = p ? p->takeClips() : std::nullopt;
  return c ? clipFiles(d, std::move(*c), stem, files) : nlohmann::json(nullptr);
}

// The physics world's last observation, as files to write and their paths.
std::vector<report::CameraFrames> takeFrames(const physics::PhysicsWorld& p, int task,
                                             Files& files) {
  std::vector<report::CameraFrames> frames;
  for (const physics::CameraImages& c : p.lastImages()) {
    // "01", "02", ...: the task's number, as exec numbers its actions.
    const std::string stem = "frames/" + padded(task + 1, 2) + "_" + c.camera;
    frames.push_back({c.camera, stem + ".png", stem + "_vision.png"});
    files.emplace_back(frames.back().raw, c.raw_png);
    files.emplace_back(frames.back().annotated, c.annotated_png);
  }
  return frames;
}

std::string taskLine(const nlohmann::json& t) {
  std::ostringstream o;
  std::string trace;
  for (const auto& a : t["trace"]) trace += (trace.empty() ? "" : "; ") + a.get<std::string>();
  o << "task " << t["index"].get<int>() + 1 << "  " << t["task"].get<std::string>() << "  " << trace
    << "  EP " << fixed(t["ep"].get<double>(), 4) << "  diagnosis "
    << (t["history_correct"].get<bool>() ? "ok" : "wrong") << ", belief "
    << (t["state_correct"].get<bool>() ? "right" : "wrong") << "\n";
  return o.str();
}

std::string summaryText(const nlohmann::json& r, const fs::path& html) {
  std::ostringstream o;
  o << r["scenario"].get<std::string>() << " (seed " << r["seed"].get<uint64_t>() << ", "
    << r["world"].get<std::string>() << " world): goal " << r["goal"].get<std::string>() << "\n";
  for (const auto& t : r["tasks"]) o << taskLine(t);
  const auto& a = r["accuracy"];
  o << "stopped: " << r["stop_reason"].get<std::string>() << " ("
    << r["stop_detail"].get<std::string>() << "); the goal "
    << (r["goal_true"].get<bool>() ? "holds" : "does not hold") << " in the true state\n"
    << "history diagnosed " << a["history_correct"].get<int>() << " of " << a["tasks"].get<int>()
    << ", believed state true " << a["state_correct"].get<int>() << " of " << a["tasks"].get<int>()
    << ", " << fixed(r["seconds"]["total"].get<double>(), 1) << " s\n"
    << "report: " << html.string() << "\n";
  return o.str();
}

int run(const RunOptions& o) {
  const ScenarioFile s = loadScenario(o.scenario);
  const uint64_t seed = seedOr(o.seed, s.seed);
  const fs::path out = o.out.empty() ? fs::path("out") / s.name : fs::path(o.out);
  io::checkOutputFolder(out, o.out.empty() ? "the output folder" : "--out");
  const loop::ClosedLoop loop(s, physics::worldFactory(s, o.world));
  const monitor::Monitor monitor = loop.monitor();

  // Everything is computed before anything is written: no partial output.
  report::RunRecord rec;
  rec.world = o.world;
  rec.seed = seed;
  rec.initial = loop.initial;
  const std::unique_ptr<monitor::World> world = loop.world(seed);
  auto* physics = dynamic_cast<physics::PhysicsWorld*>(world.get());
  if (physics && o.clips) physics->recordClips();
  rec.start = world->truth();
  Files files;
  rec.result = monitor.run(*world, rec.initial, [&](const monitor::TaskRecord& t) {
    report::TaskTruth after{world->truth(), {}, nullptr};
    if (physics) after.frames = takeFrames(*physics, t.index, files);
    after.clips = takeClips(physics, loop.d, "clips/" + padded(t.index + 1, 2), files);
    rec.after.push_back(std::move(after));
  });
  rec.final = world->truth();
  // What was filmed after the last task: the actions of a task the world
  // faulted in.
  if (rec.result.stop == monitor::StopReason::kSimFault)
    rec.unfinished_clips = takeClips(physics, loop.d, "clips/unfinished", files);
  rec.true_initial = physics ? physics->trueInitial() : rec.initial;
  const nlohmann::json report = report::reportJson(s, loop.d, loop.goal, rec);
  files.emplace_back("report.html", report::reportHtml(report));

  // report.json last: its presence says the run's output is complete.
  for (const auto& [path, bytes] : files) io::writeFileAtomic(out / path, bytes);
  io::writeFileAtomic(out / "report.json", report.dump(2) + "\n");
  std::cout << (o.json ? report.dump() + "\n" : summaryText(report, out / "report.html"))
            << std::flush;
  return kOk;
}

}  // namespace

void addRun(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand(
      "run", "The closed loop on one seed: choose, act, observe, diagnose; report.html");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--seed", opts->seed,
                  "seed of the world and the injection (default: the "
                  "scenario's)");
  cmd->add_option("--out", opts->out, "output folder (default: out/<scenario name>)");
  cmd->add_option("--world", opts->world,
                  "physics (MuJoCo, rendering, vision) or model (the failure model alone)")
      ->check(CLI::IsMember({"physics", "model"}))
      ->capture_default_str();
  cmd->add_flag("--json", opts->json, "print report.json's content on one line");
  cmd->add_flag("!--no-clips", opts->clips,
                "physics: film no clips of the tasks (clips/, shown in report.html)");
  cmd->callback([selected, opts] { *selected = [opts] { return run(*opts); }; });
}

}  // namespace pegaso::cli
