// `pegaso run`, the closed loop, as a user runs it: report.json's keys and
// the invariants that tie the monitor's view to the world's truth, the
// frames it names, the model world, --json, the text summary, the stop
// reasons a scenario's controller block leads to, bad input and a failed
// write leaving no report.json, one seed giving one report, and the clips
// (--no-clips changing nothing else).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/scenario/state_json.h"
#include "bench/scenario/yaml.h"
#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSource = PEGASO_SOURCE_DIR;
const std::string kScenario = kSource + "/scenarios/express_pallet.yaml";

// Runs `pegaso run SCENARIO --out DIR args` and returns report.json's content.
json runReport(const fs::path& out, const std::string& args,
               const std::string& scenario = kScenario) {
  Result r =
      pegaso("run " + shellQuote(scenario) + " --out " + shellQuote(out.string()) + " " + args);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return json::parse(readAll(out / "report.json"));
}

// express_pallet with `extra` appended and its task file named absolutely,
// written into `dir`.
std::string scenarioWith(const fs::path& dir, const std::string& extra) {
  std::string text = readAll(kScenario);
  const std::string tasks = "tasks: tasks/express_pallet.golog";
  text.replace(text.find(tasks), tasks.size(),
               "tasks: " + kSource + "/scenarios/tasks/express_pallet.golog");
  const fs::path file = dir / "express_pallet.yaml";
  std::ofstream(file) << text << "\n" << extra << "\n";
  return file.string();
}

void expectKeys(const json& j, std::initializer_list<const char*> keys) {
  for (const char* k : keys) EXPECT_TRUE(j.contains(k)) << k;
}

// The invariants of a report, whatever the world.
void expectConsistent(const json& r) {
  expectKeys(r, {"scenario", "seed", "world", "goal_reached", "goal_true", "stop_reason",
                 "stop_detail", "tasks", "true_history", "final_true_state", "final_believed_state",
                 "true_initial_state", "accuracy", "seconds"});
  json concatenated = json::array();
  int history_ok = 0, state_ok = 0;
  for (size_t i = 0; i < r["tasks"].size(); ++i) {
    const json& t = r["tasks"][i];
    SCOPED_TRACE("task " + std::to_string(i));
    expectKeys(t, {"index", "task", "trace", "ep", "progress", "beaten", "refused", "true_history",
                   "observed_state", "diagnosis", "belief_source", "believed_state", "true_state",
                   "history_correct", "state_correct", "mismatches", "frames", "seconds"});
    EXPECT_EQ(t["index"], i);
    expectKeys(t["diagnosis"],
               {"consistent", "history", "probability", "state", "state_posterior"});
    EXPECT_EQ(t["history_correct"], t["diagnosis"]["history"] == t["true_history"]);
    EXPECT_EQ(t["state_correct"], t["believed_state"] == t["true_state"]);
    // Every action of the trace was executed: one control step each.
    int control = 0;
    for (const json& s : t["true_history"]) control += s.get<std::string>()[0] == '<';
    EXPECT_EQ(control, t["trace"].size());
    for (const json& s : t["true_history"]) concatenated.push_back(s);
    history_ok += t["history_correct"].get<bool>();
    state_ok += t["state_correct"].get<bool>();
  }
  for (const json& s : r["unfinished_history"]) concatenated.push_back(s);
  EXPECT_EQ(concatenated, r["true_history"]);
  EXPECT_EQ(r["accuracy"]["tasks"], r["tasks"].size());
  EXPECT_EQ(r["accuracy"]["history_correct"], history_ok);
  EXPECT_EQ(r["accuracy"]["state_correct"], state_ok);
  if (!r["tasks"].empty()) {
    EXPECT_EQ(r["final_true_state"], r["tasks"].back()["true_state"]);
    EXPECT_EQ(r["final_believed_state"], r["tasks"].back()["believed_state"]);
  }
  EXPECT_EQ(r["goal_reached"], r["stop_reason"] == "goal");
}

// The report without its timings, which alone vary from run to run.
json withoutSeconds(json r) {
  r.erase("seconds");
  for (json& t : r["tasks"]) t.erase("seconds");
  return r;
}

