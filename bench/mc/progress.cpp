#include "bench/mc/progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

#include "reasoning/text.h"

namespace pegaso::mc {
namespace {

constexpr int kWidth = 24;                         // characters of the bar
constexpr std::chrono::milliseconds kRedraw{250};  // at most four redraws a second

std::string clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return std::to_string(s / 3600) + ":" + padded(s / 60 % 60, 2) + ":" + padded(s % 60, 2);
}

}  // namespace

Progress::Progress(int64_t total, int64_t done, bool enabled)
    : total_(total),
      start_done_(done),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_(start_ - kRedraw) {}

bool Progress::stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

void Progress::update(int64_t done, int64_t state_correct, int64_t tasks) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < kRedraw && done < total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done - start_done_) / elapsed : 0;
  const int filled = total_ > 0 ? static_cast<int>(kWidth * done / total_) : kWidth;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(kWidth, '.');
  const std::string accuracy =
      tasks > 0 ? fixed(static_cast<double>(state_correct) / tasks, 4) : "-";
  const std::string eta = rate > 0 ? clock(static_cast<double>(total_ - done) / rate) : "-";
  const std::string line = "\r[" + bar + "] " + std::to_string(done) + "/" +
                           std::to_string(total_) + "  " + fixed(rate, 1) + " runs/s  ETA " + eta +
                           "  state accuracy " + accuracy + "\033[K";
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace pegaso::mc
