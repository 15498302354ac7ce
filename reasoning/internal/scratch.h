// Memory that the dynamic programs keep between passes, one set per thread.
// A pass over a large tree writes megabytes of layers; allocated afresh each
// time, those pages are faulted in (and zeroed by the kernel) on every pass,
// which costs more than the pass itself. Kept, the second and later passes
// of a thread allocate nothing once their tables have grown to fit.
#pragma once

#include <cstddef>
#include <optional>

namespace pegaso {

// Above this many bytes, the memory of a pass is let go when it ends (one
// huge tree does not pin its tables for the life of the thread).
constexpr size_t kKeptScratchBytes = size_t{64} << 20;

// The thread's T for the length of one pass: T is default-constructible and
// has capacityBytes(). A pass started while the thread's T is held (a goal
// or value that runs a pass of its own) gets a fresh T of its own, so
// passes never share tables; what a pass computes never depends on what
// its T held before (each pass resets what it uses).
template <class T>
class Scratch {
 public:
  Scratch() {
    Kept& kept = threadKept();
    if (kept.held) {
      own_.emplace();
      value_ = &*own_;
    } else {
      kept.held = true;
      value_ = &kept.value;
    }
  }
  ~Scratch() {
    if (own_) return;
    Kept& kept = threadKept();
    if (kept.value.capacityBytes() > kKeptScratchBytes) kept.value = T{};
    kept.held = false;
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  T& operator*() { return *value_; }
  T* operator->() { return value_; }

 private:
  struct Kept {
    T value;
    bool held = false;
  };
  static Kept& threadKept() {
    thread_local Kept kept;
    return kept;
  }
  std::optional<T> own_;
  T* value_ = nullptr;
};

}  // namespace pegaso
