// The scenario loader on any text: it loads, or throws InputError; a scenario
// that loads dumps to YAML that loads back to the same scenario.
#include <cstddef>
#include <cstdint>

#include "reasoning/error.h"
#include "tests/fuzz/fuzz_world.h"

using namespace pegaso;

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
  fuzz::require(again == s, "the dump loads to another scenario");
  return 0;
}
