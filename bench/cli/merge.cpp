// `pegaso merge OUT DIR... [--runs-format zst|jsonl] [--min-...] [--junit FILE]
// [--json]`: the shard folders of one Monte Carlo (pegaso mc --shard K/N,
// every K once, each finished, its runs in either format) joined into OUT:
// mc.json (shard 1/1), runs.jsonl.zst (or runs.jsonl) in index order,
// summary.json; the same files as the unsharded MC's, timing aside
// (docs/design.md, "Monte Carlo").
#include "bench/mc/merge.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/cli/command.h"
#include "bench/cli/finish_mc.h"
#include "bench/io/output.h"
#include "bench/mc/store.h"
#include "reasoning/error.h"

namespace pegaso::cli {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::string out, runs_format = "zst";
  std::vector<std::string> shards;
  bool json = false;
  GateOptions gates;
};

int merge(const MergeOptions& o) {
  const std::vector<mc::Gate> gates = o.gates.gates();
  const std::optional<fs::path> junit = o.gates.junitFile();
  const fs::path out(o.out);
  io::checkOutputFolder(out, "OUT");
  const mc::RunsFormat format = mc::parseRunsFormat(o.runs_format);
  if (const auto runs = mc::findRunsFile(out))
    throw InputError(runs->string() +
                     ": OUT already holds the runs of a Monte Carlo; choose another folder");
  if (junit) fs::remove(*junit);  // written again last: none stale if the merge stops
  std::vector<fs::path> dirs(o.shards.begin(), o.shards.end());
  const mc::Merged m = mc::mergeShards(dirs);
  const std::string runs = mc::runsBytes(m.runs.lines, format);
  io::writeFileAtomic(out / "mc.json", mc::toJson(m.params).dump(2) + "\n");
  io::writeFileAtomic(mc::runsFile(out, format), runs);
  return finishMc(out, m.summary, m.params, m.timing, o.json, gates, junit);
}

}  // namespace

void addMerge(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<MergeOptions>();
  auto* cmd = app.add_subcommand(
      "merge", "Join the shard folders of one Monte Carlo into OUT: runs.jsonl.zst, summary.json");
  cmd->add_option("OUT", opts->out, "output folder")->required();
  cmd->add_option("DIR", opts->shards, "the shard folders (pegaso mc --shard K/N), every K once")
      ->required();
  addRunsFormat(cmd, opts->runs_format);
  opts->gates.addTo(cmd);
  cmd->add_flag("--json", opts->json, "print summary.json's content on one line");
  cmd->callback([selected, opts] { *selected = [opts] { return merge(*opts); }; });
}

}  // namespace pegaso::cli
