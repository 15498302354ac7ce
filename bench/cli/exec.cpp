// `pegaso exec SCENARIO --plan P [--seed N] [--json] [--out DIR] [--frames]`:
// run a fixed plan blindly in physics with failure injection; print the
// true history, the true final state read from physics, and every
// realisation mismatch. `--frames` renders every camera after each action
// and films each action (clips/, bench/physics/clips.h).
// Realisation mismatches are results (exit 0); physics diverging is a
// runtime failure (exit 1).
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/cli/clip_files.h"
#include "bench/cli/command.h"
#include "bench/io/output.h"
#include "bench/physics/acting.h"
#include "bench/physics/clip_recorder.h"
#include "bench/physics/frame_png.h"
#include "bench/physics/perceive_scene.h"
#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "reasoning/text.h"
#include "sim/renderer.h"

namespace pegaso::cli {
namespace {

struct ExecOptions {
  std::string scenario;
  std::string plan;
  std::optional<std::string> seed;
  bool json = false;
  std::string out;
  bool frames = false;
};

nlohmann::json actionJson(const Domain& d, const physics::ActionReport& r) {
  const Event steps = r.steps();
  return {{"action", toString(d, r.action)},
          {"steps", toStrings(d, steps)},
          {"planned", r.planned},
          {"physics_steps", r.physics_steps},
          {"sim_seconds", r.sim_seconds},
          {"planner_seconds", r.planner_seconds},
          {"wall_seconds", r.wall_seconds}};
}

// The mismatches of `actor` as exec.json writes them.
nlohmann::json mismatchesJson(const Domain& d, const physics::Actor& actor) {
  nlohmann::json j = nlohmann::json::array();
  for (const monitor::Mismatch& m : actor.mismatches())
    j.push_back({{"index", m.index},
                 {"action", m.action},
                 {"expected", toJson(d, m.expected)},
                 {"physical", toJson(d, m.physical)},
                 {"seed", m.seed},
                 {"moved", m.moved}});
  return j;
}

// What exec prints without --json.
std::string execText(const ScenarioFile& s, const Domain& d, uint64_t seed, const Plan& plan,
                     const physics::Actor& actor, const nlohmann::json& j) {
  std::ostringstream text;
  text << s.name << " (seed " << seed << "): " << toString(d, plan) << "\n"
       << "history: " << toString(d, actor.history()) << "\n"
       << "state: " << j["state"].dump() << "\n";
  if (actor.mismatches().empty()) text << "mismatches: none\n";
  for (const monitor::Mismatch& m : actor.mismatches()) {
    text << "mismatch after " << m.action << ": expected " << m.expected.toString(d)
         << ", physical " << m.physical.toString(d);
    for (size_t i = 0; i < m.moved.size(); ++i)
      text << (i == 0 ? "; moved unexplained: " : ", ") << m.moved[i];
    text << "\n";
  }
  return text.str();
}

// Executes `plan` in `world` through `actor`, each action's report in
// `actions` and, with `renderer`, every camera's frame after it and its clip
// of the action in `frames`.
void executePlan(const ScenarioFile& s, const Domain& d, const Plan& plan, sim::World& world,
                 physics::Actor& actor, sim::Renderer* renderer, nlohmann::json& actions,
                 Files& frames) {
  std::unique_ptr<physics::ClipRecorder> clips;
  if (renderer) {
    clips = std::make_unique<physics::ClipRecorder>(world, s.vision.cameras, s.vision.width,
                                                    s.vision.height, physics::ClipOptions{});
    world.watchSteps([&clips](sim::World&) { clips->onStep(); });
  }
  for (size_t i = 0; i < plan.size(); ++i) {
    const long at = world.steps();
    if (clips) clips->start();
    physics::ActionReport r = actor.execute(plan[i]);
    if (world.unstable())
      throw std::runtime_error("physics diverged during " + toString(d, plan[i]));
    actions.push_back(actionJson(d, r));
    if (!renderer) continue;
    const std::string index = padded(static_cast<long long>(i + 1), 2);
    clips->mark(r, at);
    actions.back()["clips"] = clipFiles(d, clips->finish(), "clips/" + index, frames);
    for (const auto& camera : s.vision.cameras)
      frames.emplace_back(
          "frames/" + index + "_" + camera + ".png",
          physics::encodePng(renderer->render(world, camera, s.vision.width, s.vision.height)));
  }
  world.watchSteps({});
}

int exec(const ExecOptions& o) {
  const ScenarioFile s = loadScenario(o.scenario);
  const uint64_t seed = seedOr(o.seed, s.seed);
  const Domain d = Domain::fromScenario(s);
  checkOneLine(o.plan, "--plan");
  const Plan plan = parsePlan(d, o.plan);
  const bool writes = !o.out.empty() || o.frames;
  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path("out") / s.name : std::filesystem::path(o.out);
  if (writes) io::checkOutputFolder(out, o.out.empty() ? "the output folder" : "--out");

  // Everything is computed before anything is written or printed.
  sim::World world(s, s.sim, s.vision, seed);
  world.settle();
  physics::Actor actor(s, world, seed);
  std::unique_ptr<sim::Renderer> renderer;
  if (o.frames)
    renderer = std::make_unique<sim::Renderer>(world.model(), physics::viewRendering(s));
  Files frames;
  nlohmann::json actions = nlohmann::json::array();
  executePlan(s, d, plan, world, actor, renderer.get(), actions, frames);
  nlohmann::json j = {{"scenario", s.name},
                      {"seed", seed},
                      {"plan", toString(d, plan)},
                      {"history", toStrings(d, actor.history())},
                      {"state", toJson(d, world.trueState())},
                      {"mismatches", mismatchesJson(d, actor)},
                      {"actions", actions}};
  if (o.frames) {
    j["frames"] = nlohmann::json::array();
    for (const auto& f : frames)
      if (f.first.starts_with("frames/")) j["frames"].push_back(f.first);
  }
  if (writes) {
    for (const auto& [path, bytes] : frames) io::writeFileAtomic(out / path, bytes);
    io::writeFileAtomic(out / "exec.json", j.dump(2) + "\n");
  }
  if (o.json) {
    std::cout << j.dump() << "\n";
    return kOk;
  }
  std::string text = execText(s, d, seed, plan, actor, j);
  if (writes) text += "wrote " + (out / "exec.json").string() + "\n";
  std::cout << text << std::flush;
  return kOk;
}

}  // namespace

void addExec(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<ExecOptions>();
  auto* cmd = app.add_subcommand(
      "exec", "Execute a fixed plan in physics with failure injection: true history and state");
  cmd->add_option("SCENARIO", opts->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--plan", opts->plan, "actions separated by ';', e.g. \"goTo(p1); grasp(p1)\"")
      ->required();
  cmd->add_option("--seed", opts->seed,
                  "seed of the world and the injection (default: the scenario's)");
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->add_option("--out", opts->out,
                  "output folder for exec.json and frames (default: out/<scenario name>)");
  cmd->add_flag("--frames", opts->frames,
                "write every camera's frame after each action and its clip of the action");
  cmd->callback([selected, opts] { *selected = [opts] { return exec(*opts); }; });
}

}  // namespace pegaso::cli
