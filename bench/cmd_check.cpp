#include "bench/command.h"

namespace pegaso::cli {

void addCheck(CLI::App& app, Runner* selected) {
  auto* cmd = app.add_subcommand("check", "(being built)");
  cmd->callback([selected] { *selected = [] { return kRuntimeFailure; }; });
}

}  // namespace pegaso::cli
