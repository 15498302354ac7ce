// What `pegaso mc`, `pegaso merge` and `pegaso sweep` share (docs/design.md,
// "Monte Carlo"): the gate options, --runs-format, and finishing an MC's folder: summary.json, then
// its page report.html and the gates' JUnit report (--junit), the summary printed, the gates
// checked (exit 3 when one fails).
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/mc/summary.h"
#include "bench/scenario/scenario_file.h"

namespace pegaso::cli {

// --min-state-accuracy, --min-history-accuracy, --min-goal-rate, --junit.
struct GateOptions {
  std::optional<double> state_accuracy, history_accuracy, goal_rate;
  std::optional<std::string> junit;
  void addTo(CLI::App* cmd);
  // The gates given; throws InputError for a threshold that is not finite.
  std::vector<mc::Gate> gates() const;
  // The --junit file, when given; throws InputError when it cannot be
  // written (io::checkOutputFile), before anything is run.
  std::optional<std::filesystem::path> junitFile() const;
};

// --runs-format zst|jsonl into `format` (default zst: runs.jsonl.zst; jsonl:
// plain runs.jsonl).
void addRunsFormat(CLI::App* cmd, std::string& format);

// Writes DIR/summary.json, then DIR/report.html (bench/report/mc_html.h)
// and the JUnit report to `junit` when given (bench/report/junit.h);
// prints the summary (its JSON on one line with `json`, else a few lines of
// text and where the page is), one line on stderr per failed gate, and one
// per file that could not be made (the page: gnuplot missing or failing).
// Returns kGateFailed when a gate failed, else kRuntimeFailure when the page
// or the JUnit report could not be made, else kOk.
int finishMc(const std::filesystem::path& dir, const mc::Summary& summary, const mc::McParams& p,
             const mc::Timing& timing, bool json, const std::vector<mc::Gate>& gates,
             const std::optional<std::filesystem::path>& junit);

}  // namespace pegaso::cli
