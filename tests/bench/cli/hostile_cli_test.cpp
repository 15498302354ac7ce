// Hostile input to `pegaso`, as a user types it: usage errors, seeds that
// are not decimal integers, plans across lines, bad JSON and goal states,
// output folders that cannot be written and names that would lead out of
// them. Each exits 2 with one line on stderr starting "pegaso: ", prints
// nothing and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::HasSubstr;

const std::string kScenario = std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml";
const std::string kPick = "goTo(p3); grasp(p3); moveTo(p3,l3)";

std::string ep(const std::string& args) {
  return "ep " + shellQuote(kScenario) + " --plan " + shellQuote(kPick) + " " + args;
}

TEST(UsageErrors, AreOneLineInTheProjectsVoice) {
  expectInputError(pegaso("check"), "check: SCENARIO is required");
  expectInputError(pegaso("ep " + shellQuote(kScenario)), "ep: --plan is required");
  expectInputError(pegaso(""), "pegaso --help");
  expectInputError(pegaso("frobnicate"), "subcommand");
  expectInputError(pegaso("check " + shellQuote(kScenario) + " --no-such-flag"), "--no-such-flag");
  expectInputError(pegaso("diagnose " + shellQuote(kScenario) +
                          " --plan 'goTo(p3)' --observed x "
                          "--alternatives 99"),
                   "--alternatives");
  // --help still prints the help, and exits 0.
  Result help = pegaso("check --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_THAT(help.out, HasSubstr("SCENARIO"));
}

TEST(SeedErrors, OnlyDigitsWithinSixtyFourBits) {
  for (const char* seed : {"-1", "99999999999999999999999", "18446744073709551616", "", " 7", "+7",
                           "0x10", "7.0", "1e3", "7 "}) {
    SCOPED_TRACE(seed);
    fs::path out = testDir("seed") / "out";
    expectInputError(pegaso("run " + shellQuote(kScenario) + " --seed " + shellQuote(seed) +
                            " --out " + shellQuote(out.string())),
                     "--seed: expected a decimal integer in [0, 18446744073709551615]");
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(out.parent_path());
  }
  expectInputError(pegaso("perceive " + shellQuote(kScenario) + " --seed -5"), "--seed");
  expectInputError(pegaso("exec " + shellQuote(kScenario) + " --plan 'goTo(p3)' --seed x"),
                   "--seed");
}

TEST(SeedErrors, TheLargestSeedIsAccepted) {
  // Parsing takes every digit: 2^64 - 1 reaches the run (here its output
  // folder is refused, after the seed was read).
  Result r =
      pegaso("run " + shellQuote(kScenario) + " --seed 18446744073709551615 --out /dev/null");
  expectInputError(r, "--out: /dev/null exists and is not a folder");
}

TEST(PlanErrors, APlanIsOneLine) {
  Result r = pegaso("ep " + shellQuote(kScenario) + " --plan " +
                    shellQuote("goTo(p3);\ngrasp(p3)\nmoveTo(p3,l3)"));
  expectInputError(r, "--plan: a line break at character 10");
  expectInputError(pegaso("diagnose " + shellQuote(kScenario) + " --plan " +
                          shellQuote("goTo(p3)\n") + " --observed '{}'"),
                   "--plan: a line break");
}

TEST(JsonErrors, SayWhereWithoutTheParsersWords) {
  Result goal = pegaso(ep("--goal '{\"towers\": '"));
  expectInputError(goal, "--goal: not JSON (a syntax error at character");
  EXPECT_THAT(goal.err, ::testing::Not(HasSubstr("json.exception")));
  Result seen =
      pegaso("diagnose " + shellQuote(kScenario) + " --plan 'goTo(p3)' --observed '{bad'");
  expectInputError(seen, "--observed: not JSON (a syntax error at character 2)");
  EXPECT_THAT(seen.err, ::testing::Not(HasSubstr("json.exception")));
  // JSON whose number no double holds.
  Result huge = pegaso(ep("--goal '{\"towers\": {\"l3\": [\"p3\"]}, \"x\": 3E3888}'"));
  expectInputError(huge, "--goal: not JSON a state can hold (a number out of range)");
}

TEST(GoalErrors, AFormulaPastTheEvaluationBudgetIsTheGoalsFault) {
  std::string f;
  for (int i = 0; i < 10; ++i) f += "forall x" + std::to_string(i) + " in Place: ";
  expectInputError(pegaso(ep("--goal " + shellQuote(f + "true"))),
                   "--goal: column 1: evaluation budget exceeded");
}

TEST(GoalStates, PassTheChecksOfAState) {
  expectInputError(pegaso(ep("--goal '{\"towers\": {\"l3\": [\"p3\",\"p3\"]}}'")),
                   "--goal: payload 'p3' appears twice");
  expectInputError(pegaso(ep("--goal '{\"towers\": {\"l3\": [\"p3\"]}, \"holding\": \"p3\"}'")),
                   "--goal: payload 'p3' appears twice");
  expectInputError(pegaso(ep("--goal '{\"towers\": {\"l9\": [\"p3\"]}}'")),
                   "'l9' is not a landmark");
  expectInputError(pegaso(ep("--goal '{\"towers\": {\"l3\": [\"p9\"]}}'")),
                   "'p9' is not a payload");
  expectInputError(pegaso(ep("--goal '{\"holding\": \"l3\"}'")), "'l3' is not a payload");
  expectInputError(pegaso(ep("--goal '{\"towers\": {\"l3\": []}}'")), "the tower on 'l3' is empty");
  expectInputError(pegaso(ep("--goal '{\"ee\": \"ground\"}'")), "ee 'ground'");
  expectInputError(pegaso(ep("--goal '{}'")), "at least one payload");
  expectInputError(pegaso(ep("--goal '{\"colour\": 1}'")), "unknown key 'colour'");
  expectInputError(pegaso(ep("--goal ' '")), "--goal: empty");
}

TEST(GoalStates, HoldingIsPartOfTheGoal) {
  // After goTo(p3); grasp(p3), p3 is held with P 0.95 * 0.9; a goal of
  // holding p3 gets that EP, and says so.
  Result r = pegaso("ep " + shellQuote(kScenario) +
                    " --plan 'goTo(p3); grasp(p3)' --json --goal '{\"holding\": \"p3\"}'");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["goal"], "holding(p3)");
  EXPECT_NEAR(j["ep"].get<double>(), 0.95 * 0.9, 1e-12);
  Result other = pegaso("ep " + shellQuote(kScenario) +
                        " --plan 'goTo(p3); grasp(p3)' --json --goal '{\"holding\": \"p6\"}'");
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_EQ(nlohmann::json::parse(other.out)["ep"].get<double>(), 0.0);
}