TEST(RunCommand, ThePhysicsLoopReachesTheGoalAndEveryFrameExists) {
  fs::path out = testDir("run") / "out";
  Result r = pegaso("run " + shellQuote(kScenario) + " --json --out " + shellQuote(out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // --json prints report.json's content on one line.
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);
  const json j = json::parse(r.out);
  EXPECT_EQ(j, json::parse(readAll(out / "report.json")));
  expectConsistent(j);
  EXPECT_EQ(j["world"], "physics");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["stop_reason"], "goal");
  EXPECT_TRUE(j["goal_true"]);
  const ScenarioFile s = loadScenario(kScenario);
  const Domain d = Domain::fromScenario(s);
  EXPECT_EQ(j["true_initial_state"], toJson(d, State::initial(d, s)));
  for (const json& t : j["tasks"]) {
    ASSERT_EQ(t["frames"].size(), s.vision.cameras.size());
    for (const std::string& camera : s.vision.cameras)
      for (const char* kind : {"raw", "annotated"}) {
        const fs::path f = out / t["frames"][camera][kind].get<std::string>();
        EXPECT_EQ(readAll(f).substr(0, 8), "\x89PNG\r\n\x1a\n") << f;
      }
  }
  EXPECT_THAT(readAll(out / "report.html"), StartsWith("<!DOCTYPE html>"));
  // Every task filmed by every camera, its true history marked in order.
  for (const json& t : j["tasks"]) {
    SCOPED_TRACE("task " + t["index"].dump());
    const json& c = t["clips"];
    ASSERT_EQ(c["cameras"].size(), s.vision.cameras.size());
    json steps = json::array();
    for (const json& m : c["marks"]) steps.push_back(m["step"]);
    EXPECT_EQ(steps, t["true_history"]);
    for (const std::string& camera : s.vision.cameras) {
      const json& clip = c["cameras"][camera];
      EXPECT_EQ(clip["path"], "clips/" + std::string(t["index"] < 9 ? "0" : "") +
                                  std::to_string(t["index"].get<int>() + 1) + "_" + camera +
                                  ".webm");
      EXPECT_EQ(readAll(out / clip["path"].get<std::string>()).substr(0, 4), "\x1a\x45\xdf\xa3");
      EXPECT_GE(clip["duration"].get<double>(), c["sim_seconds"].get<double>());
    }
  }
  EXPECT_TRUE(j["unfinished_clips"].is_null());
  fs::remove_all(out.parent_path());
}

TEST(RunCommand, NoClipsFilmsNothingAndChangesNothingElse) {
  const fs::path dir = testDir("run");
  const json filmed = runReport(dir / "filmed", "");
  const json plain = runReport(dir / "plain", "--no-clips");
  EXPECT_FALSE(fs::exists(dir / "plain" / "clips"));
  EXPECT_TRUE(fs::exists(dir / "filmed" / "clips"));
  json without = withoutSeconds(filmed);
  for (json& t : without["tasks"]) {
    EXPECT_FALSE(t["clips"].is_null());
    t["clips"] = nullptr;
  }
  for (const json& t : plain["tasks"]) EXPECT_TRUE(t["clips"].is_null());
  // The same run: every choice, history, belief and frame's path.
  EXPECT_EQ(without, withoutSeconds(plain));
  for (const json& t : plain["tasks"])
    for (const auto& [camera, f] : t["frames"].items())
      EXPECT_EQ(readAll(dir / "plain" / f["raw"].get<std::string>()),
                readAll(dir / "filmed" / f["raw"].get<std::string>()));
  fs::remove_all(dir);
}

