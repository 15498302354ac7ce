// An MC's folder (docs/scenario-format.md, "Outputs of mc and merge"): mc.json (the
// parameters), the runs file (one record a line, appended as runs end, in
// index order: runs.jsonl.zst, lines in zstd frames, or plain runs.jsonl)
// and summary.json (written last: its presence says the MC is complete).
// The caller writes mc.json and summary.json atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/mc/params.h"
#include "bench/mc/record.h"
#include "reasoning/clock.h"

namespace pegaso::mc {

class FrameCompressor;

// The runs file's format: lines in zstd frames (the default) or plain.
enum class RunsFormat { kZst, kJsonl };
// "zst" or "jsonl", as --runs-format names them; InputError otherwise.
RunsFormat parseRunsFormat(const std::string& name);
// DIR/runs.jsonl.zst or DIR/runs.jsonl.
std::filesystem::path runsFile(const std::filesystem::path& dir, RunsFormat f);
// The runs file `dir` holds, of either format; none when it holds neither.
// Throws InputError when it holds both.
std::optional<std::filesystem::path> findRunsFile(const std::filesystem::path& dir);

// Checks, before anything runs, that `dir` may take the MC `p` with its
// runs in `format`. Without `resume`: it holds no runs file (results are
// never overwritten). With `resume`: its mc.json, when present, records the
// same MC and its runs file, when present, is of `format`; a runs file
// without mc.json is refused. Throws InputError naming the file.
void checkFolder(const std::filesystem::path& dir, const McParams& p, bool resume,
                 RunsFormat format);

// The records of a runs file and their lines as written.
struct RunLines {
  std::vector<std::string> lines;
  std::vector<RunRecord> records;
};

// Reads `file` (none when it does not exist; zstd frames when its name ends
// in .zst), checking that its records are the first ones of `indices`, in
// order. A last line without its line break, or a last frame cut short (a
// process killed mid-write), is dropped and, with `truncate`, cut off the
// file; without, it is an error. Throws InputError naming the file and the
// line (of the decoded text), or the frame and its byte.
RunLines readRuns(const std::filesystem::path& file, const std::vector<int64_t>& indices,
                  bool truncate);

// A whole runs file's bytes holding `lines`, in `format`.
std::string runsBytes(const std::vector<std::string>& lines, RunsFormat format);

// Appends lines to a runs file, each write() leaving whole lines or a last
// one cut short. Plain: a line a write() as it comes. Zstd: a frame a
// write() of the lines waiting, once kFrameRuns wait or a line comes
// kFrameSeconds or more after the last frame, and at finish().
class RunsAppender {
 public:
  static constexpr size_t kFrameRuns = 1000;
  static constexpr double kFrameSeconds = 1;
  // Opens (creates) `file` for appending, zstd frames when its name ends in
  // .zst; throws std::runtime_error naming it.
  explicit RunsAppender(const std::filesystem::path& file);
  // Writes the lines waiting, unless finish() did; errors are dropped.
  ~RunsAppender();
  RunsAppender(const RunsAppender&) = delete;
  RunsAppender& operator=(const RunsAppender&) = delete;
  // `line` and a line break; throws std::runtime_error when it cannot be written.
  void append(const std::string& line);
  // Writes the lines waiting; throws std::runtime_error when it cannot.
  void finish();

 private:
  void write(const std::string& bytes);
  std::filesystem::path file_;
  int fd_ = -1;
  std::unique_ptr<FrameCompressor> zstd_;  // none for plain lines
  std::string waiting_;
  size_t waiting_lines_ = 0;
  Clock::time_point last_frame_;
};

}  // namespace pegaso::mc