// Each unwritable --out is refused before the run, and nothing is written.
TEST(OutputFolders, AnUnwritableOutIsRefusedBeforeTheRun) {
  fs::path dir = testDir("out");
  fs::path file = dir / "a_file";
  std::ofstream(file) << "keep";
  for (const auto& [out, what] : std::vector<std::pair<std::string, std::string>>{
           {file.string(), "exists and is not a folder"},
           {"/dev/null", "/dev/null exists and is not a folder"},
           {(file / "sub").string(), file.string() + " is not a folder"},
           {(file / "sub" / "deeper").string(), file.string() + " is not a folder"}}) {
    SCOPED_TRACE(out);
    expectInputError(pegaso("run " + shellQuote(kScenario) + " --out " + shellQuote(out)),
                     "--out: ");
    expectInputError(pegaso("run " + shellQuote(kScenario) + " --out " + shellQuote(out)), what);
    expectInputError(
        pegaso("exec " + shellQuote(kScenario) + " --plan 'goTo(p3)' --out " + shellQuote(out)),
        what);
    expectInputError(pegaso("perceive " + shellQuote(kScenario) + " --out " + shellQuote(out)),
                     what);
  }
  EXPECT_EQ(readAll(file), "keep");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

// A scenario whose name would lead out of out/ is refused by every command,
// and run writes nothing, neither in out/ nor beside it.
TEST(OutputFolders, NoNameLeadsOutOfTheOutputFolder) {
  const std::string data = std::string(PEGASO_SOURCE_DIR) + "/tests/bench/scenario/data/";
  fs::path dir = testDir("name");
  for (const char* bad : {"name_escapes", "name_dot", "name_absolute"}) {
    SCOPED_TRACE(bad);
    const std::string file = data + bad + ".yaml";
    expectInputError(pegaso("check " + shellQuote(file)), "is not a scenario name");
    expectInputError(pegaso("run " + shellQuote(file), dir), "is not a scenario name");
  }
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_FALSE(fs::exists("/tmp/escaped"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::testing_cli
