// `pegaso merge`: the shard folders of one Monte Carlo (docs/design.md,
// "Monte Carlo") joined into the folder the unsharded MC would have written:
// the same runs.jsonl (index order) and summary.json, timing aside.
#pragma once

#include <filesystem>
#include <vector>

#include "bench/mc/params.h"
#include "bench/mc/store.h"
#include "bench/mc/summary.h"

namespace pegaso::mc {

struct Merged {
  McParams params;  // the shards' parameters, shard 1/1
  RunLines runs;    // every run's line, in index order (no records: the summary has them)
  Summary summary;
  Timing timing;  // the shards' wall seconds and rates, summed
};

// Reads shard folders: they must be the shards 1/N .. N/N of one MC, each
// given once, each complete (summary.json present, every index of its shard
// recorded). Throws InputError naming the folder or file otherwise.
Merged mergeShards(const std::vector<std::filesystem::path>& dirs);

}  // namespace pegaso::mc
