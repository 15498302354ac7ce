// `pegaso sweep` as a user runs it, tiny: two depth sigmas and one rgb
// sigma on express_pallet in physics, two runs per mode. Every file is
// there, sweep.json holds 3 conditions x 3 modes whose figures are their
// MCs' summaries with counts that add up to the runs, sweep.md has a row
// each, the same seed gives the same sweep.json (timing aside) whatever
// --jobs, and bad options exit 2 with one message, writing nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench/scenario/sensor_yaml.h"
#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::ordered_json;

const std::string kScenario = std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml";
const char* const kModes[] = {"zero_one", "calibrated", "second_look"};
constexpr int kRuns = 2;

Result sweep(const fs::path& out, const std::string& more) {
  return pegaso("sweep " + shellQuote(kScenario) + " --runs " + std::to_string(kRuns) +
                " --samples 4 --world physics --seed 11 --out " + shellQuote(out.string()) + " " +
                more);
}

size_t lines(const std::string& text) {
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A mode's row agrees with its MC's summary.json and its counts add up.
void expectModeRow(const fs::path& dir, const Json& row) {
  const Json s = Json::parse(readAll(dir / "summary.json"));
  EXPECT_EQ(lines(runsText(dir)), static_cast<size_t>(kRuns));
  EXPECT_EQ(row["runs"], kRuns);
  EXPECT_EQ(row["goal_rate"]["n"], kRuns);
  EXPECT_GT(row["tasks"].get<int64_t>(), 0);
  for (const char* key : {"state_accuracy", "history_accuracy", "optimal_history_accuracy"}) {
    EXPECT_EQ(row[key]["n"], row["tasks"]) << key;
    EXPECT_LE(row[key]["lo"].get<double>(), row[key]["value"].get<double>()) << key;
    EXPECT_GE(row[key]["hi"].get<double>(), row[key]["value"].get<double>()) << key;
  }
  EXPECT_LE(row["unexplained"]["tasks"].get<int64_t>(), row["tasks"].get<int64_t>());
  for (const char* key :
       {"runs", "tasks", "state_accuracy", "history_accuracy", "optimal_history_accuracy",
        "goal_rate", "unexplained", "longest_wrong_streak"})
    EXPECT_EQ(row[key], s[key]) << key;
  EXPECT_EQ(s["mc"]["seed"], 11);
}

TEST(SweepCommand, WritesEveryConditionAndModeWithCountsThatAddUp) {
  const fs::path dir = testDir("sweep");
  const fs::path out = dir / "sweep";
  const Result r = sweep(out, "--depth 0,0.01 --rgb 0.1 --both 0.1:0.01,0:0.01 --jobs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(readAll(out / "sweep.json"));
  // 0:0.01 is already a depth condition: not twice.
  const std::vector<std::string> names{"rgb0_depth0", "rgb0_depth0.01", "rgb0.1_depth0",
                                       "rgb0.1_depth0.01"};
  ASSERT_EQ(j["conditions"].size(), names.size());
  for (size_t c = 0; c < names.size(); ++c) {
    const Json& cond = j["conditions"][c];
    SCOPED_TRACE(names[c]);
    EXPECT_EQ(cond["name"], names[c]);
    ASSERT_EQ(cond["modes"].size(), 3u);
    EXPECT_NO_THROW(loadSensorModel(out / "sensors" / (names[c] + ".yaml")));
    for (const char* mode : kModes) {
      SCOPED_TRACE(mode);
      expectModeRow(out / names[c] / mode, cond["modes"][mode]);
    }
  }
  EXPECT_EQ(j["sweep"]["runs"], kRuns);
  EXPECT_EQ(j["sweep"]["samples"], 4);
  // sweep.md: a head, a rule and a row per condition and mode; printed too.
  const std::string md = readAll(out / "sweep.md");
  EXPECT_EQ(lines(md), 2u + 12u);
  EXPECT_THAT(md, HasSubstr("| 0.1 | 0 | second_look | 2 |"));
  EXPECT_THAT(md, HasSubstr("| 0.1 | 0.01 | calibrated | 2 |"));
  EXPECT_THAT(r.out, HasSubstr(md));
  const std::string page = readAll(out / "report.html");
  EXPECT_THAT(page, HasSubstr("data-condition=\"rgb0.1_depth0\" data-mode=\"calibrated\""));
  size_t svgs = 0;
  for (size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1))
    ++svgs;
  EXPECT_EQ(svgs, 2u);  // depth and rgb
  fs::remove_all(dir);
}

TEST(SweepCommand, SameSeedSameSweepWhateverTheJobs) {
  const fs::path dir = testDir("sweep");
  ASSERT_EQ(sweep(dir / "a", "--depth 0.01 --rgb 0 --both '' --jobs 1").code, 0);
  ASSERT_EQ(sweep(dir / "b", "--depth 0.01 --rgb 0 --both '' --jobs 2").code, 0);
  Json a = Json::parse(readAll(dir / "a" / "sweep.json"));
  Json b = Json::parse(readAll(dir / "b" / "sweep.json"));
  ASSERT_TRUE(a.contains("timing"));
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_EQ(readAll(dir / "a" / "sweep.md"), readAll(dir / "b" / "sweep.md"));
  EXPECT_EQ(readAll(dir / "a" / "sensors" / "rgb0_depth0.01.yaml"),
            readAll(dir / "b" / "sensors" / "rgb0_depth0.01.yaml"));
  fs::remove_all(dir);
}

TEST(SweepCommand, BadOptionsExitTwoAndWriteNothing) {
  const fs::path dir = testDir("sweep");
  const fs::path out = dir / "sweep";
  expectInputError(sweep(out, "--depth 0,x"), "--depth: expected numbers in [0, 1]");
  expectInputError(sweep(out, "--depth 0,0.01,"), "--depth: expected numbers");
  expectInputError(sweep(out, "--depth 0.01,0.01"), "--depth: \"0.01\" given twice");
  expectInputError(sweep(out, "--rgb -0.1"), "--rgb: expected numbers");
  expectInputError(sweep(out, "--rgb 2"), "--rgb: expected numbers in [0, 1]");
  expectInputError(sweep(out, "--both 0.1"), "--both: expected rgb:depth pairs");
  expectInputError(sweep(out, "--both 0.1:x"), "--both: expected rgb:depth pairs");
  expectInputError(sweep(out, "--both 0.1:0.01,0.1:0.01"), "--both: \"0.1:0.01\" given twice");
  expectInputError(pegaso("sweep " + shellQuote(kScenario) + " --runs 2 --samples 0 --out " +
                          shellQuote(out.string())),
                   "--samples: expected a whole number");
  expectInputError(sweep(out, "--jobs 0"), "--jobs");
  expectInputError(sweep(out, "--look-again-below 1.5"), "--look-again-below");
  expectInputError(sweep(out, "--max-looks 0"), "--max-looks");
  expectInputError(sweep(out, "--max-looks 1"), "--max-looks: 1 never looks again");
  expectInputError(sweep(out, "--look-again-below 0.5 --max-looks 1"), "needs 2 or more");
  EXPECT_FALSE(fs::exists(out));
  fs::create_directories(out);
  std::ofstream(out / "keep") << "x";
  expectInputError(sweep(out, "--depth 0.01"), "is not empty");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::testing_cli
