// An MC's folder: results are never overwritten, a resumed folder must hold
// the same MC, a half-written last line is cut off, records must be the
// shard's indices in order; merging needs every shard of one MC, complete.
#include "bench/mc/store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bench/mc/json_io.h"
#include "bench/mc/merge.h"
#include "reasoning/error.h"
#include "tests/bench/mc/fake_worlds.h"

namespace pegaso::mc {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) /
                     ("pegaso_mc_store_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

McParams params(Shard shard = {}) {
  return {"express_pallet", "x.yaml", "fnv1a64:0123456789abcdef", 7, 6, "model", shard};
}

std::string line(int64_t run) {
  RunRecord r;
  r.run = run;
  r.stop_reason = "goal";
  return toJsonLine(r);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckFolder, RefusesRunsWithoutResume) {
  const fs::path d = freshDir("refuse");
  checkFolder(d, params(), false);  // empty: fine
  write(d / "runs.jsonl", line(0) + "\n");
  EXPECT_THAT(errorOf([&] { checkFolder(d, params(), false); }),
              HasSubstr("already holds the runs of a Monte Carlo; continue it with --resume"));
  EXPECT_THAT(errorOf([&] { checkFolder(d, params(), true); }), HasSubstr("without mc.json"));
  fs::remove_all(d);
}

TEST(CheckFolder, ResumeNeedsTheSameMc) {
  const fs::path d = freshDir("resume");
  write(d / "mc.json", toJson(params()).dump());
  checkFolder(d, params(), true);
  McParams other = params();
  other.file = "elsewhere/x.yaml";  // the path is information only
  checkFolder(d, other, true);
  other.seed = 8;
  EXPECT_THAT(errorOf([&] { checkFolder(d, other, true); }),
              HasSubstr("holds another Monte Carlo (seed 7, not 8 as asked)"));
  other = params();
  other.shard = {1, 2};
  EXPECT_THAT(errorOf([&] { checkFolder(d, other, true); }), HasSubstr("shard 1/1, not 1/2"));
  fs::remove_all(d);
}

TEST(ReadRuns, CutsOffAHalfWrittenLastLine) {
  const fs::path d = freshDir("half");
  const std::string whole = line(0) + "\n" + line(1) + "\n";
  write(d / "runs.jsonl", whole + line(2).substr(0, 30));
  const std::vector<int64_t> indices{0, 1, 2, 3};
  EXPECT_THAT(errorOf([&] { readRuns(d / "runs.jsonl", indices, false); }),
              HasSubstr("runs.jsonl:3: the last line is half-written"));
  const RunLines r = readRuns(d / "runs.jsonl", indices, true);
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[1].run, 1);
  EXPECT_EQ(r.lines[1], line(1));
  EXPECT_EQ(readBytes(d / "runs.jsonl"), whole);
  fs::remove_all(d);
}

TEST(ReadRuns, RecordsMustBeTheShardsIndicesInOrder) {
  const fs::path d = freshDir("order");
  write(d / "runs.jsonl", line(1) + "\n" + line(4) + "\n");
  EXPECT_EQ(readRuns(d / "runs.jsonl", {1, 4, 7}, true).records.size(), 2u);
  EXPECT_THAT(errorOf([&] {
                readRuns(d / "runs.jsonl", {1, 3, 5}, true);
              }),
              HasSubstr("runs.jsonl:2: run 4 where run 3 belongs"));
  EXPECT_THAT(errorOf([&] { readRuns(d / "runs.jsonl", {1}, true); }),
              HasSubstr("run 4 where no further run belongs"));
  write(d / "runs.jsonl", line(1) + "\n{\"run\": 4}\n");
  EXPECT_THAT(errorOf([&] {
                readRuns(d / "runs.jsonl", {1, 4}, true);
              }),
              HasSubstr("runs.jsonl:2: not a run record of pegaso mc"));
  EXPECT_TRUE(readRuns(d / "none.jsonl", {1}, true).records.empty());
  fs::remove_all(d);
}

TEST(RunsAppender, AppendsWholeLines) {
  const fs::path d = freshDir("append");
  {
    RunsAppender a(d / "runs.jsonl");
    a.append(line(0));
  }
  RunsAppender(d / "runs.jsonl").append(line(1));
  EXPECT_EQ(readRuns(d / "runs.jsonl", {0, 1}, false).records.size(), 2u);
  fs::remove_all(d);
}

// A finished shard folder of params(shard) with its records.
fs::path shardFolder(const std::string& name, Shard shard, bool finished = true) {
  const fs::path d = freshDir(name);
  McParams p = params(shard);
  write(d / "mc.json", toJson(p).dump());
  std::string text;
  for (int64_t i : shardIndices(p.runs, shard)) text += line(i) + "\n";
  write(d / "runs.jsonl", text);
  if (finished) write(d / "summary.json", Summary().toJson(p, Timing{2, 3, 1}).dump());
  return d;
}

TEST(MergeShards, JoinsTheShardsInIndexOrder) {
  const fs::path a = shardFolder("m1", {1, 2}), b = shardFolder("m2", {2, 2});
  const Merged m = mergeShards({b, a});
  ASSERT_EQ(m.runs.lines.size(), 6u);
  for (int64_t i = 0; i < 6; ++i) EXPECT_EQ(m.runs.lines[i], line(i));
  EXPECT_EQ(m.params.shard, Shard{});
  EXPECT_EQ(m.summary.runs(), 6);
  EXPECT_DOUBLE_EQ(m.timing.runs_per_second, 6.0);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(MergeShards, NeedsEveryShardOfOneMcOnceAndFinished) {
  const fs::path a = shardFolder("n1", {1, 3}), b = shardFolder("n2", {2, 3}),
                 c = shardFolder("n3", {3, 3}, /*finished=*/false);
  EXPECT_THAT(errorOf([&] { mergeShards({a, b}); }), HasSubstr("shard 3/3 is missing"));
  EXPECT_THAT(errorOf([&] { mergeShards({a, a, b}); }), HasSubstr("shard 1/3 is given twice"));
  EXPECT_THAT(errorOf([&] { mergeShards({a, b, c}); }), HasSubstr("the shard has not finished"));
  const fs::path other = shardFolder("n4", {1, 2});
  EXPECT_THAT(errorOf([&] { mergeShards({a, other}); }), HasSubstr("shard 1/2, not of 3"));
  write(c / "summary.json", Summary().toJson(params({3, 3}), Timing{}).dump());
  write(c / "runs.jsonl", line(2) + "\n");
  EXPECT_THAT(errorOf([&] { mergeShards({a, b, c}); }), HasSubstr("1 of the 2 runs of shard 3/3"));
  McParams seeded = params({3, 3});
  seeded.seed = 9;
  write(c / "mc.json", toJson(seeded).dump());
  EXPECT_THAT(errorOf([&] { mergeShards({a, b, c}); }), HasSubstr("seed 9, not 7 as there"));
  for (const fs::path& d : {a, b, c, other}) fs::remove_all(d);
}

}  // namespace
}  // namespace pegaso::mc
