// Another program run by pegaso (bench/io/child_process.h): found on PATH, run
// in its folder with its environment, its output in files, its exit status
// or signal reported, killed when it overruns its time.
#include "bench/io/child_process.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/bench/cli/cli_runner.h"

namespace pegaso::io {
namespace {

namespace fs = std::filesystem;
using testing_cli::readAll;

// Sets PATH for the test's span.
class PathIs {
 public:
  explicit PathIs(const std::string& path) : old_(std::getenv("PATH") ? std::getenv("PATH") : "") {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~PathIs() { ::setenv("PATH", old_.c_str(), 1); }

 private:
  std::string old_;
};

TEST(FindOnPath, FindsAnExecutableFileAndNothingElse) {
  const fs::path dir = testing_cli::testDir("path");
  fs::create_directories(dir / "bin" / "folder");
  const fs::path tool = dir / "bin" / "tool";
  { std::ofstream(tool) << "#!/bin/sh\n"; }
  { std::ofstream(dir / "bin" / "plain") << "not executable\n"; }
  fs::permissions(tool, fs::perms::owner_all);
  const PathIs path("/nowhere:" + (dir / "bin").string());
  EXPECT_EQ(findOnPath("tool"), tool);
  EXPECT_FALSE(findOnPath("plain").has_value());
  EXPECT_FALSE(findOnPath("folder").has_value());
  EXPECT_FALSE(findOnPath("sh").has_value()) << "only PATH's folders are searched";
  EXPECT_FALSE(findOnPath("bin/tool").has_value()) << "a name, not a path";
  fs::remove_all(dir);
}

ChildRun shell(const fs::path& dir, const std::string& script) {
  ChildRun run;
  run.program = "/bin/sh";
  run.args = {"-c", script};
  run.cwd = dir;
  run.out = dir / "out";
  run.err = dir / "err";
  return run;
}

TEST(RunChild, RunsInItsFolderWithItsEnvironmentAndOutputInFiles) {
  const fs::path dir = testing_cli::testDir("child");
  ChildRun run = shell(dir, "pwd; echo \"$PEGASO_TEST_VALUE\"; echo oops >&2; exit 3");
  run.env = {"PEGASO_TEST_VALUE=it is set"};
  const ChildStatus s = runChild(run);
  EXPECT_EQ(s.kind, ChildStatus::Kind::kExited);
  EXPECT_EQ(s.code, 3);
  EXPECT_EQ(s.describe(), "exited with status 3");
  EXPECT_EQ(readAll(dir / "out"), fs::canonical(dir).string() + "\nit is set\n");
  EXPECT_EQ(readAll(dir / "err"), "oops\n");
  fs::remove_all(dir);
}

TEST(RunChild, ASignalAndAnOverrunAreTold) {
  const fs::path dir = testing_cli::testDir("child_signal");
  const ChildStatus killed = runChild(shell(dir, "kill -9 $$"));
  EXPECT_EQ(killed.kind, ChildStatus::Kind::kSignalled);
  EXPECT_EQ(killed.describe(), "was killed by signal 9");
  ChildRun slow = shell(dir, "exec sleep 600");
  slow.timeout = std::chrono::milliseconds(200);
  const ChildStatus overran = runChild(slow);
  EXPECT_EQ(overran.kind, ChildStatus::Kind::kTimedOut);
  EXPECT_EQ(overran.describe(), "ran past its 0.2 s and was killed");
  fs::remove_all(dir);
}

TEST(RunChild, AnUnwritableOutputIsAnError) {
  const fs::path dir = testing_cli::testDir("child_output");
  ChildRun run = shell(dir, "true");
  run.out = dir / "no" / "such" / "folder" / "out";
  EXPECT_THROW(runChild(run), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pegaso::io
