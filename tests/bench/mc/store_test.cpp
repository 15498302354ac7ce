// An MC's folder: results are never overwritten, a resumed folder must hold
// the same MC in the same runs format, a half-written last line or frame
// is cut off, a damaged frame is refused naming it, records must be the
// shard's indices in order; merging needs every shard of one MC, complete,
// its runs in either format.
#include "bench/mc/store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string_view>
#include <thread>

#include "bench/mc/json_io.h"
#include "bench/mc/merge.h"
#include "bench/mc/zstd_frames.h"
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
  for (const char* name : {"runs.jsonl", "runs.jsonl.zst"}) {
    SCOPED_TRACE(name);
    const fs::path d = freshDir("refuse");
    checkFolder(d, params(), false, RunsFormat::kZst);  // empty: fine
    write(d / name, line(0) + "\n");
    for (const RunsFormat f : {RunsFormat::kZst, RunsFormat::kJsonl}) {
      EXPECT_THAT(errorOf([&] { checkFolder(d, params(), false, f); }),
                  HasSubstr(std::string(name) +
                            ": the folder already holds the runs of a Monte Carlo; continue it "
                            "with --resume"));
      EXPECT_THAT(errorOf([&] { checkFolder(d, params(), true, f); }),
                  HasSubstr("without mc.json"));
    }
    fs::remove_all(d);
  }
}

TEST(CheckFolder, ResumeKeepsTheFoldersRunsFormat) {
  const fs::path d = freshDir("format");
  write(d / "mc.json", toJson(params()).dump());
  checkFolder(d, params(), true, RunsFormat::kJsonl);  // no runs yet: either
  write(d / "runs.jsonl", line(0) + "\n");
  checkFolder(d, params(), true, RunsFormat::kJsonl);
  EXPECT_THAT(errorOf([&] { checkFolder(d, params(), true, RunsFormat::kZst); }),
              HasSubstr("runs.jsonl: the folder's runs are in the other format; resume with "
                        "--runs-format jsonl"));
  write(d / "runs.jsonl.zst", "");
  EXPECT_THAT(errorOf([&] { checkFolder(d, params(), true, RunsFormat::kZst); }),
              HasSubstr("holds both runs.jsonl and runs.jsonl.zst"));
  fs::remove_all(d);
}

TEST(CheckFolder, ResumeNeedsTheSameMc) {
  const fs::path d = freshDir("resume");
  write(d / "mc.json", toJson(params()).dump());
  const RunsFormat f = RunsFormat::kZst;
  checkFolder(d, params(), true, f);
  McParams other = params();
  other.file = "elsewhere/x.yaml";  // the path is information only
  checkFolder(d, other, true, f);
  other.seed = 8;
  EXPECT_THAT(errorOf([&] { checkFolder(d, other, true, f); }),
              HasSubstr("holds another Monte Carlo (seed 7, not 8 as asked)"));
  other = params();
  other.shard = {1, 2};
  EXPECT_THAT(errorOf([&] { checkFolder(d, other, true, f); }), HasSubstr("shard 1/1, not 1/2"));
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
    EXPECT_EQ(readBytes(d / "runs.jsonl"), line(0) + "\n") << "written as it comes";
  }
  RunsAppender(d / "runs.jsonl").append(line(1));
  EXPECT_EQ(readRuns(d / "runs.jsonl", {0, 1}, false).records.size(), 2u);
  fs::remove_all(d);
}

// The lines of runs 0 .. n-1, each with its line break.
std::string lines(int64_t n) {
  std::string text;
  for (int64_t i = 0; i < n; ++i) text += line(i) + "\n";
  return text;
}

std::vector<int64_t> upTo(int64_t n) {
  std::vector<int64_t> out;
  for (int64_t i = 0; i < n; ++i) out.push_back(i);
  return out;
}

// The frames of a zstd runs file: their texts.
std::vector<std::string> frames(const fs::path& file) {
  std::vector<std::string> out;
  const size_t whole = decodeFrames(readBytes(file), file.string(),
                                    [&](std::string_view text, int) { out.emplace_back(text); });
  EXPECT_EQ(whole, fs::file_size(file));
  return out;
}

TEST(RunsAppender, WritesAFrameOfWholeLinesEveryKRunsAndAtTheEnd) {
  const fs::path d = freshDir("frames"), file = d / "runs.jsonl.zst";
  const auto k = static_cast<int64_t>(RunsAppender::kFrameRuns);
  {
    RunsAppender a(file);
    for (int64_t i = 0; i < k; ++i) a.append(line(i));
    EXPECT_EQ(frames(file).size(), 1u) << "a frame once K runs wait";
    for (int64_t i = k; i < 2 * k + 3; ++i) a.append(line(i));
    EXPECT_EQ(frames(file).size(), 2u) << "the last 3 wait";
    a.finish();
  }
  const std::vector<std::string> f = frames(file);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[2], line(2 * k) + "\n" + line(2 * k + 1) + "\n" + line(2 * k + 2) + "\n");
  EXPECT_EQ(f[0] + f[1] + f[2], lines(2 * k + 3));
  const RunLines r = readRuns(file, upTo(2 * k + 3), false);
  ASSERT_EQ(r.lines.size(), static_cast<size_t>(2 * k + 3));
  EXPECT_EQ(r.lines[k + 5], line(k + 5));
  EXPECT_EQ(r.records[2 * k + 2].run, 2 * k + 2);
  EXPECT_LT(fs::file_size(file), lines(2 * k + 3).size() / 10) << "compressed";
  // A resumed MC appends frames after the ones there; the destructor writes
  // the lines still waiting.
  RunsAppender(file).append(line(2 * k + 3));
  EXPECT_EQ(frames(file).size(), 4u);
  EXPECT_EQ(readRuns(file, upTo(2 * k + 4), false).records.size(), static_cast<size_t>(2 * k + 4));
  fs::remove_all(d);
}

