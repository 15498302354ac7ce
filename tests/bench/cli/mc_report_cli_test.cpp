// report.html of `pegaso mc` and `pegaso merge` as a user meets it: written
// beside summary.json, with gnuplot's temporary files gone; without gnuplot,
// or with one that fails, the runs and summary.json are whole, no page is
// left (not even an older one), and one line on stderr says why, exit 1 (3
// when a gate failed as well).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/bench/cli/cli_runner.h"

namespace pegaso::testing_cli {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

const std::string kSingle = std::string(PEGASO_SOURCE_DIR) + "/scenarios/single.yaml";

std::string mc(const fs::path& out, const std::string& args = "") {
  return "mc " + shellQuote(kSingle) + " --world model --runs 20 --out " +
         shellQuote(out.string()) + " " + args;
}

// An environment whose temporary folder is `tmp` (created), with PATH `path`
// when given.
std::string env(const fs::path& tmp, const std::string& path = "") {
  fs::create_directories(tmp);
  return "TMPDIR=" + shellQuote(tmp.string()) + (path.empty() ? "" : " PATH=" + shellQuote(path));
}

bool emptyFolder(const fs::path& dir) { return fs::is_empty(dir); }

nlohmann::json withoutTiming(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(readAll(file));
  j.erase("timing");
  return j;
}

size_t lines(const std::string& text) {
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A folder holding one program, `gnuplot`, the shell script `body`.
fs::path fakeGnuplot(const fs::path& dir, const std::string& body) {
  fs::create_directories(dir);
  std::ofstream(dir / "gnuplot") << "#!/bin/sh\n" << body;
  fs::permissions(dir / "gnuplot", fs::perms::owner_all);
  return dir;
}

TEST(McPage, IsWrittenBesideTheSummaryAndNoTemporaryIsLeft) {
  const fs::path dir = testDir("mc_page");
  const Result r = pegaso(mc(dir / "mc"), {}, env(dir / "tmp"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, EndsWith("the page: " + (dir / "mc" / "report.html").string() + "\n"));
  const std::string page = readAll(dir / "mc" / "report.html");
  size_t svgs = 0;
  for (size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1))
    ++svgs;
  EXPECT_EQ(svgs, 4u) << "calibration, accuracy, injected events, time";
  EXPECT_TRUE(emptyFolder(dir / "tmp"));
  const Result merged = pegaso(
      "merge " + shellQuote((dir / "merged").string()) + " " + shellQuote((dir / "mc").string()),
      {}, env(dir / "tmp"));
  EXPECT_EQ(merged.code, 0) << merged.err;
  EXPECT_TRUE(fs::exists(dir / "merged" / "report.html"));
  EXPECT_TRUE(emptyFolder(dir / "tmp"));
  fs::remove_all(dir);
}

TEST(McPage, WithoutGnuplotTheResultsStayAndOneLineSaysWhy) {
  const fs::path dir = testDir("mc_no_gnuplot");
  fs::create_directories(dir / "empty");
  ASSERT_EQ(pegaso(mc(dir / "with")).code, 0);
  const Result r = pegaso(mc(dir / "without"), {}, env(dir / "tmp", (dir / "empty").string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, StartsWith("pegaso: error: " + (dir / "without" / "report.html").string() +
                                " not written: gnuplot was not found on PATH"));
  EXPECT_THAT(r.err, EndsWith("; the runs and summary.json are complete\n"));
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_THAT(r.out, HasSubstr("history accuracy "));
  EXPECT_THAT(r.out, Not(HasSubstr("the page")));
  EXPECT_FALSE(fs::exists(dir / "without" / "report.html"));
  EXPECT_EQ(lines(runsText(dir / "without")), 20u);
  EXPECT_EQ(withoutTiming(dir / "without" / "summary.json"),
            withoutTiming(dir / "with" / "summary.json"));
  // A failed gate says so first, and decides the exit code.
  const Result gated = pegaso(mc(dir / "gated", "--min-goal-rate 1.01"), {},
                              env(dir / "tmp", (dir / "empty").string()));
  EXPECT_EQ(gated.code, 3);
  EXPECT_THAT(gated.err, StartsWith("pegaso: gate failed: goal_rate: "));
  EXPECT_THAT(gated.err, HasSubstr("\npegaso: error: "));
  EXPECT_EQ(lines(gated.err), 2u) << gated.err;
  // Resuming the complete MC with gnuplot gone leaves no older page behind.
  ASSERT_TRUE(fs::exists(dir / "with" / "report.html"));
  const Result resumed =
      pegaso(mc(dir / "with", "--resume"), {}, env(dir / "tmp", (dir / "empty").string()));
  EXPECT_EQ(resumed.code, 1);
  EXPECT_FALSE(fs::exists(dir / "with" / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "with" / "summary.json"));
  fs::remove_all(dir);
}

TEST(McPage, AGnuplotThatFailsIsNamedWithWhatItSaid) {
  const fs::path dir = testDir("mc_bad_gnuplot");
  const fs::path failing = fakeGnuplot(
      dir / "failing", "echo >&2\necho '\"plots.gp\" line 3: undefined variable: x' >&2\nexit 4\n");
  const Result r = pegaso(mc(dir / "a"), {}, env(dir / "tmp", failing.string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err,
              HasSubstr(" not written: " + (failing / "gnuplot").string() +
                        " exited with status 4: \"plots.gp\" line 3: undefined variable: x;"));
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_EQ(lines(runsText(dir / "a")), 20u);
  EXPECT_TRUE(fs::exists(dir / "a" / "summary.json"));
  EXPECT_TRUE(emptyFolder(dir / "tmp")) << "its files are removed all the same";
  const fs::path silent = fakeGnuplot(dir / "silent", "exit 0\n");
  const Result s = pegaso(mc(dir / "b"), {}, env(dir / "tmp", silent.string()));
  EXPECT_EQ(s.code, 1);
  EXPECT_THAT(s.err, HasSubstr((silent / "gnuplot").string() + " wrote no whole calibration.svg"));
  EXPECT_FALSE(fs::exists(dir / "b" / "report.html"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::testing_cli
