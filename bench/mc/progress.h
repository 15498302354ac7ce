// The progress bar of `pegaso mc` on stderr, drawn only when stderr is a
// terminal: runs done of the total, the rate, the time left, and the running
// state accuracy, redrawn at most four times a second.
#pragma once

#include <chrono>
#include <cstdint>

namespace pegaso::mc {

class Progress {
 public:
  // `done` runs were recorded before this process started (resume).
  Progress(int64_t total, int64_t done, bool enabled);
  // A run ended; `state_correct` of `tasks` so far (all runs recorded).
  void update(int64_t done, int64_t state_correct, int64_t tasks);
  // Clears the bar.
  void finish();
  // Whether stderr is a terminal.
  static bool stderrIsTerminal();

 private:
  int64_t total_, start_done_;
  bool enabled_, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace pegaso::mc
