#include "bench/mc/runner.h"

#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <utility>

#include "bench/mc/seeds.h"

namespace pegaso::mc {
namespace {

struct Finished {
  RunRecord record;
  std::string line;
};

// What the workers and the writing thread share, under one mutex.
class Queue {
 public:
  Queue(size_t runs, size_t window) : runs_(runs), window_(window) {}

  // The next position to run, or false when there is none or the run stops.
  bool take(size_t* pos) {
    std::unique_lock lock(m_);
    room_.wait(lock, [&] { return stop_ || next_take_ < next_write_ + window_; });
    if (stop_ || next_take_ >= runs_) return false;
    *pos = next_take_++;
    return true;
  }
  void put(size_t pos, Finished f) {
    std::lock_guard lock(m_);
    done_.emplace(pos, std::move(f));
    ready_.notify_all();
  }
  void fail(std::exception_ptr e) {
    std::lock_guard lock(m_);
    if (!error_) error_ = e;
    stop_ = true;
    ready_.notify_all();
    room_.notify_all();
  }
  // The next run in order; rethrows a worker's exception.
  Finished next() {
    std::unique_lock lock(m_);
    ready_.wait(lock, [&] { return error_ || done_.count(next_write_) > 0; });
    if (error_) std::rethrow_exception(error_);
    auto node = done_.extract(next_write_++);
    room_.notify_all();
    return std::move(node.mapped());
  }
  void stop() { fail(nullptr); }

 private:
  std::mutex m_;
  std::condition_variable ready_, room_;
  std::map<size_t, Finished> done_;
  size_t runs_, window_, next_take_ = 0, next_write_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

void work(Queue& q, const Trial& trial, const std::vector<int64_t>& indices, uint64_t seed) {
  try {
    size_t pos = 0;
    while (q.take(&pos)) {
      RunRecord r = trial.run(indices[pos], runSeed(seed, indices[pos]));
      std::string line = toJsonLine(r);
      q.put(pos, {std::move(r), std::move(line)});
    }
  } catch (...) {
    q.fail(std::current_exception());
  }
}

}  // namespace

void runAll(const std::vector<int64_t>& indices, uint64_t seed,
            const std::vector<std::unique_ptr<Trial>>& trials, const Sink& sink) {
  if (indices.empty()) return;
  Queue q(indices.size(), kAhead * trials.size());
  std::vector<std::thread> threads;
  for (const auto& t : trials)
    threads.emplace_back(work, std::ref(q), std::cref(*t), std::cref(indices), seed);
  std::exception_ptr error;
  try {
    for (size_t i = 0; i < indices.size(); ++i) {
      const Finished f = q.next();
      sink(f.record, f.line);
    }
  } catch (...) {
    error = std::current_exception();
    q.stop();
  }
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace pegaso::mc
