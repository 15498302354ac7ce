// Running another program as a child process of pegaso (gnuplot,
// bench/report/gnuplot.h): found on PATH, run in a folder of its own with its
// output in files, killed when it overruns its time.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pegaso::io {

// The first executable regular file named `program` in the folders of
// PATH (an empty entry is the current folder), as an absolute path; none
// when there is none or PATH is unset or empty.
std::optional<std::filesystem::path> findOnPath(const std::string& program);

struct ChildRun {
  std::filesystem::path program;   // an absolute path
  std::vector<std::string> args;   // after the program's name
  std::filesystem::path cwd;       // the folder it runs in
  std::filesystem::path out, err;  // where its stdout and stderr go (created)
  std::vector<std::string> env;    // "NAME=value" set or replaced in its environment
  std::chrono::milliseconds timeout{60000};
};

struct ChildStatus {
  enum class Kind { kExited, kSignalled, kTimedOut };
  Kind kind = Kind::kExited;
  // The exit status (127: the program could not be run), the signal, or
  // the milliseconds it was given.
  int code = 0;
  // "exited with status 1", "was killed by signal 11", "ran past its 60 s
  // and was killed".
  std::string describe() const;
};

// Runs the child to its end (stdin from /dev/null) and returns how it
// ended. Throws std::runtime_error when the output files cannot be opened
// or no process can be made.
ChildStatus runChild(const ChildRun& run);

}  // namespace pegaso::io
