// `pegaso mc … --junit FILE` and `pegaso merge … --junit FILE` as CI runs
// them (docs/design.md, "Monte Carlo"): a JUnit report valid against the
// schema Jenkins and GitLab accept, whether the gates pass or one fails,
// its figures those of summary.json; a --junit that cannot be written
// refused before anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "bench/mc/interval.h"
#include "tests/bench/cli/cli_runner.h"
#include "tests/bench/report/junit_xml.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::HasSubstr;
using namespace testing_junit;  // NOLINT: the JUnit helpers, all of them

const std::string kPallet = std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml";

std::string mc(const fs::path& out, const fs::path& junit, const std::string& args) {
  return "mc " + shellQuote(kPallet) + " --world model --runs 200 --out " +
         shellQuote(out.string()) + " --junit " + shellQuote(junit.string()) + " " + args;
}

// "goal_rate 0.9950 [0.9722, 0.9991]": the figure and interval of summary.json.
std::string figure(const fs::path& dir, const std::string& name) {
  const auto j = nlohmann::json::parse(readAll(dir / "summary.json"));
  return name + " " + mc::toText(mc::intervalFromJson(nlohmann::ordered_json(j[name])));
}

std::string attribute(const fs::path& file, const std::string& path) {
  return xpath(file, "string(" + path + ")");
}

