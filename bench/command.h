// The subcommands of `pegaso`: each adds itself to the app and, when chosen,
// leaves its runner in *selected. A runner returns the process exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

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

}  // namespace pegaso::cli
