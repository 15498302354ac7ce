// `pegaso calibrate` as a user runs it, on a few arrangements of
// express_pallet: the file it writes loads as a sensor model, its counts
// and the unknown percepts add up to every atom of every arrangement, the
// same seed writes the same file, a scenario can name it, and bad options
// exit 2 with nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "bench/scenario/sensor_yaml.h"
#include "bench/scenario/yaml.h"
#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::HasSubstr;

const std::string kScenario = std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml";
constexpr int kSamples = 6;

Result calibrate(const fs::path& out, const std::string& more = "") {
  return pegaso("calibrate " + shellQuote(kScenario) + " --samples " + std::to_string(kSamples) +
                " --seed 3 --out " + shellQuote(out.string()) + " " + more);
}

TEST(CalibrateCommand, WritesASensorModelWhoseCountsAddUp) {
  const fs::path dir = testDir("calibrate");
  const Result r = calibrate(dir / "sensor.yaml", "--noise 0,0.002 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const SensorModel m = loadSensorModel(dir / "sensor.yaml");
  EXPECT_EQ(m.bin_edges, (std::vector<double>{0.5, 0.8, 0.95, 1.0}));
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"], kSamples);
  // Per kind: the atoms of one state, times the arrangements, are the known
  // percepts counted in the file and the unknown ones.
  const ScenarioFile s = loadScenario(kScenario);
  const Domain d = Domain::fromScenario(s);
  const Percepts atoms = perceptsOf(d, State::initial(d, s));
  for (const auto& k : kSensorKinds) {
    SCOPED_TRACE(k.name);
    int64_t per_state = 0, counted = 0;
    for (const Percept& p : atoms) per_state += p.kind == k.kind;
    const auto& rates = m.rates[static_cast<int>(k.kind)];
    for (size_t b = 0; b < rates.size(); ++b) {
      counted += rates[b].count_true + rates[b].count_false;
      EXPECT_EQ(j["rates"][k.name]["bins"][b]["count_true"], rates[b].count_true);
      EXPECT_GT(rates[b].says_true_if_true, 0);
      EXPECT_LT(rates[b].says_true_if_true, 1);
      EXPECT_GT(rates[b].says_true_if_false, 0);
      EXPECT_LT(rates[b].says_true_if_false, 1);
    }
    EXPECT_GT(counted, 0);
    EXPECT_EQ(counted + j["rates"][k.name]["unknown"].get<int64_t>(), per_state * kSamples);
  }
  // The file names how it was made.
  EXPECT_THAT(readAll(dir / "sensor.yaml"),
              HasSubstr("6 random arrangements, seed 3, rgb_sigma 0, depth_sigma 0.002 m"));
  EXPECT_FALSE(fs::exists(dir / "sensor.yaml.tmp"));
  fs::remove_all(dir);
}

TEST(CalibrateCommand, SameSeedSameFileAndAScenarioCanNameIt) {
  const fs::path dir = testDir("calibrate");
  ASSERT_EQ(calibrate(dir / "a.yaml").code, 0);
  ASSERT_EQ(calibrate(dir / "b.yaml").code, 0);
  EXPECT_EQ(readAll(dir / "a.yaml"), readAll(dir / "b.yaml"));
  // The shipped scenario naming the file (by absolute path) loads its rates.
  const ScenarioFile s = loadScenarioText(
      readAll(kScenario) + "vision: {sensor_model: " + (dir / "a.yaml").string() + "}\n",
      kScenario);
  EXPECT_EQ(s.vision.sensor_model, loadSensorModel(dir / "a.yaml"));
  EXPECT_EQ(loadScenario(kScenario).vision.sensor_model, SensorModel::exact());
  fs::remove_all(dir);
}

TEST(CalibrateCommand, BadOptionsExitTwoAndWriteNothing) {
  const fs::path dir = testDir("calibrate");
  const fs::path out = dir / "sensor.yaml";
  expectInputError(calibrate(out, "--noise 0.1"), "--noise: expected RGB,DEPTH");
  expectInputError(calibrate(out, "--noise -1,0"), "--noise");
  expectInputError(calibrate(out, "--noise 0,nan"), "--noise");
  expectInputError(pegaso("calibrate " + shellQuote(kScenario) + " --samples 0 --out " +
                          shellQuote(out.string())),
                   "--samples: expected a whole number in [1, 1000000]");
  expectInputError(pegaso("calibrate " + shellQuote(kScenario) + " --samples 2 --out " +
                          shellQuote(dir.string())),
                   "--out: expected a file name");
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::testing_cli