TEST(McJunitCommand, PassingGatesAreTestsThatPass) {
  const fs::path dir = testDir("junit_pass");
  const fs::path junit = dir / "reports" / "gates.xml";  // its folder made
  const Result r = pegaso(mc(dir / "mc", junit,
                             "--min-state-accuracy 0.9 --min-history-accuracy 0.8 "
                             "--min-goal-rate 0.5"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  expectValid(junit);
  expectXpaths(junit, {{"string(/testsuites/testsuite/@tests)", "3"},
                       {"string(/testsuites/testsuite/@failures)", "0"},
                       {"string(/testsuites/@failures)", "0"},
                       {"count(//failure | //error)", "0"}});
  for (const char* name : {"state_accuracy", "history_accuracy", "goal_rate"})
    EXPECT_THAT(attribute(junit, std::string("//testcase[@name='") + name + "']/system-out"),
                HasSubstr(figure(dir / "mc", name) + " (95% Wilson interval, n = "));
  EXPECT_THAT(attribute(junit, "//testcase[@name='goal_rate']/system-out"),
              HasSubstr(">= threshold 0.5 (--min-goal-rate): passed"));
  expectProperties(junit, {{"scenario", "express_pallet"},
                           {"world", "model"},
                           {"seed", "7"},
                           {"runs", "200"},
                           {"shard", "1/1"}});
  EXPECT_FALSE(fs::exists(dir / "reports" / "gates.xml.tmp"));
  fs::remove_all(dir);
}

TEST(McJunitCommand, AFailedGateIsAFailureAndTheOthersPass) {
  const fs::path dir = testDir("junit_fail");
  const fs::path junit = dir / "gates.xml";
  // No rate reaches 1.01.
  const Result r = pegaso(mc(dir / "mc", junit,
                             "--min-state-accuracy 0.5 --min-goal-rate 1.01 "
                             "--min-history-accuracy 0.5"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("pegaso: gate failed: goal_rate: lower bound "));
  expectValid(junit);
  for (const std::string suite : {"/testsuites", "/testsuites/testsuite"})
    expectXpaths(junit, {{"string(" + suite + "/@tests)", "3"},
                         {"string(" + suite + "/@failures)", "1"},
                         {"string(" + suite + "/@errors)", "0"}});
  expectXpaths(junit, {{"count(//testcase[@name='goal_rate']/failure[@type='gate'])", "1"},
                       {"count(//testcase[@name='state_accuracy']/failure)", "0"},
                       {"count(//testcase[@name='history_accuracy']/failure)", "0"}});
  const std::string message = attribute(junit, "//testcase[@name='goal_rate']/failure/@message");
  EXPECT_THAT(message, HasSubstr(figure(dir / "mc", "goal_rate") + " (95% Wilson interval"));
  EXPECT_THAT(message, HasSubstr(" < threshold 1.01 (--min-goal-rate)"));
  // The time of the suite is the MC's wall time.
  const auto j = nlohmann::json::parse(readAll(dir / "mc" / "summary.json"));
  EXPECT_NEAR(std::stod(attribute(junit, "/testsuites/testsuite/@time")),
              j["timing"]["wall_seconds"].get<double>(), 0.0006);
  fs::remove_all(dir);
}

TEST(McJunitCommand, WithoutGatesTheHeadlineFiguresPass) {
  const fs::path dir = testDir("junit_none");
  const fs::path junit = dir / "figures.xml";
  const Result r = pegaso(mc(dir / "mc", junit, ""));
  EXPECT_EQ(r.code, 0) << r.err;
  expectValid(junit);
  EXPECT_EQ(xpath(junit, "count(//testcase)"), "3");
  EXPECT_EQ(xpath(junit, "count(//failure)"), "0");
  EXPECT_THAT(attribute(junit, "//testcase[@name='history_accuracy']/system-out"),
              HasSubstr(figure(dir / "mc", "history_accuracy")));
  fs::remove_all(dir);
}

TEST(McJunitCommand, MergeWritesTheReportOfTheWholeMc) {
  const fs::path dir = testDir("junit_merge");
  std::string shards;
  for (const char* k : {"1", "2"}) {
    const fs::path shard = dir / (std::string("shard") + k);
    const Result r = pegaso(
        mc(shard, dir / (std::string("shard") + k + ".xml"), std::string("--shard ") + k + "/2"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(
        attribute(dir / (std::string("shard") + k + ".xml"), "//property[@name='shard']/@value"),
        std::string(k) + "/2");
    shards += " " + shellQuote(shard.string());
  }
  const fs::path junit = dir / "merged.xml";
  // A merge that stops early leaves no report, not even one of before.
  std::ofstream(junit) << "stale";
  expectInputError(
      pegaso("merge " + shellQuote((dir / "part").string()) + " " +
             shellQuote((dir / "shard1").string()) + " --junit " + shellQuote(junit.string())),
      "shard 2/2 is missing");
  EXPECT_FALSE(fs::exists(junit));
  const Result r = pegaso("merge " + shellQuote((dir / "merged").string()) + shards +
                          " --min-goal-rate 1.01 --junit " + shellQuote(junit.string()));
  EXPECT_EQ(r.code, 3) << r.err;
  expectValid(junit);
  EXPECT_EQ(attribute(junit, "//property[@name='shard']/@value"), "1/1");
  EXPECT_EQ(attribute(junit, "//property[@name='runs']/@value"), "200");
  EXPECT_EQ(xpath(junit, "count(//testcase[@name='goal_rate']/failure)"), "1");
  EXPECT_THAT(attribute(junit, "//failure/@message"),
              HasSubstr(figure(dir / "merged", "goal_rate") + " (95% Wilson interval, n = 200)"));
  fs::remove_all(dir);
}

TEST(McJunitCommand, AJunitThatCannotBeWrittenIsRefusedBeforeTheRuns) {
  const fs::path dir = testDir("junit_bad");
  std::ofstream(dir / "plain") << "not a folder";
  fs::create_directories(dir / "folder");
  const std::pair<fs::path, std::string> bad[] = {
      {dir / "plain" / "gates.xml", (dir / "plain").string() + " exists and is not a folder"},
      {dir / "folder", "expected a file name, got \"" + (dir / "folder").string() + "\""}};
  for (const auto& [file, why] : bad) {
    const Result r = pegaso(mc(dir / "mc", file, "--min-goal-rate 0.5"));
    expectInputError(r, "--junit: " + why);
    EXPECT_FALSE(fs::exists(dir / "mc")) << "nothing run, nothing written";
  }
  EXPECT_EQ(readAll(dir / "plain"), "not a folder");
  EXPECT_TRUE(fs::is_empty(dir / "folder"));
  EXPECT_FALSE(fs::exists(dir / "folder.tmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::testing_cli
