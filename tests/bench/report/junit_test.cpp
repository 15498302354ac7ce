// The JUnit XML report of the Monte Carlo's gates from hand-made records:
// valid against the JUnit schema with gates passed and failed and with none,
// the counts right, each message with its figure, interval and threshold,
// and every text escaped.
#include "bench/report/junit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/mc/summary.h"
#include "reasoning/text.h"
#include "tests/bench/report/junit_xml.h"

namespace pegaso::report {
namespace {

using ::testing::HasSubstr;
using testing_junit::expectProperties;
using testing_junit::expectValid;
using testing_junit::expectXpaths;
using testing_junit::xpath;
namespace fs = std::filesystem;

// 200 runs: the goal reached in 9 of 10, one task each, its state always
// right, its history in 4 of 5.
nlohmann::ordered_json summary(const std::string& scenario, int64_t runs = 200) {
  mc::Summary s;
  for (int64_t i = 0; i < runs; ++i) {
    mc::RunRecord r;
    r.run = i;
    r.goal_reached = r.goal_true = i % 10 != 0;
    r.stop_reason = r.goal_reached ? "goal" : "no_task";
    mc::TaskResult t;
    t.task = "stack";
    t.state_correct = true;
    t.history_correct = i % 5 != 0;
    r.tasks.push_back(t);
    s.add(r);
  }
  mc::McParams p;
  p.scenario = scenario;
  p.file = "scenarios/" + scenario + ".yaml";
  p.seed = 18446744073709551615ull;
  p.runs = runs;
  p.world = "model";
  return s.toJson(p, mc::Timing{12.3456, 16.2, 2});
}

// The report written to a file of the test's own.
fs::path written(const std::string& xml) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path file =
      fs::path(::testing::TempDir()) / ("pegaso_junit_" + std::string(info->name()) + ".xml");
  std::ofstream(file, std::ios::binary) << xml;
  return file;
}

std::string figureText(const nlohmann::ordered_json& j, const std::string& name) {
  return name + " " + mc::toText(mc::intervalFromJson(j[name]));
}

TEST(McJunit, AFailedGateHasAFailureAndThePassedOnesNone) {
  const auto j = summary("express_pallet");
  const fs::path file = written(
      mcJunitXml(j, {{"state_accuracy", 0.95}, {"history_accuracy", 0.7}, {"goal_rate", 0.99}}));
  expectValid(file);
  expectXpaths(file, {{"count(/testsuites/testsuite)", "1"},
                      {"count(//testcase)", "3"},
                      {"count(//testcase/failure)", "1"},
                      {"count(//testcase[@name='goal_rate']/failure[@type='gate'])", "1"},
                      {"count(//testcase[@name!='goal_rate']/failure)", "0"},
                      {"count(//error | //skipped)", "0"},
                      {"string(/testsuites/testsuite/@skipped)", "0"},
                      // The order of the gates as given.
                      {"string(//testcase[1]/@name)", "state_accuracy"},
                      {"string(//testcase[3]/@name)", "goal_rate"}});
  for (const std::string suite : {"/testsuites", "/testsuites/testsuite"})
    expectXpaths(file, {{"string(" + suite + "/@tests)", "3"},
                        {"string(" + suite + "/@failures)", "1"},
                        {"string(" + suite + "/@errors)", "0"},
                        {"string(" + suite + "/@time)", "12.346"}});

  const mc::Interval goal = mc::intervalFromJson(j["goal_rate"]);
  ASSERT_LT(goal.lo, 0.99);
  const std::string message = xpath(file, "string(//failure/@message)");
  EXPECT_THAT(message, HasSubstr(figureText(j, "goal_rate") + " (95% Wilson interval, n = 200)"));
  EXPECT_THAT(message, HasSubstr("lower bound " + significant(goal.lo, 6) +
                                 " < threshold 0.99 (--min-goal-rate)"));
  EXPECT_THAT(xpath(file, "string(//failure)"), HasSubstr("gate failed: " + message));
  const std::string passed = xpath(file, "string(//testcase[@name='history_accuracy']/system-out)");
  EXPECT_THAT(passed, HasSubstr(figureText(j, "history_accuracy")));
  EXPECT_THAT(passed, HasSubstr(" >= threshold 0.7 (--min-history-accuracy): passed"));
}

TEST(McJunit, WithoutGatesEachHeadlineFigurePasses) {
  const auto j = summary("express_pallet");
  const fs::path file = written(mcJunitXml(j, {}));
  expectValid(file);
  EXPECT_EQ(xpath(file, "string(/testsuites/testsuite/@tests)"), "3");
  EXPECT_EQ(xpath(file, "string(/testsuites/testsuite/@failures)"), "0");
  EXPECT_EQ(xpath(file, "count(//failure)"), "0");
  int i = 1;
  for (const char* name : {"goal_rate", "state_accuracy", "history_accuracy"}) {
    const std::string at = "//testcase[" + std::to_string(i++) + "]";
    EXPECT_EQ(xpath(file, "string(" + at + "/@name)"), name);
    EXPECT_THAT(xpath(file, "string(" + at + "/system-out)"), HasSubstr(figureText(j, name)));
  }
  EXPECT_EQ(xpath(file, "string(//testcase[1]/@classname)"), "pegaso.mc.express_pallet.model");
}

TEST(McJunit, TheMcsParametersAreProperties) {
  const fs::path file = written(mcJunitXml(summary("express_pallet"), {}));
  expectProperties(file, {{"scenario", "express_pallet"},
                          {"file", "scenarios/express_pallet.yaml"},
                          {"world", "model"},
                          {"seed", "18446744073709551615"},
                          {"runs", "200"},
                          {"shard", "1/1"}});
}

TEST(McJunit, AGateOnAFigureOfNoTrialsFails) {
  const auto j = summary("express_pallet", 0);
  const fs::path file = written(mcJunitXml(j, {{"state_accuracy", 0.5}}));
  expectValid(file);
  EXPECT_EQ(xpath(file, "string(/testsuites/testsuite/@failures)"), "1");
  EXPECT_THAT(xpath(file, "string(//failure/@message)"),
              HasSubstr("state_accuracy - (none) (95% Wilson interval, n = 0): lower bound 0 <"));
}

TEST(McJunit, EveryTextIsEscaped) {
  const std::string hostile = "a<b & \"c\" 'd' ]]> \x01\te\nf";
  const fs::path file = written(mcJunitXml(summary(hostile), {{"goal_rate", 0.5}}));
  expectValid(file);
  // Read back as written, the control character aside.
  EXPECT_EQ(xpath(file, "string(//property[@name='scenario']/@value)"),
            "a<b & \"c\" 'd' ]]> \xEF\xBF\xBD\te\nf");
}

}  // namespace
}  // namespace pegaso::report
