#include "bench/mc/merge.h"

#include <map>

#include "bench/mc/json_io.h"
#include "reasoning/error.h"

namespace pegaso::mc {
namespace {

namespace fs = std::filesystem;

struct ShardFolder {
  fs::path dir;
  McParams params;
  RunLines runs;
};

// The timing of a finished shard's summary.json.
Timing shardTiming(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  if (!fs::exists(file))
    throw InputError(dir.string() + ": no summary.json: the shard has not finished (pegaso mc " +
                     "--resume with its parameters finishes it)");
  try {
    const auto t = parseJson(readBytes(file), file.string()).at("timing");
    return {field<double>(t, "wall_seconds"), field<double>(t, "runs_per_second"), 0};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not the summary of pegaso mc (" + plainMessage(e) + ")");
  }
}

// The shards by K, checked to be one MC's shards 1..N, each once.
std::map<int64_t, ShardFolder> readShards(const std::vector<fs::path>& dirs) {
  std::map<int64_t, ShardFolder> by_k;
  for (const fs::path& dir : dirs) {
    ShardFolder f{dir, readParams(dir), {}};
    if (!by_k.empty()) {
      const ShardFolder& first = by_k.begin()->second;
      std::string diff = difference(f.params, first.params, false);
      if (diff.empty() && first.params.shard.n != f.params.shard.n)
        diff =
            "shard " + f.params.shard.text() + ", not of " + std::to_string(first.params.shard.n);
      if (!diff.empty())
        throw InputError(dir.string() + ": not a shard of the MC of " + first.dir.string() + " (" +
                         diff + " as there)");
    }
    const int64_t k = f.params.shard.k;
    if (by_k.count(k))
      throw InputError(dir.string() + ": shard " + f.params.shard.text() + " is given twice (" +
                       by_k.at(k).dir.string() + ")");
    by_k.emplace(k, std::move(f));
  }
  const int64_t n = by_k.begin()->second.params.shard.n;
  for (int64_t k = 1; k <= n; ++k)
    if (!by_k.count(k))
      throw InputError("shard " + std::to_string(k) + "/" + std::to_string(n) +
                       " is missing: merge needs every shard of the MC");
  return by_k;
}

}  // namespace

Merged mergeShards(const std::vector<fs::path>& dirs) {
  if (dirs.empty()) throw InputError("merge: no shard folder given");
  std::map<int64_t, ShardFolder> shards = readShards(dirs);
  Merged m;
  m.params = shards.begin()->second.params;
  m.params.shard = Shard{};
  for (auto& [k, f] : shards) {
    const std::vector<int64_t> indices = shardIndices(f.params.runs, f.params.shard);
    const Timing t = shardTiming(f.dir);
    f.runs =
        readRuns(findRunsFile(f.dir).value_or(runsFile(f.dir, RunsFormat::kZst)), indices, false);
    if (f.runs.records.size() != indices.size())
      throw InputError(f.dir.string() + ": " + std::to_string(f.runs.records.size()) + " of the " +
                       std::to_string(indices.size()) + " runs of shard " + f.params.shard.text() +
                       " are recorded");
    m.timing.wall_seconds += t.wall_seconds;
    m.timing.runs_per_second += t.runs_per_second;
  }
  const auto n = static_cast<int64_t>(shards.size());
  for (int64_t i = 0; i < m.params.runs; ++i) {
    RunLines& from = shards.at(i % n + 1).runs;
    const size_t at = static_cast<size_t>(i / n);
    m.summary.add(from.records[at]);
    m.runs.lines.push_back(std::move(from.lines[at]));
  }
  return m;
}

}  // namespace pegaso::mc
