// The runner of a Monte Carlo (docs/design.md, "Monte Carlo"): worker
// threads, each with its own Trial (and so its own worlds), take runs in
// index order; finished runs are handed on in index order whatever the
// threads' speeds, so the results never depend on the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/mc/record.h"
#include "bench/mc/trial.h"

namespace pegaso::mc {

// Receives each finished run and its line of runs.jsonl, in the order of
// the indices, on the thread that called runAll.
using Sink = std::function<void(const RunRecord& r, const std::string& line)>;

// Makes the runs `indices` (increasing) of an MC with seed `seed`, run i
// with world seed runSeed(seed, i), on trials.size() threads (trial t used
// by thread t alone). At most kAhead runs per thread wait for a slower
// predecessor. An exception of the sink stops the workers and is rethrown
// once they have finished their current runs.
void runAll(const std::vector<int64_t>& indices, uint64_t seed,
            const std::vector<std::unique_ptr<Trial>>& trials, const Sink& sink);

constexpr size_t kAhead = 64;

}  // namespace pegaso::mc