TEST(RunsAppender, WritesTheRunsWaitingWhenARunEndsASecondAfterTheLastFrame) {
  const fs::path d = freshDir("seconds"), file = d / "runs.jsonl.zst";
  RunsAppender a(file);
  a.append(line(0));
  EXPECT_EQ(fs::file_size(file), 0u);
  std::this_thread::sleep_for(std::chrono::duration<double>(RunsAppender::kFrameSeconds));
  a.append(line(1));
  EXPECT_EQ(frames(file), std::vector<std::string>{lines(2)});
  fs::remove_all(d);
}

TEST(ReadRuns, DropsAFrameCutShortAndCutsItOffTheFile) {
  const fs::path d = freshDir("cut"), file = d / "runs.jsonl.zst";
  FrameCompressor zstd;
  const std::string whole = zstd.frame(lines(2)) + zstd.frame(line(2) + "\n");
  const std::string next = zstd.frame(line(3) + "\n" + line(4) + "\n");
  for (const size_t cut : {size_t{1}, size_t{5}, next.size() / 2, next.size() - 1}) {
    SCOPED_TRACE(cut);
    write(file, whole + next.substr(0, cut));
    EXPECT_THAT(errorOf([&] { readRuns(file, upTo(6), false); }),
                HasSubstr("runs.jsonl.zst: frame 3 (byte " + std::to_string(whole.size()) +
                          "): the last frame is half-written: the MC did not finish"));
    const RunLines r = readRuns(file, upTo(6), true);
    ASSERT_EQ(r.records.size(), 3u);
    EXPECT_EQ(r.lines[2], line(2));
    EXPECT_EQ(readBytes(file), whole);
  }
  fs::remove_all(d);
}

TEST(ReadRuns, ADamagedFrameIsAnErrorNamingTheFileAndFrameThatChangesNothing) {
  const fs::path d = freshDir("damaged"), file = d / "runs.jsonl.zst";
  FrameCompressor zstd;
  const std::string first = zstd.frame(lines(3)), second = zstd.frame(line(3) + "\n");
  std::string bytes = first + second;
  bytes[bytes.size() - 6] ^= 0x40;  // inside the second frame's block
  const std::string at = "runs.jsonl.zst: frame 2 (byte " + std::to_string(first.size()) + "): ";
  struct Case {
    std::string bytes, message;
  };
  const Case cases[] = {
      {bytes, at},
      {first + "not zstd at all\n", at + "Unknown frame descriptor"},
      {first + second.substr(0, 8) + first, at},  // cut short, then more frames
      {first + zstd.frame(line(3)), at + "the frame ends inside a line"},
      {zstd.frame(line(0) + "\n{\"run\": 1}\n"), "runs.jsonl.zst:2: not a run record of pegaso mc"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.message);
    write(file, c.bytes);
    for (const bool truncate : {false, true}) {
      const std::string error = errorOf([&] { readRuns(file, upTo(5), truncate); });
      EXPECT_THAT(error, HasSubstr(c.message));
      EXPECT_THAT(error, HasSubstr(file.string()));
      EXPECT_EQ(readBytes(file), c.bytes);
    }
  }
  fs::remove_all(d);
}

TEST(RunsBytes, EitherFormatReadsBackToTheLines) {
  const fs::path d = freshDir("bytes");
  const auto n = static_cast<int64_t>(RunsAppender::kFrameRuns) + 1;
  const RunLines all = readRuns(runsFile(d, RunsFormat::kJsonl), upTo(n), false);
  EXPECT_TRUE(all.lines.empty());
  std::vector<std::string> want;
  for (int64_t i = 0; i < n; ++i) want.push_back(line(i));
  for (const RunsFormat f : {RunsFormat::kZst, RunsFormat::kJsonl}) {
    write(runsFile(d, f), runsBytes(want, f));
    EXPECT_EQ(readRuns(runsFile(d, f), upTo(n), false).lines, want);
  }
  EXPECT_EQ(frames(runsFile(d, RunsFormat::kZst)).size(), 2u);
  EXPECT_EQ(readBytes(runsFile(d, RunsFormat::kJsonl)), lines(n));
  EXPECT_EQ(runsBytes({}, RunsFormat::kZst), "");
  fs::remove_all(d);
}

// A finished shard folder of params(shard) with its records in `format`.
fs::path shardFolder(const std::string& name, Shard shard, bool finished = true,
                     RunsFormat format = RunsFormat::kJsonl) {
  const fs::path d = freshDir(name);
  McParams p = params(shard);
  write(d / "mc.json", toJson(p).dump());
  std::vector<std::string> records;
  for (int64_t i : shardIndices(p.runs, shard)) records.push_back(line(i));
  write(runsFile(d, format), runsBytes(records, format));
  if (finished) write(d / "summary.json", Summary().toJson(p, Timing{2, 3, 1}).dump());
  return d;
}

TEST(MergeShards, JoinsTheShardsInIndexOrder) {
  const fs::path a = shardFolder("m1", {1, 2}),
                 b = shardFolder("m2", {2, 2}, true, RunsFormat::kZst);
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
