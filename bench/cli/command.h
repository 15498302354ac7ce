// The subcommands of `pegaso`: each adds itself to the app and, when chosen,
// leaves its runner in *selected. A runner returns the process exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace pegaso::cli {

using Runner = std::function<int()>;

// Exit codes (docs/design.md).
constexpr int kOk = 0;
constexpr int kRuntimeFailure = 1;
constexpr int kBadInput = 2;
constexpr int kGateFailed = 3;

void addCheck(CLI::App& app, Runner* selected);
void addRun(CLI::App& app, Runner* selected);
void addEp(CLI::App& app, Runner* selected);
void addDiagnose(CLI::App& app, Runner* selected);
void addTasks(CLI::App& app, Runner* selected);
void addPerceive(CLI::App& app, Runner* selected);
void addExec(CLI::App& app, Runner* selected);
void addMc(CLI::App& app, Runner* selected);
void addMerge(CLI::App& app, Runner* selected);
void addCalibrate(CLI::App& app, Runner* selected);
void addSweep(CLI::App& app, Runner* selected);
void addGenerate(CLI::App& app, Runner* selected);

// The values of the command line that CLI11 takes as plain text, checked
// here (args.cpp); they quote bad values with reasoning/text.h; each throws InputError("--option:
// ...") when bad.

// --seed: a decimal integer in [0, 2^64 - 1], digits only; `fallback` when
// the option was not given.
uint64_t seedOr(const std::optional<std::string>& text, uint64_t fallback);
// --runs, --jobs, --samples: a decimal count in [1, max], digits only.
int64_t countOption(const std::string& text, const std::string& option, int64_t max);
// --plan: one line, no control characters.
void checkOneLine(const std::string& text, const std::string& option);

}  // namespace pegaso::cli
