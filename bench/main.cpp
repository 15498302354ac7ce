// pegaso: the command line. Bad input exits 2 with one message naming the
// file and line; a runtime failure exits 1.
#include <spdlog/spdlog.h>

#include <iostream>

#include "bench/command.h"
#include "reasoning/error.h"

int main(int argc, char** argv) {
  using namespace pegaso;
  CLI::App app{"pegaso: a test bench for autonomous manipulation with failures"};
  app.require_subcommand(1);
  cli::Runner selected;
  cli::addCheck(app, &selected);
  cli::addRun(app, &selected);
  cli::addEp(app, &selected);
  cli::addDiagnose(app, &selected);
  cli::addTasks(app, &selected);
  cli::addPerceive(app, &selected);
  cli::addExec(app, &selected);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? cli::kOk : cli::kBadInput;
  }
  try {
    return selected ? selected() : cli::kBadInput;
  } catch (const InputError& e) {
    std::cerr << "pegaso: " << e.what() << "\n";
    return cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pegaso: error: " << e.what() << "\n";
    return cli::kRuntimeFailure;
  }
}
