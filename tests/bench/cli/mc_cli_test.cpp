// `pegaso mc` and `pegaso merge` as a user runs them (docs/design.md, "Monte
// Carlo"): results independent of --jobs, gates exit 3 naming the gate, a
// killed MC resumed to the uninterrupted one's results in either runs
// format, shards merged to the unsharded MC's whatever their formats,
// folders never overwritten, a damaged runs file refused, one physics MC on
// two threads.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/mc/zstd_frames.h"
#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::HasSubstr;

const std::string kPallet = std::string(PEGASO_SOURCE_DIR) + "/scenarios/express_pallet.yaml";
const std::string kSingle = std::string(PEGASO_SOURCE_DIR) + "/scenarios/single.yaml";

std::string mc(const std::string& scenario, const fs::path& out, const std::string& args) {
  return "mc " + shellQuote(scenario) + " --world model --out " + shellQuote(out.string()) + " " +
         args;
}

// The runs' lines without their "seconds" (the last key, the only one
// that varies between runs of one MC).
std::vector<std::string> runsWithoutSeconds(const fs::path& dir) {
  std::istringstream in(runsText(dir));
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    const size_t at = line.find(",\"seconds\":{");
    EXPECT_NE(at, std::string::npos) << line;
    out.push_back(line.substr(0, at));
  }
  return out;
}

// summary.json without "timing".
nlohmann::json summaryWithoutTiming(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(readAll(dir / "summary.json"));
  EXPECT_TRUE(j.contains("timing"));
  j.erase("timing");
  return j;
}

void expectOk(const Result& r) {
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "no progress bar when stderr is no terminal";
}

TEST(McCommand, JobsChangeNothingButTiming) {
  const fs::path dir = testDir("mc_jobs");
  expectOk(pegaso(mc(kPallet, dir / "one", "--runs 300 --jobs 1")));
  expectOk(pegaso(mc(kPallet, dir / "two", "--runs 300 --jobs 2")));
  const auto one = runsWithoutSeconds(dir / "one");
  EXPECT_EQ(one.size(), 300u);
  EXPECT_EQ(one, runsWithoutSeconds(dir / "two"));
  EXPECT_EQ(summaryWithoutTiming(dir / "one"), summaryWithoutTiming(dir / "two"));
  const auto params = nlohmann::json::parse(readAll(dir / "one" / "mc.json"));
  EXPECT_EQ(params["seed"], 7);
  EXPECT_EQ(params["runs"], 300);
  EXPECT_EQ(params["world"], "model");
  EXPECT_EQ(params["shard"], "1/1");
  fs::remove_all(dir);
}

TEST(McCommand, JsonPrintsTheSummary) {
  const fs::path dir = testDir("mc_json");
  const Result r = pegaso(mc(kSingle, dir, "--runs 50 --json"));
  expectOk(r);
  EXPECT_EQ(nlohmann::json::parse(r.out), nlohmann::json::parse(readAll(dir / "summary.json")));
  EXPECT_EQ(nlohmann::json::parse(r.out)["runs"], 50);
  fs::remove_all(dir);
}

TEST(McCommand, AFailedGateExitsThreeNamingItAndStillWrites) {
  const fs::path dir = testDir("mc_gate");
  // The history accuracy of express_pallet's map diagnosis is about 0.92;
  // no rate reaches 1.01.
  const Result r = pegaso(mc(kPallet, dir / "fail",
                             "--runs 100 --min-goal-rate 1.01 --min-history-accuracy 0.99 "
                             "--min-state-accuracy 0.5"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("pegaso: gate failed: goal_rate: lower bound "));
  EXPECT_THAT(r.err, HasSubstr(" < 1.01\n"));
  EXPECT_THAT(r.err, HasSubstr("pegaso: gate failed: history_accuracy: lower bound 0.9"));
  EXPECT_THAT(r.err, HasSubstr(" < 0.99\n"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("state_accuracy")));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2);
  EXPECT_THAT(r.out, HasSubstr("history accuracy 0.9"));
  EXPECT_TRUE(fs::exists(dir / "fail" / "summary.json"));
  expectOk(pegaso(mc(kPallet, dir / "pass",
                     "--runs 100 --min-goal-rate 0.5 --min-state-accuracy 0.9 "
                     "--min-history-accuracy 0.8")));
  fs::remove_all(dir);
}

