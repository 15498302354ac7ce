#include "bench/cli/finish_mc.h"

#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "bench/cli/command.h"
#include "bench/io/output.h"
#include "bench/report/junit.h"
#include "bench/report/mc_html.h"
#include "reasoning/error.h"
#include "reasoning/text.h"

namespace pegaso::cli {
namespace {

std::string summaryText(const std::filesystem::path& dir, const nlohmann::ordered_json& j,
                        bool page) {
  const auto& p = j["mc"];
  const auto wilson = [](const nlohmann::ordered_json& w) {
    return mc::toText(mc::intervalFromJson(w));
  };
  std::ostringstream o;
  o << p["scenario"].get<std::string>() << ", " << p["world"].get<std::string>() << " world, seed "
    << p["seed"].get<uint64_t>() << ", shard " << p["shard"].get<std::string>() << ": "
    << j["runs"].get<int64_t>() << " runs in " << dir.string() << "\n"
    << "goal rate " << wilson(j["goal_rate"]) << "\n"
    << "state accuracy " << wilson(j["state_accuracy"]) << "\n"
    << "history accuracy " << wilson(j["history_accuracy"]) << ", optimal "
    << wilson(j["optimal_history_accuracy"]) << " (believed model), "
    << wilson(j["optimal_history_accuracy_true_model"]) << " (injection model)\n"
    << j["tasks"].get<int64_t>() << " tasks, " << j["unexplained"]["tasks"].get<int64_t>()
    << " unexplained, " << j["mismatches"]["count"].get<int64_t>() << " mismatches, "
    << j["sim_faults"]["runs"].get<int64_t>() << " sim faults; "
    << fixed(j["timing"]["runs_per_second"].get<double>(), 1) << " runs/s\n";
  if (page) o << "the page: " << (dir / "report.html").string() << "\n";
  return o.str();
}

// Writes DIR/report.html from the summary; a page that cannot be made (no
// gnuplot, gnuplot failing, the file not written) leaves none and returns
// why, on one line: the results are in summary.json whatever happens here.
std::optional<std::string> writeReport(const std::filesystem::path& dir,
                                       const nlohmann::ordered_json& j,
                                       const std::vector<mc::Gate>& gates) {
  std::error_code ec;
  std::filesystem::remove(dir / "report.html", ec);
  try {
    io::writeFileAtomic(dir / "report.html",
                        report::mcReportHtml(j, gates, report::drawMcPlots(j)));
    return {};
  } catch (const std::exception& e) {
    return (dir / "report.html").string() + " not written: " + e.what() +
           "; the runs and summary.json are complete";
  }
}

// Writes the gates' JUnit report to `file`; returns why it could not, on
// one line.
std::optional<std::string> writeJunit(const std::filesystem::path& file,
                                      const nlohmann::ordered_json& j,
                                      const std::vector<mc::Gate>& gates) {
  try {
    io::writeFileAtomic(file, report::mcJunitXml(j, gates));
    return {};
  } catch (const std::exception& e) {
    return "--junit: " + file.string() + " not written: " + e.what() +
           "; the runs and summary.json are complete";
  }
}

}  // namespace

void GateOptions::addTo(CLI::App* cmd) {
  cmd->add_option("--min-state-accuracy", state_accuracy,
                  "fail (exit 3) when the state accuracy's lower 95% bound is below this");
  cmd->add_option("--min-history-accuracy", history_accuracy,
                  "fail (exit 3) when the history accuracy's lower 95% bound is below this");
  cmd->add_option("--min-goal-rate", goal_rate,
                  "fail (exit 3) when the goal rate's lower 95% bound is below this");
  cmd->add_option("--junit", junit,
                  "write a JUnit XML report of the gates (without gates: of the headline "
                  "figures) to this file");
}

void addRunsFormat(CLI::App* cmd, std::string& format) {
  cmd->add_option("--runs-format", format,
                  "zst: the runs' lines in zstd frames, runs.jsonl.zst; jsonl: plain runs.jsonl")
      ->check(CLI::IsMember({"zst", "jsonl"}))
      ->capture_default_str();
}

std::vector<mc::Gate> GateOptions::gates() const {
  struct Given {
    const char* option;
    const char* name;
    const std::optional<double>& value;
  };
  const Given all[] = {{"--min-state-accuracy", "state_accuracy", state_accuracy},
                       {"--min-history-accuracy", "history_accuracy", history_accuracy},
                       {"--min-goal-rate", "goal_rate", goal_rate}};
  std::vector<mc::Gate> out;
  for (const Given& g : all) {
    if (!g.value) continue;
    if (!std::isfinite(*g.value))
      throw InputError(std::string(g.option) + ": expected a finite number");
    out.push_back({g.name, *g.value});
  }
  return out;
}

std::optional<std::filesystem::path> GateOptions::junitFile() const {
  if (!junit) return {};
  checkOneLine(*junit, "--junit");
  io::checkOutputFile(*junit, "--junit");
  return std::filesystem::path(*junit);
}

int finishMc(const std::filesystem::path& dir, const mc::Summary& summary, const mc::McParams& p,
             const mc::Timing& timing, bool json, const std::vector<mc::Gate>& gates,
             const std::optional<std::filesystem::path>& junit) {
  const nlohmann::ordered_json j = summary.toJson(p, timing);
  io::writeFileAtomic(dir / "summary.json", j.dump(2) + "\n");
  const std::optional<std::string> unplotted = writeReport(dir, j, gates);
  const std::optional<std::string> unreported = junit ? writeJunit(*junit, j, gates) : std::nullopt;
  std::cout << (json ? j.dump() + "\n" : summaryText(dir, j, !unplotted)) << std::flush;
  const std::vector<std::string> failed = mc::failedGates(summary, gates);
  for (const std::string& line : failed) std::cerr << "pegaso: " << line << "\n";
  for (const auto& why : {unplotted, unreported})
    if (why) std::cerr << "pegaso: error: " << *why << "\n";
  return !failed.empty() ? kGateFailed : unplotted || unreported ? kRuntimeFailure : kOk;
}

}  // namespace pegaso::cli
