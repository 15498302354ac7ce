// The one clock the project times its stages with.
#pragma once

#include <chrono>

namespace pegaso {

using Clock = std::chrono::steady_clock;

// Seconds from `t` to now.
inline double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace pegaso
