// pegaso: the command line. Bad input exits 2 with one message naming the
// file and line; a runtime failure exits 1.
#include <spdlog/spdlog.h>

#include <iostream>
#include <string>

#include "bench/cli/command.h"
#include "reasoning/error.h"

namespace {

// A message on one line: line breaks and other control characters become
// spaces.
std::string oneLine(std::string m) {
  for (char& c : m)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return m;
}

// "pegaso: ep: --plan is required; see pegaso ep --help".
std::string usageMessage(const CLI::App& app, const CLI::ParseError& e) {
  std::string command = "pegaso";
  for (const CLI::App* sub : app.get_subcommands()) command += " " + sub->get_name();
  std::string where = command == "pegaso" ? "" : command.substr(7) + ": ";
  return "pegaso: " + where + oneLine(e.what()) + "; see " + command + " --help";
}

}  // namespace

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
  cli::addMc(app, &selected);
  cli::addMerge(app, &selected);
  cli::addCalibrate(app, &selected);
  cli::addSweep(app, &selected);
  cli::addGenerate(app, &selected);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints the help; every other parse error is one line.
    if (e.get_exit_code() == 0) return app.exit(e) == 0 ? cli::kOk : cli::kBadInput;
    std::cerr << usageMessage(app, e) << "\n";
    return cli::kBadInput;
  }
  try {
    return selected ? selected() : cli::kBadInput;
  } catch (const InputError& e) {
    std::cerr << "pegaso: " << oneLine(e.what()) << "\n";
    return cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pegaso: error: " << oneLine(e.what()) << "\n";
    return cli::kRuntimeFailure;
  }
}