// The lines of the runs file in `dir` now.
size_t lineCount(const fs::path& dir) {
  const std::string text = runsText(dir);
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

// An MC of single.yaml in `format` killed after 100 runs or more, its runs
// file then cut mid-write as if the kill had struck there, resumed: the
// uninterrupted MC's results.
void killAndResume(const std::string& format) {
  const fs::path dir = testDir("mc_resume_" + format);
  const fs::path killed = dir / "killed";
  const fs::path file = killed / (format == "zst" ? "runs.jsonl.zst" : "runs.jsonl");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(PEGASO_BIN, PEGASO_BIN, "mc", kSingle.c_str(), "--world", "model", "--runs", "20000",
          "--jobs", "2", "--out", killed.c_str(), "--runs-format", format.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (lineCount(killed) < 100) {
    ASSERT_EQ(waitpid(child, &status, WNOHANG), 0) << "the MC ended before it was killed";
    usleep(2000);
  }
  ASSERT_EQ(kill(child, SIGKILL), 0);
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "killed mid-run";
  ASSERT_FALSE(fs::exists(killed / "summary.json"));
  const size_t kept = lineCount(killed);
  ASSERT_LT(kept, 20000u);
  // As if the kill had struck in the middle of a line, or of a frame: the
  // first half of the next frame's bytes.
  const std::string next = mc::FrameCompressor().frame("{\"run\":20000}\n{\"run\":20001}\n");
  std::ofstream(file, std::ios::app | std::ios::binary)
      << (format == "zst" ? next.substr(0, next.size() / 2) : std::string("{\"run\":"));
  EXPECT_EQ(lineCount(killed), kept) << "the cut-off end is not read";

  const std::string as = " --runs-format " + format;
  expectOk(pegaso(mc(kSingle, killed, "--runs 20000 --jobs 1 --resume" + as)));
  expectOk(pegaso(mc(kSingle, dir / "whole", "--runs 20000 --jobs 2" + as)));
  EXPECT_EQ(fs::exists(killed / "runs.jsonl"), format == "jsonl");
  EXPECT_EQ(fs::exists(killed / "runs.jsonl.zst"), format == "zst");
  const auto resumed = runsWithoutSeconds(killed);
  std::set<int64_t> indices;
  for (const std::string& line : resumed)
    indices.insert(nlohmann::json::parse(line + "}")["run"].get<int64_t>());
  EXPECT_EQ(resumed.size(), 20000u);
  EXPECT_EQ(indices.size(), 20000u);
  EXPECT_EQ(*indices.rbegin(), 19999);
  EXPECT_EQ(resumed, runsWithoutSeconds(dir / "whole"));
  EXPECT_EQ(summaryWithoutTiming(killed), summaryWithoutTiming(dir / "whole"));
  fs::remove_all(dir);
}

TEST(McCommand, AKilledMcResumesToTheUninterruptedResults) { killAndResume("zst"); }

TEST(McCommand, AKilledMcOfPlainLinesResumesToTheUninterruptedResults) { killAndResume("jsonl"); }

TEST(McCommand, ShardsMergeToTheUnshardedMc) {
  const fs::path dir = testDir("mc_shards");
  expectOk(pegaso(mc(kPallet, dir / "all", "--runs 90 --jobs 2")));
  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const fs::path shard = dir / ("shard" + std::to_string(k));
    // Shard 2's runs are plain lines: merge reads either format.
    expectOk(pegaso(mc(
        kPallet, shard,
        "--runs 90 --shard " + std::to_string(k) + "/3" + (k == 2 ? " --runs-format jsonl" : ""))));
    for (const std::string& line : runsWithoutSeconds(shard))
      EXPECT_EQ(nlohmann::json::parse(line + "}")["run"].get<int>() % 3, k - 1);
    shards = shellQuote(shard.string()) + " " + shards;  // any order
  }
  expectOk(pegaso("merge " + shellQuote((dir / "merged").string()) + " " + shards));
  EXPECT_EQ(runsWithoutSeconds(dir / "merged"), runsWithoutSeconds(dir / "all"));
  EXPECT_EQ(summaryWithoutTiming(dir / "merged"), summaryWithoutTiming(dir / "all"));
  EXPECT_EQ(readAll(dir / "merged" / "mc.json"), readAll(dir / "all" / "mc.json"));
  EXPECT_TRUE(fs::exists(dir / "merged" / "runs.jsonl.zst"));
  EXPECT_FALSE(fs::exists(dir / "merged" / "runs.jsonl"));
  expectOk(
      pegaso("merge --runs-format jsonl " + shellQuote((dir / "plain").string()) + " " + shards));
  EXPECT_EQ(readAll(dir / "plain" / "runs.jsonl"), runsText(dir / "merged"));
  // OUT is never overwritten; a missing shard is refused.
  expectInputError(pegaso("merge " + shellQuote((dir / "merged").string()) + " " + shards),
                   "OUT already holds the runs of a Monte Carlo");
  expectInputError(pegaso("merge " + shellQuote((dir / "part").string()) + " " +
                          shellQuote((dir / "shard1").string())),
                   "shard 2/3 is missing");
  EXPECT_FALSE(fs::exists(dir / "part" / "runs.jsonl.zst"));
  fs::remove_all(dir);
}

TEST(McCommand, RefusesToOverwriteOrToResumeAnotherMc) {
  const fs::path dir = testDir("mc_refuse");
  expectOk(pegaso(mc(kSingle, dir, "--runs 5")));
  const std::string runs = readAll(dir / "runs.jsonl.zst");
  expectInputError(pegaso(mc(kSingle, dir, "--runs 5")),
                   "already holds the runs of a Monte Carlo; continue it with --resume");
  expectInputError(pegaso(mc(kSingle, dir, "--runs 5 --seed 8 --resume")),
                   "holds another Monte Carlo (seed 1, not 8 as asked)");
  expectInputError(pegaso(mc(kPallet, dir, "--runs 5 --resume")), "holds another Monte Carlo");
  expectInputError(pegaso(mc(kSingle, dir, "--runs 5 --resume --runs-format jsonl")),
                   "runs.jsonl.zst: the folder's runs are in the other format; resume with "
                   "--runs-format zst");
  EXPECT_EQ(readAll(dir / "runs.jsonl.zst"), runs);
  expectOk(pegaso(mc(kSingle, dir, "--runs 5 --resume")));  // complete: nothing to run
  EXPECT_EQ(readAll(dir / "runs.jsonl.zst"), runs);
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  fs::remove_all(dir);
}

TEST(McCommand, ADamagedRunsFileIsOneLineNamingItAndChangesNothing) {
  const fs::path dir = testDir("mc_damaged");
  expectOk(pegaso(mc(kSingle, dir, "--runs 5")));
  std::string bytes = readAll(dir / "runs.jsonl.zst");
  bytes[bytes.size() / 2] ^= 0x5a;
  std::ofstream(dir / "runs.jsonl.zst", std::ios::binary) << bytes;
  const std::string file = (dir / "runs.jsonl.zst").string();
  expectInputError(pegaso(mc(kSingle, dir, "--runs 5 --resume")), file + ": frame 1 (byte 0): ");
  expectInputError(pegaso(mc(kSingle, dir, "--runs 5 --resume")), "; the file is damaged");
  expectInputError(
      pegaso("merge " + shellQuote((dir / "merged").string()) + " " + shellQuote(dir.string())),
      file + ": frame 1 (byte 0): ");
  EXPECT_EQ(readAll(dir / "runs.jsonl.zst"), bytes);
  EXPECT_TRUE(fs::exists(dir / "summary.json")) << "the folder is as it was";
  EXPECT_FALSE(fs::exists(dir / "merged" / "runs.jsonl.zst"));
  fs::remove_all(dir);
}

TEST(McCommand, BadOptionsAreOneLineAndWriteNothing) {
  const fs::path dir = testDir("mc_bad");
  const fs::path out = dir / "out";
  const std::pair<std::string, std::string> cases[] = {
      {"--runs 0", "--runs: expected a whole number in [1, 1000000000]"},
      {"--runs 1e3", "--runs: expected a whole number"},
      {"--runs 5 --jobs 0", "--jobs: expected a whole number in [1, 256]"},
      {"--runs 5 --shard 4/3", "--shard: expected K/N with 1 <= K <= N"},
      {"--runs 5 --seed -1", "--seed: expected a decimal integer"},
      {"--runs 5 --min-goal-rate nan", "--min-goal-rate: expected a finite number"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    expectInputError(pegaso(mc(kSingle, out, args)), message);
    EXPECT_FALSE(fs::exists(out));
  }
  expectInputError(pegaso("mc " + shellQuote(kSingle) + " --out " + shellQuote(out.string())),
                   "--runs is required");
  expectInputError(pegaso(mc(kSingle, out, "--runs 5 --world dream")), "--world");
  fs::remove_all(dir);
}

TEST(McCommand, PhysicsRunsAreTheSameOnTwoThreads) {
  const fs::path dir = testDir("mc_physics");
  const auto physics = [&](const fs::path& out, const std::string& args) {
    return "mc " + shellQuote(kPallet) + " --world physics --runs 4 --out " +
           shellQuote(out.string()) + " " + args;
  };
  expectOk(pegaso(physics(dir / "two", "--jobs 2")));
  expectOk(pegaso(physics(dir / "one", "--jobs 1 --shard 2/2")));
  const auto two = runsWithoutSeconds(dir / "two");
  const auto one = runsWithoutSeconds(dir / "one");
  ASSERT_EQ(two.size(), 4u);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0], two[1]);
  EXPECT_EQ(one[1], two[3]);
  for (const std::string& line : two) {
    const auto r = nlohmann::json::parse(line + "}");
    EXPECT_TRUE(r["sim_fault"].is_null()) << r["sim_fault"];
    EXPECT_FALSE(r["tasks"].empty());
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::testing_cli
