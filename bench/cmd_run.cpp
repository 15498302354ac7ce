#include "bench/command.h"

namespace pegaso::cli {

void addRun(CLI::App& app, Runner* selected) {
  auto* cmd = app.add_subcommand("run", "(being built)");
  cmd->callback([selected] { *selected = [] { return kRuntimeFailure; }; });
}

}  // namespace pegaso::cli
