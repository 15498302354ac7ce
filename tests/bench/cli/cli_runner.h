// Runs the built `pegaso` as a user does, for the CLI tests of bench/, which
// are written inside this namespace to use its pieces unqualified.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "bench/mc/zstd_frames.h"

namespace pegaso::testing_cli {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

inline std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The lines of an MC folder's runs: runs.jsonl.zst decoded, else runs.jsonl.
inline std::string runsText(const fs::path& dir) {
  if (!fs::exists(dir / "runs.jsonl.zst")) return readAll(dir / "runs.jsonl");
  std::string text;
  const std::string bytes = readAll(dir / "runs.jsonl.zst");
  mc::decodeFrames(bytes, (dir / "runs.jsonl.zst").string(),
                   [&](std::string_view frame, int) { text += frame; });
  return text;
}

inline std::string shellQuote(const std::string& s) { return "'" + s + "'"; }

// A fresh folder for the current test, removed by the caller when done.
inline fs::path testDir(const std::string& what) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(::testing::TempDir()) /
                 ("pegaso_" + what + "_" + std::string(info->test_suite_name()) + "_" +
                  std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs `pegaso args` (in folder `cwd` when given, with the environment's
// `env`, "NAME=value ...", when given), capturing stdout, stderr and the
// exit code.
inline Result pegaso(const std::string& args, const fs::path& cwd = {},
                     const std::string& env = "") {
  fs::path dir = testDir("cli");
  std::string cd = cwd.empty() ? "" : "cd " + shellQuote(cwd.string()) + " && ";
  std::string cmd = cd + env + (env.empty() ? "" : " ") + shellQuote(PEGASO_BIN) + " " + args +
                    " >" + shellQuote((dir / "out").string()) + " 2>" +
                    shellQuote((dir / "err").string());
  int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readAll(dir / "out");
  r.err = readAll(dir / "err");
  fs::remove_all(dir);
  return r;
}

// Bad input as docs/design.md has it: exit 2, one line on stderr starting
// "pegaso: " and containing `what`, nothing on stdout.
inline void expectInputError(const Result& r, const std::string& what) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, ::testing::StartsWith("pegaso: "));
  EXPECT_THAT(r.err, ::testing::HasSubstr(what));
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

}  // namespace pegaso::testing_cli
