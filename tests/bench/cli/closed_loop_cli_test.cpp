// The tests' closed loop (tests/fixtures/closed_loop.h) is the loop `pegaso
// run` runs: for a scenario whose vision names a sensor model and looks
// again, the fixture's settings are the command's, and the fixture's run in
// the model world chooses, looks and diagnoses task for task as the
// command's report.json says, posteriors included. Under the 0/1
// likelihood the same run's posteriors differ, so a fixture that left the
// sensor model out would fail here.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/loop/closed_loop.h"
#include "bench/scenario/sensor_yaml.h"
#include "bench/scenario/yaml.h"
#include "reasoning/action.h"
#include "tests/bench/cli/cli_runner.h"
#include "tests/fixtures/closed_loop.h"

namespace pegaso::testing_cli {
namespace {

const std::string kScenario = std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml";
constexpr uint64_t kSeed = 321;

// express_pallet with a weak vision (it says 1 for 70% of the atoms that
// hold, 20% of the others) and the second look, in `dir`.
fs::path weakVisionScenario(const fs::path& dir) {
  SensorModel weak;
  for (auto& kind : weak.rates) kind[0] = {0.7, 0.2, 0, 0};
  std::ofstream(dir / "weak.yaml") << dumpSensorModelYaml(weak);
  std::string text = readAll(kScenario);
  text.replace(text.find("tasks: "), 7, "tasks: " + std::string(PEGASO_SOURCE_DIR) + "/scenarios/");
  text += "vision: {sensor_model: weak.yaml}\n";
  text += "controller: {look_again_below: 0.9, max_looks: 3}\n";
  std::ofstream(dir / "weak_vision.yaml") << text;
  return dir / "weak_vision.yaml";
}

std::vector<double> posteriors(const monitor::RunResult& r) {
  std::vector<double> out;
  for (const monitor::TaskRecord& t : r.tasks) out.push_back(t.diagnosis.state_posterior);
  return out;
}

TEST(ClosedLoopFixture, RunsTheLoopOfPegasoRunSensorModelAndLooksIncluded) {
  const fs::path dir = testDir("closed_loop");
  const fs::path scenario = weakVisionScenario(dir);
  const ScenarioFile s = loadScenario(scenario.string());
  ASSERT_FALSE(s.vision.sensor_model.isExact());

  const fixtures::ClosedLoop fixture(s);
  const loop::ClosedLoop command(s, loop::modelWorlds(s));
  EXPECT_EQ(fixture.settings.sensor, s.vision.sensor_model);
  EXPECT_EQ(fixture.settings.sensor, command.settings.sensor);
  EXPECT_EQ(fixture.settings.look_again_below, 0.9);
  EXPECT_EQ(fixture.settings.max_looks, 3);
  EXPECT_EQ(fixture.settings.max_tasks, command.settings.max_tasks);
  EXPECT_EQ(fixture.settings.preference, command.settings.preference);

  const Result r =
      pegaso("run " + shellQuote(scenario.string()) + " --world model --seed " +
             std::to_string(kSeed) + " --out " + shellQuote((dir / "out").string()) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);

  const auto world = fixture.world(kSeed);
  const monitor::RunResult run = fixture.run(*world);
  ASSERT_EQ(run.tasks.size(), report["tasks"].size());
  ASSERT_FALSE(run.tasks.empty());
  int looked_again = 0;
  for (size_t i = 0; i < run.tasks.size(); ++i) {
    SCOPED_TRACE("task " + std::to_string(i + 1));
    const monitor::TaskRecord& t = run.tasks[i];
    const auto& j = report["tasks"][i];
    EXPECT_EQ(t.chosen.task, j["task"].get<std::string>());
    std::string trace;
    for (const auto& a : j["trace"]) trace += (trace.empty() ? "" : "; ") + a.get<std::string>();
    EXPECT_EQ(toString(fixture.d, t.chosen.trace), trace);
    ASSERT_TRUE(t.diagnosis.consistent);
    EXPECT_EQ(t.diagnosis.state_posterior, j["diagnosis"]["state_posterior"].get<double>());
    EXPECT_EQ(monitor::lookedAgain(t), j.contains("looks"));
    looked_again += monitor::lookedAgain(t);
  }
  EXPECT_GT(looked_again, 0);

  // The 0/1 likelihood diagnoses the same run otherwise.
  fixtures::ClosedLoop exact(s);
  exact.settings.sensor = SensorModel::exact();
  const auto exact_world = exact.world(kSeed);
  EXPECT_NE(posteriors(exact.run(*exact_world)), posteriors(run));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::testing_cli