TEST(RunCommand, TheModelWorldHasNoFrames) {
  fs::path out = testDir("run") / "out";
  const json j = runReport(out, "--world model --seed 3");
  expectConsistent(j);
  EXPECT_EQ(j["world"], "model");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["true_initial_state"], j["initial_state"]);
  ASSERT_FALSE(j["tasks"].empty());
  for (const json& t : j["tasks"]) EXPECT_TRUE(t["frames"].is_null());
  EXPECT_FALSE(fs::exists(out / "frames"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
  fs::remove_all(out.parent_path());
}

TEST(RunCommand, OneSeedGivesOneReport) {
  fs::path dir = testDir("run");
  for (const char* world : {"model", "physics"}) {
    SCOPED_TRACE(world);
    const std::string args = std::string("--world ") + world + " --seed 11";
    const json a = runReport(dir / "a", args), b = runReport(dir / "b", args);
    EXPECT_EQ(withoutSeconds(a), withoutSeconds(b));
    // The frames and the clips too, byte for byte.
    for (const json& t : a["tasks"]) {
      if (t["frames"].is_null()) continue;
      for (const auto& [camera, f] : t["frames"].items()) {
        EXPECT_EQ(readAll(dir / "a" / f["raw"].get<std::string>()),
                  readAll(dir / "b" / f["raw"].get<std::string>()));
        const std::string clip = t["clips"]["cameras"][camera]["path"];
        EXPECT_EQ(readAll(dir / "a" / clip), readAll(dir / "b" / clip));
      }
    }
    fs::remove_all(dir / "a");
    fs::remove_all(dir / "b");
  }
  fs::remove_all(dir);
}

TEST(RunCommand, TheSummaryHasALineATaskTheStopAndThePage) {
  fs::path out = testDir("run") / "out";
  Result r =
      pegaso("run " + shellQuote(kScenario) + " --world model --out " + shellQuote(out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(readAll(out / "report.json"));
  for (const json& t : j["tasks"]) {
    const std::string line = "task " + std::to_string(t["index"].get<int>() + 1) + "  " +
                             t["task"].get<std::string>() + "  ";
    EXPECT_THAT(r.out, HasSubstr(line));
  }
  EXPECT_THAT(r.out, HasSubstr("\nstopped: " + j["stop_reason"].get<std::string>() + " ("));
  EXPECT_THAT(r.out, HasSubstr("report: " + (out / "report.html").string() + "\n"));
  fs::remove_all(out.parent_path());
}

TEST(RunCommand, StopReasonsAreResults) {
  fs::path dir = testDir("run");
  // Nothing is safe enough: no task runs; the best refused instance is named.
  json j =
      runReport(dir / "a", "--world model", scenarioWith(dir, "controller: {min_safety: 0.99}"));
  expectConsistent(j);
  EXPECT_EQ(j["stop_reason"], "no_safe_task");
  EXPECT_TRUE(j["tasks"].empty());
  ASSERT_FALSE(j["refused"].empty());
  EXPECT_THAT(j["stop_detail"].get<std::string>(),
              HasSubstr("the best, " + j["refused"][0]["task"].get<std::string>()));
  EXPECT_FALSE(j["goal_reached"]);
  // The task bound: exactly that many tasks, after a warning that the goal
  // needs more (docs/scenario-format.md, "Reaching the goal").
  Result r = pegaso("run " + shellQuote(scenarioWith(dir, "controller: {max_tasks: 2}")) +
                    " --world model --out " + shellQuote((dir / "b").string()));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: the tasks of"));
  EXPECT_THAT(r.err, HasSubstr("no sequence of at most 2 tasks (controller.max_tasks)"));
  j = json::parse(readAll(dir / "b" / "report.json"));
  expectConsistent(j);
  EXPECT_EQ(j["stop_reason"], "max_tasks");
  EXPECT_EQ(j["tasks"].size(), 2u);
  fs::remove_all(dir);
}

TEST(RunCommand, BadInputWritesNothing) {
  fs::path dir = testDir("run");
  const std::string out = " --out " + shellQuote((dir / "out").string());
  expectInputError(pegaso("run " + shellQuote(kScenario) + " --world sim" + out), "--world");
  expectInputError(pegaso("run " + shellQuote(kScenario) + " --world" + out), "--world");
  expectInputError(pegaso("run " + shellQuote(kScenario) + " --seed x" + out), "--seed");
  expectInputError(pegaso("run " + shellQuote(scenarioWith(dir, "controller: {max_tasks: -1}")) +
                          " --world model" + out),
                   "max_tasks");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(RunCommand, AFailedWriteLeavesNoReport) {
  fs::path out = testDir("run") / "out";
  fs::create_directories(out);
  std::ofstream(out / "report.html") << "keep";
  fs::create_directory(out / "report.html.tmp");  // the atomic write's temporary is taken
  Result r =
      pegaso("run " + shellQuote(kScenario) + " --world model --out " + shellQuote(out.string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, StartsWith("pegaso: error: "));
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out / "report.json"));
  EXPECT_EQ(readAll(out / "report.html"), "keep");
  fs::remove_all(out.parent_path());
}

}  // namespace
}  // namespace pegaso::testing_cli
