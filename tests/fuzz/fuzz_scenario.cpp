// The scenario loader on any text: it loads, or throws InputError; a scenario
// that loads dumps to YAML that loads back to the same scenario. Its reach
// warning names the goal's line, which the dump moves: the warnings must say
// the same after their "file:line:".
#include <cstddef>
#include <cstdint>
#include <string>

#include "reasoning/error.h"
#include "tests/fuzz/fuzz_world.h"

using namespace pegaso;

namespace {

ScenarioFile withoutWarningLine(ScenarioFile s) {
  const std::string mark = ": warning: ";
  if (auto at = s.reach_warning.find(mark); at != std::string::npos)
    s.reach_warning = s.reach_warning.substr(at);
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Beside the shipped scenarios, so that the default task file loads.
  static const std::filesystem::path file =
      std::string(PEGASO_SOURCE_DIR) + "/scenarios/fuzz.yaml";  // doc_paths: ignore
  ScenarioFile s;
  try {
    s = loadScenarioText(fuzz::text(data, size), file);
  } catch (const InputError&) {
    return 0;
  }
  ScenarioFile again;
  try {
    again = loadScenarioText(dumpScenarioYaml(s), file);
  } catch (const InputError& e) {
    std::fprintf(stderr, "fuzz: the dump does not load: %s\n", e.what());
    std::abort();
  }
  fuzz::require(withoutWarningLine(again) == withoutWarningLine(s),
                "the dump loads to another scenario");
  return 0;
}
