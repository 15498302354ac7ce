// `pegaso generate --payloads N --landmarks L [--shapes LIST] [--count K]
// [--seed S] --out DIR [--json]`: K random scenarios (bench/scenario/generate.h),
// DIR/gen_<S>_<i>.yaml for i = 1..K, each loaded by the real loader before
// it is written, and the shipped task library beside them
// (DIR/tasks/express_pallet.golog, which their `tasks` names). The draws
// are validated in a private temporary folder holding the same library;
// nothing is written to DIR until every scenario is drawn, then each file
// atomically, the library first.
#include "bench/scenario/generate.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/cli/command.h"
#include "bench/io/output.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso::cli {

extern const char* const kShippedTasksText;  // shipped_tasks.cpp.in

namespace {

namespace fs = std::filesystem;

constexpr const char* kTasksFile = "tasks/express_pallet.golog";

struct GenerateOptions {
  std::string payloads, landmarks, count = "1", out;
  std::optional<std::string> shapes, seed;
  bool json = false;
};

GenerateSpec specOf(const GenerateOptions& o) {
  GenerateSpec spec;
  spec.landmarks = static_cast<int>(countOption(o.landmarks, "--landmarks", kGenerateMaxLandmarks));
  spec.payloads = static_cast<int>(
      countOption(o.payloads, "--payloads", int64_t{kGenerateMaxTower} * kGenerateMaxLandmarks));
  spec.count = static_cast<int>(countOption(o.count, "--count", kGenerateMaxCount));
  if (o.shapes) spec.shapes = parseShapes(*o.shapes);
  spec.seed = seedOr(o.seed, 1);
  checkGenerateSpec(spec);
  return spec;
}

// A folder of this process's own holding the task library, removed when done.
class ScratchFolder {
 public:
  ScratchFolder()
      : path_(fs::temp_directory_path() / ("pegaso-generate-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    io::writeFileAtomic(path_ / kTasksFile, kShippedTasksText);
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string report(const std::vector<GeneratedScenario>& made, const fs::path& out, bool json) {
  const std::string tasks = (out / kTasksFile).string();
  if (json) {
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const auto& g : made)
      files.push_back(
          {{"file", (out / (g.name + ".yaml")).string()}, {"name", g.name}, {"draws", g.draws}});
    return nlohmann::ordered_json{{"out", out.string()}, {"tasks", tasks}, {"scenarios", files}}
               .dump() +
           "\n";
  }
  std::ostringstream o;
  for (const auto& g : made)
    o << (out / (g.name + ".yaml")).string() << " (" << g.draws
      << (g.draws == 1 ? " draw" : " draws") << ")\n";
  o << "task library: " << tasks << "\n";
  return o.str();
}

int runGenerate(const GenerateOptions& o) {
  const GenerateSpec spec = specOf(o);
  checkOneLine(o.out, "--out");
  const fs::path out(o.out);
  io::checkOutputFolder(out, "--out");
  std::vector<GeneratedScenario> made;
  {
    ScratchFolder scratch;
    made = generateScenarios(spec, scratch.path());
  }
  io::writeFileAtomic(out / kTasksFile, kShippedTasksText);
  for (const auto& g : made) io::writeFileAtomic(out / (g.name + ".yaml"), g.yaml);
  std::cout << report(made, out, o.json) << std::flush;
  return kOk;
}

}  // namespace

void addGenerate(CLI::App& app, Runner* selected) {
  auto opts = std::make_shared<GenerateOptions>();
  auto* cmd = app.add_subcommand(
      "generate",
      "Write random scenarios that pegaso check accepts, with the shipped task library beside "
      "them");
  cmd->add_option("--payloads", opts->payloads, "payloads in each scenario")->required();
  cmd->add_option("--landmarks", opts->landmarks, "landmarks in each scenario (at most 8)")
      ->required();
  cmd->add_option("--shapes", opts->shapes,
                  "comma-separated shapes: box, cylinder, sphere, ellipsoid (default: all)");
  cmd->add_option("--count", opts->count, "scenarios to write (default 1)");
  cmd->add_option("--seed", opts->seed, "seed of the draws (default 1)");
  cmd->add_option("--out", opts->out, "the folder to write into")->required();
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->callback([selected, opts] { *selected = [opts] { return runGenerate(*opts); }; });
}

}  // namespace pegaso::cli
