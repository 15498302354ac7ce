#include "bench/mc/progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace pegaso::mc {
namespace {

constexpr int kWidth = 24;                         // characters of the bar
constexpr std::chrono::milliseconds kRedraw{250};  // at most four redraws a second

std::string clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return text;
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
  char accuracy[32] = "-";
  if (tasks > 0)
    std::snprintf(accuracy, sizeof accuracy, "%.4f", static_cast<double>(state_correct) / tasks);
  const std::string eta = rate > 0 ? clock(static_cast<double>(total_ - done) / rate) : "-";
  std::fprintf(stderr, "\r[%s] %lld/%lld  %.1f runs/s  ETA %s  state accuracy %s\033[K",
               bar.c_str(), static_cast<long long>(done), static_cast<long long>(total_), rate,
               eta.c_str(), accuracy);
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
