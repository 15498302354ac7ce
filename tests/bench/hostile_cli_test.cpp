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

#include "tests/bench/cli_runner.h"

namespace pegaso {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing_cli::pegaso;
using testing_cli::Result;
using testing_cli::shellQuote;

const std::string kScenario = std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml";
const std::string kPick = "goTo(p3); grasp(p3); moveTo(p3,l3)";

// Exit 2, one line on stderr starting "pegaso: " and containing `what`,
// nothing on stdout.
void expectRejected(const Result& r, const std::string& what) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, StartsWith("pegaso: "));
  EXPECT_THAT(r.err, HasSubstr(what));
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

std::string ep(const std::string& args) {
  return "ep " + shellQuote(kScenario) + " --plan " + shellQuote(kPick) + " " + args;
}

TEST(UsageErrors, AreOneLineInTheProjectsVoice) {
  expectRejected(pegaso("check"), "check: SCENARIO is required");
  expectRejected(pegaso("ep " + shellQuote(kScenario)), "ep: --plan is required");
  expectRejected(pegaso(""), "pegaso --help");
  expectRejected(pegaso("frobnicate"), "subcommand");
  expectRejected(pegaso("check " + shellQuote(kScenario) + " --no-such-flag"), "--no-such-flag");
  expectRejected(pegaso("diagnose " + shellQuote(kScenario) +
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
    fs::path out = testing_cli::testDir("seed") / "out";
    expectRejected(pegaso("run " + shellQuote(kScenario) + " --seed " + shellQuote(seed) +
                          " --out " + shellQuote(out.string())),
                   "--seed: expected a decimal integer in [0, 18446744073709551615]");
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(out.parent_path());
  }
  expectRejected(pegaso("perceive " + shellQuote(kScenario) + " --seed -5"), "--seed");
  expectRejected(pegaso("exec " + shellQuote(kScenario) + " --plan 'goTo(p3)' --seed x"), "--seed");
}

TEST(SeedErrors, TheLargestSeedIsAccepted) {
  // Parsing takes every digit: 2^64 - 1 reaches the run (here its output
  // folder is refused, after the seed was read).
  Result r =
      pegaso("run " + shellQuote(kScenario) + " --seed 18446744073709551615 --out /dev/null");
  expectRejected(r, "--out: /dev/null exists and is not a folder");
}

TEST(PlanErrors, APlanIsOneLine) {
  Result r = pegaso("ep " + shellQuote(kScenario) + " --plan " +
                    shellQuote("goTo(p3);\ngrasp(p3)\nmoveTo(p3,l3)"));
  expectRejected(r, "--plan: a line break at character 10");
  expectRejected(pegaso("diagnose " + shellQuote(kScenario) + " --plan " +
                        shellQuote("goTo(p3)\n") + " --observed '{}'"),
                 "--plan: a line break");
}

TEST(JsonErrors, SayWhereWithoutTheParsersWords) {
  Result goal = pegaso(ep("--goal '{\"towers\": '"));
  expectRejected(goal, "--goal: not JSON (a syntax error at character");
  EXPECT_THAT(goal.err, ::testing::Not(HasSubstr("json.exception")));
  Result seen =
      pegaso("diagnose " + shellQuote(kScenario) + " --plan 'goTo(p3)' --observed '{bad'");
  expectRejected(seen, "--observed: not JSON (a syntax error at character 2)");
  EXPECT_THAT(seen.err, ::testing::Not(HasSubstr("json.exception")));
  // JSON whose number no double holds.
  Result huge = pegaso(ep("--goal '{\"towers\": {\"l3\": [\"p3\"]}, \"x\": 3E3888}'"));
  expectRejected(huge, "--goal: not JSON a state can hold (a number out of range)");
}

TEST(GoalErrors, AFormulaPastTheEvaluationBudgetIsTheGoalsFault) {
  std::string f;
  for (int i = 0; i < 10; ++i) f += "forall x" + std::to_string(i) + " in Place: ";
  expectRejected(pegaso(ep("--goal " + shellQuote(f + "true"))),
                 "--goal: column 1: evaluation budget exceeded");
}

TEST(GoalStates, PassTheChecksOfAState) {
  expectRejected(pegaso(ep("--goal '{\"towers\": {\"l3\": [\"p3\",\"p3\"]}}'")),
                 "--goal: payload 'p3' appears twice");
  expectRejected(pegaso(ep("--goal '{\"towers\": {\"l3\": [\"p3\"]}, \"holding\": \"p3\"}'")),
                 "--goal: payload 'p3' appears twice");
  expectRejected(pegaso(ep("--goal '{\"towers\": {\"l9\": [\"p3\"]}}'")), "'l9' is not a landmark");
  expectRejected(pegaso(ep("--goal '{\"towers\": {\"l3\": [\"p9\"]}}'")), "'p9' is not a payload");
  expectRejected(pegaso(ep("--goal '{\"holding\": \"l3\"}'")), "'l3' is not a payload");
  expectRejected(pegaso(ep("--goal '{\"towers\": {\"l3\": []}}'")), "the tower on 'l3' is empty");
  expectRejected(pegaso(ep("--goal '{\"ee\": \"ground\"}'")), "ee 'ground'");
  expectRejected(pegaso(ep("--goal '{}'")), "at least one payload");
  expectRejected(pegaso(ep("--goal '{\"colour\": 1}'")), "unknown key 'colour'");
  expectRejected(pegaso(ep("--goal ' '")), "--goal: empty");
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
  fs::path dir = testing_cli::testDir("out");
  fs::path file = dir / "a_file";
  std::ofstream(file) << "keep";
  for (const auto& [out, what] : std::vector<std::pair<std::string, std::string>>{
           {file.string(), "exists and is not a folder"},
           {"/dev/null", "/dev/null exists and is not a folder"},
           {(file / "sub").string(), file.string() + " is not a folder"},
           {(file / "sub" / "deeper").string(), file.string() + " is not a folder"}}) {
    SCOPED_TRACE(out);
    expectRejected(pegaso("run " + shellQuote(kScenario) + " --out " + shellQuote(out)), "--out: ");
    expectRejected(pegaso("run " + shellQuote(kScenario) + " --out " + shellQuote(out)), what);
    expectRejected(
        pegaso("exec " + shellQuote(kScenario) + " --plan 'goTo(p3)' --out " + shellQuote(out)),
        what);
    expectRejected(pegaso("perceive " + shellQuote(kScenario) + " --out " + shellQuote(out)), what);
  }
  EXPECT_EQ(testing_cli::readAll(file), "keep");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

// A scenario whose name would lead out of out/ is refused by every command,
// and run writes nothing, neither in out/ nor beside it.
TEST(OutputFolders, NoNameLeadsOutOfTheOutputFolder) {
  const std::string data = std::string(PEGASO_SOURCE_DIR) + "/tests/bench/scenario/data/";
  fs::path dir = testing_cli::testDir("name");
  for (const char* bad : {"name_escapes", "name_dot", "name_absolute"}) {
    SCOPED_TRACE(bad);
    const std::string file = data + bad + ".yaml";
    expectRejected(pegaso("check " + shellQuote(file)), "is not a scenario name");
    expectRejected(pegaso("run " + shellQuote(file), dir), "is not a scenario name");
  }
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_FALSE(fs::exists("/tmp/escaped"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso
