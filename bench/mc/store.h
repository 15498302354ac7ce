// An MC's folder (docs/scenario-format.md, "Outputs of mc and merge"): mc.json (the
// parameters), runs.jsonl (one record a line, appended as runs end, in index
// order) and summary.json (written last: its presence says the MC is
// complete). The caller writes mc.json and summary.json atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/mc/params.h"
#include "bench/mc/record.h"

namespace pegaso::mc {

// Checks, before anything runs, that `dir` may take the MC `p`. Without
// `resume`: it holds no runs.jsonl (results are never overwritten). With
// `resume`: its mc.json, when present, records the same MC; a runs.jsonl
// without mc.json is refused. Throws InputError naming the file.
void checkFolder(const std::filesystem::path& dir, const McParams& p, bool resume);

// The records of a runs.jsonl and their lines as written.
struct RunLines {
  std::vector<std::string> lines;
  std::vector<RunRecord> records;
};

// Reads `file` (none when it does not exist), checking that its records are
// the first ones of `indices`, in order. A last line without its line break
// (a process killed mid-write) is dropped and, with `truncate`, cut off the
// file; without, it is an error. Throws InputError naming the file and line.
RunLines readRuns(const std::filesystem::path& file, const std::vector<int64_t>& indices,
                  bool truncate);

// Appends lines to a runs.jsonl, each with one write() call as it comes.
class RunsAppender {
 public:
  // Opens (creates) `file` for appending; throws std::runtime_error naming it.
  explicit RunsAppender(const std::filesystem::path& file);
  ~RunsAppender();
  RunsAppender(const RunsAppender&) = delete;
  RunsAppender& operator=(const RunsAppender&) = delete;
  // `line` and a line break; throws std::runtime_error when it cannot be written.
  void append(const std::string& line);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace pegaso::mc
